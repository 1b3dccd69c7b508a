// What a body rests on, from geometry alone: the one place the perceived scenes' reasoning (a
// pose track decided without a gripper log, a scene imported from photos) asks where the surface
// under an object is.
#pragma once

#include <string>
#include <vector>

#include "demo/logical.h"
#include "world/scene.h"

namespace di::demo {

// The height of the highest surface under the centre of body `index` that it could rest on: the
// table's top, the floor of a fixture whose placement region holds the centre (a sink's or a
// bin's floor, a plate's or a stove's top), or the top of another body (not held) whose footprint
// holds the centre and whose top is below the body's centre.
double support_below(const world::Scene& scene, int index);

// How far the bottom of body `index` is above that surface (negative: below it).
double support_gap(const world::Scene& scene, int index);

// Body i set down upright (its yaw kept) on the surface under it when it is within `within[i]`
// of it (a negative limit leaves it as it is), lowest first, so that a body on another rests on
// where that one was set down. A perceived pose is noisy; a body at rest lies on something.
void settle(world::Scene& scene, const std::vector<double>& within);
// The same with one limit for every body the hand does not hold.
void settle(world::Scene& scene, double within);

// Whether item x is in place p through what it rests on: `state` has (on x y) and (in y p) for
// some y (a pile on cook-and-plate's plate is in it all the way up). Such an x was stacked on y,
// not put in p.
bool in_through_support(const LogicalState& state, const std::string& x, const std::string& p);

}  // namespace di::demo
