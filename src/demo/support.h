// What a body rests on, from geometry alone: the one place the perceived scenes' reasoning (a
// pose track decided without a gripper log, a scene imported from photos) asks where the surface
// under an object is.
#pragma once

#include "world/scene.h"

namespace di::demo {

// The height of the highest surface under the centre of body `index` that it could rest on: the
// table's top, the floor of a fixture whose placement region holds the centre (a sink's or a
// bin's floor, a plate's or a stove's top), or the top of another body (not held) whose footprint
// holds the centre and whose top is below the body's centre.
double support_below(const world::Scene& scene, int index);

// How far the bottom of body `index` is above that surface (negative: below it).
double support_gap(const world::Scene& scene, int index);

}  // namespace di::demo
