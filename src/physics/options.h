// The settings of the physical world: MuJoCo's integration and contact model, the materials of
// bodies that do not say theirs, the arm's and the gripper's control, and when bodies count as
// settled.
#pragma once

namespace di::physics {

struct PhysicsOptions {
  double timestep = 0.005;  // seconds
  // Contacts as MuJoCo's documentation advises for grasps held by friction: elliptic friction
  // cones, a large friction-to-normal impedance ratio, the Newton solver with a tight tolerance,
  // and the no-slip post-processor (run only while the fingers grip: PhysicsWorld turns it off
  // otherwise, as it costs a second pass over every contact).
  double impratio = 10.0;
  int noslip_iterations = 10;
  int solver_iterations = 50;
  double solver_tolerance = 1e-8;
  // solref's time constant of every contact (seconds, at least two timesteps): how soft contacts
  // are; with critical damping, a body at rest sinks about g (1 - impedance) t^2 into its support.
  double contact_timeconst = 0.01;
  // solimp's impedance of a contact at rest (MuJoCo's default is 0.9, rising to 0.95 with depth;
  // here to 1 - (1 - this) / 10): the closer to 1, the less a contact gives, in depth and in
  // friction (at MuJoCo's default a held block creeps down the fingers: issue 26's WIP session
  // saw it; not re-measured since).
  double contact_impedance = 0.99;
  // Materials: a body's "friction" and "mass" properties when it has them, else these.
  double body_friction = 0.7;
  double body_density = 700.0;   // kg/m^3 (wood, packaged food)
  double table_friction = 0.7;   // the table and the fixtures
  double finger_friction = 1.2;  // rubber pads
  // Metres: the fingers' resistance to a body turning between them.
  double torsional_friction = 0.01;
  // The arm tracks its reference with computed torque (the model's own inertia and gravity) plus a
  // PD correction of this natural frequency (Hz), critically damped, within the joints' efforts.
  double tracking_frequency = 15.0;
  // Fractions of the Panda's joint velocity and acceleration limits the trajectories use: with
  // the hand empty, and carrying a body (slower, so that a carried item does not turn out of the
  // fingers).
  double velocity_scale = 1.0;
  double acceleration_scale = 1.0;
  double carry_velocity_scale = 0.5;
  double carry_acceleration_scale = 0.5;
  // While carrying, the tool turns at most this fast (rad/s, on average along each straight
  // joint-space segment). A body held by friction alone creeps in
  // the fingers when they turn: the contacts hold velocities, not positions, and each step's
  // integration moves the body along a chord of the fingers' arc, some omega * v * timestep per
  // second (issue 26: Hanoi's largest discs and cooking's food crept 1-2.5 cm down and across the
  // fingers while the hand swung at 2.8 rad/s, and fell out).
  double carry_turn_rate = 1.0;
  // The gripper: each finger pushes with grip_weights times the weight of the body it closes on,
  // at most grip_force (N), and moves at most finger_speed (m/s, set by the fingers' damping).
  // Not the full force on everything: MuJoCo's contacts are soft in proportion to the masses they
  // act on (solref is mass-normalised), so 30 N pushed the fingers 3.5 mm into each side of a
  // 10.8 g pen (7.3 mm between them, for 14 mm), and the one contact point MuJoCo 2.2.2 found
  // between a finger and the pen's side wandered along the line they touch on, spinning the pen
  // in the fingers at 50-100 rad/s until the simulation diverged (issue 26: labeling n=5 seed 2).
  // The grip slabs of round bodies (physics/mjcf.h) fix the wandering point; either fix alone
  // keeps that pen held.
  double grip_force = 30.0;
  double grip_weights = 30.0;
  double finger_speed = 0.08;
  // Settled: every free body slower than these (m/s, rad/s) for settle_quiet seconds; at least
  // settle_min, at most settle_cap simulated seconds. The fingers have closed (or opened) when
  // they have moved slower than finger_quiet for settle_quiet seconds.
  double settle_linear = 0.004;
  double settle_angular = 0.05;
  double settle_quiet = 0.05;
  double settle_min = 0.0;
  double settle_cap = 3.0;
  double finger_quiet = 0.002;
  // A move of the empty hand while every body rests is slept through, not stepped, when every
  // part of the arm keeps this much room (m) from every body and fixture all along it: nothing
  // can touch anything, so nothing can happen but the arm's going (MuJoCo 2.2.2 has no sleeping
  // bodies of its own). 0: every move is stepped.
  double sleep_clearance = 0.03;
  // The fingers close (or open) until they stop, at most this long (seconds).
  double gripper_cap = 1.5;
};

}  // namespace di::physics
