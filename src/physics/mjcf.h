// The MuJoCo model of a scene, as MJCF text: the robot's links (their collision geometry, joints
// and limits from the URDF), one position-controlled motor per arm joint and per finger, the table,
// the fixtures' slabs and walls, and every movable body on a free joint with its shape, size, mass
// and friction. MuJoCo elements are named by index ("b3" for scene body 3, "f1_2" for the third
// shape of fixture 1, "r4" for robot link 4), so that no scene name reaches the XML.
//
// Contacts: the robot does not collide with itself (the motion planner keeps its links apart); the
// table and fixtures collide with the robot and the bodies; bodies collide with everything, a
// cylinder through pads where it stands (cylinder_pads) and through slabs where the robot touches
// it (cylinder_grip_slabs); a floor 0.75 m below the table's top
// catches what falls off it.
#pragma once

#include <string>
#include <vector>

#include "physics/options.h"
#include "world/robot.h"
#include "world/scene.h"

namespace di::physics {

std::string body_element(int body);                // "b3"
std::string fixture_geom(int fixture, int shape);  // "f1_2"
std::string link_element(int link);                // "r4": the link's body, joint and actuator
std::string link_geom(int link, int shape);        // "r4_0"
inline constexpr const char* kTableGeom = "table";
inline constexpr const char* kFloorGeom = "floor";
// How far the floor is below the table's top (m).
inline constexpr double kTableHeight = 0.75;
// The table's and the floor's contact bits: a body that has left the table's footprint loses the
// first from its geoms' conaffinity and gains the second.
inline constexpr int kTableBit = 2, kFloorBit = 4;

// The pads of a cylinder (food, a disc, the pen): two thin boxes in its frame, at its bottom and
// its top, each the square inscribed in its circle, through which it stands on supports and on
// other bodies, and they on it. (Two squares turned by 45 degrees, an octagon, support better at
// more contacts per pair.)
std::vector<world::PlacedShape> cylinder_pads(const world::Body& body);
inline constexpr double kPadThickness = 0.002;  // metres

// The grip slabs of a cylinder: kGripSlabs thin boxes across its diameter, its full height, turned
// by 180 / kGripSlabs degrees from one to the next (a star within it, its corners on its circle),
// through which it meets the robot: MuJoCo collides a box with a box by faces and edges, several
// points per pair, so that a finger holds a disc or a pen along the whole line it touches it on.
// At any yaw the fingers close to within 2 % of the cylinder's diameter (cos 11.25 degrees).
std::vector<world::PlacedShape> cylinder_grip_slabs(const world::Body& body);
inline constexpr int kGripSlabs = 8;
inline constexpr double kGripSlabThickness = 0.004;  // metres, at most half the radius

// A body's mass: its "mass" property when positive, else options.body_density times its volume.
double body_mass(const world::Body& body, const PhysicsOptions& options);
// A body's sliding friction: its "friction" property when positive, else options.body_friction.
double body_friction(const world::Body& body, const PhysicsOptions& options);

// The force (N) each finger grips `body` with: options.grip_weights times its weight, at most
// options.grip_force.
double grip_force(const world::Body& body, const PhysicsOptions& options);

// The model's MJCF. The robot stands at scene.robot.base; joint values are not part of the model.
std::string scene_mjcf(const world::Robot& robot, const world::Scene& scene,
                       const PhysicsOptions& options);

}  // namespace di::physics
