#include "physics/world.h"

#include <fmt/format.h>
#include <mujoco/mujoco.h>

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <mutex>
#include <numbers>
#include <optional>
#include <stdexcept>

#include "core/cpu_time.h"
#include "core/timer.h"
#include "motion/planner.h"
#include "physics/mjcf.h"
#include "physics/timing.h"
#include "world/collision.h"
#include "world/state.h"

namespace di::physics {

namespace {

// MuJoCo's default error handler exits the process; this one throws instead (an error inside a
// step is a bug of the model, reported as one). Warnings are read from mjData instead.
void throw_error(const char* message) {
  throw std::runtime_error(fmt::format("MuJoCo: {}", message));
}
void ignore_warning(const char*) {}

void install_handlers() {
  static std::once_flag once;
  std::call_once(once, [] {
    mju_user_error = throw_error;
    mju_user_warning = ignore_warning;
  });
}

// Compiles MJCF text through a virtual file (MuJoCo 2.2.2 has no call that reads a buffer).
mjModel* compile(const std::string& xml) {
  install_handlers();
  // The parser and compiler keep global state (the last model, for mj_saveLastXML).
  static std::mutex mutex;
  const std::lock_guard lock(mutex);
  auto vfs = std::make_unique<mjVFS>();  // about 2 MB: not on the stack
  mj_defaultVFS(vfs.get());
  const char* name = "scene.xml";
  if (mj_makeEmptyFileVFS(vfs.get(), name, static_cast<int>(xml.size())) != 0)
    throw std::runtime_error("MuJoCo: cannot make the model's virtual file");
  const int file = mj_findFileVFS(vfs.get(), name);
  std::copy(xml.begin(), xml.end(), static_cast<char*>(vfs->filedata[file]));
  char error[1024] = "";
  mjModel* m = mj_loadXML(name, vfs.get(), error, sizeof(error));
  mj_deleteVFS(vfs.get());
  if (!m)
    throw std::runtime_error(fmt::format("MuJoCo refused the scene's model: {}", error));
  return m;
}

world::Pose pose_of(const mjtNum* pos, const mjtNum* quat) {
  world::Pose p = world::Pose::Identity();
  p.translation() = Eigen::Vector3d(pos[0], pos[1], pos[2]);
  p.linear() =
      Eigen::Quaterniond(quat[0], quat[1], quat[2], quat[3]).normalized().toRotationMatrix();
  return p;
}

world::Pose pose_of_matrix(const mjtNum* pos, const mjtNum* mat) {
  world::Pose p = world::Pose::Identity();
  p.translation() = Eigen::Vector3d(pos[0], pos[1], pos[2]);
  for (int r = 0; r < 3; ++r)
    for (int c = 0; c < 3; ++c)
      p.linear()(r, c) = mat[3 * r + c];
  return p;
}

// The owner of a geom, from its name (physics/mjcf.h names them).
GeomOwner owner_of(const char* name) {
  if (!name)
    throw std::logic_error("physics: a geom of the model has no name");
  GeomOwner o;
  int a = 0, b = 0;
  if (std::string_view(name) == kTableGeom) {
    o.kind = GeomOwner::Kind::Table;
  } else if (std::string_view(name) == kFloorGeom) {
    o.kind = GeomOwner::Kind::Floor;
  } else if (std::sscanf(name, "f%d_%d", &a, &b) == 2) {
    o = {GeomOwner::Kind::Fixture, a, b};
  } else if (std::sscanf(name, "r%d_%d", &a, &b) == 2) {
    o = {GeomOwner::Kind::Robot, a, b};
  } else if (std::sscanf(name, "b%d_%d", &a, &b) == 2) {
    o = {GeomOwner::Kind::Body, a, b};
  } else if (std::sscanf(name, "b%d", &a) == 1) {
    o = {GeomOwner::Kind::Body, a, 0};
  } else {
    throw std::logic_error(fmt::format("physics: a geom of the model is named '{}'", name));
  }
  return o;
}

// Resolution of the clearance check of a move slept through: any point of the arm moves at most
// this far between checked states (metres).
constexpr double kSleepCheckStep = 0.01;

}  // namespace

struct PhysicsWorld::Impl {
  world::Robot robot;
  PhysicsOptions options;
  world::Scene scene;  // the fixed parts, names, shapes and properties; poses are read back
  std::string xml;
  mjModel* m = nullptr;
  mjData* d = nullptr;

  struct Joint {
    int qpos = 0, dof = 0, actuator = 0;
  };
  Joint arm[world::kArmDof];
  std::vector<Joint> fingers;
  std::vector<int> body_ids;        // MuJoCo body of each scene body
  std::vector<int> body_dofs;       // first dof of its free joint
  std::vector<int> body_qpos;       // and its first position
  std::vector<char> off_table;      // its centre has left the table's footprint
  std::vector<int> table_affinity;  // each geom's conaffinity as the model has it
  std::vector<GeomOwner> geom_owner;
  std::vector<int> geom_body;    // scene body of each MuJoCo geom, -1 for others
  std::vector<int> geom_finger;  // finger (index into fingers) of each geom, -1 for others

  JointLimits limits, carry_limits;
  double kp = 0.0, kd = 0.0;
  double finger_kp = 0.0;
  JointReference reference;
  bool gripping = false;        // the fingers push closed with the grip force
  double grip = 0.0;            // the force of the fingers (N): the grasp's, else the most
  double finger_target = 0.04;  // else each finger's opening (m)

  // The body the fingers closed on and its pose in the tool frame then.
  int grasped = -1;
  world::Pose grasped_in_tcp = world::Pose::Identity();

  double stepping_s = 0.0, stepping_cpu_s = 0.0;
  double slept_s = 0.0;
  long long steps = 0;
  std::optional<world::CollisionChecker> clearance;  // for can_sleep_through
  int peak_contacts = 0, peak_rows = 0;
  std::vector<mjtNum> acc, force;

  ~Impl() {
    if (d)
      mj_deleteData(d);
    if (m)
      mj_deleteModel(m);
  }

  int id(int type, const std::string& name) const {
    const int i = mj_name2id(m, type, name.c_str());
    if (i < 0)
      throw std::logic_error(fmt::format("physics: no element '{}' in the model", name));
    return i;
  }

  world::JointVector arm_joints() const {
    world::JointVector q;
    for (int i = 0; i < world::kArmDof; ++i)
      q[i] = d->qpos[arm[i].qpos];
    return q;
  }
  double gripper_width() const {
    double w = 0.0;
    for (const Joint& f : fingers)
      w += d->qpos[f.qpos];
    return w;
  }
  world::Pose tcp() const { return world::tcp_world(scene, robot, arm_joints()); }
  // From the free joint's position: mjData's body frames are those of the step's start, the joint
  // values (and so the tool frame, from the arm's) those of its end.
  world::Pose body_pose(int b) const {
    const mjtNum* q = d->qpos + body_qpos[static_cast<std::size_t>(b)];
    return pose_of(q, q + 3);
  }

  void control() {
    // Computed torque: the model's inertia times the reference acceleration corrected by PD on
    // the tracking error, plus the bias forces (gravity, Coriolis), within the joints' efforts.
    std::fill(acc.begin(), acc.end(), 0.0);
    for (int i = 0; i < world::kArmDof; ++i) {
      const double e = reference.q[i] - d->qpos[arm[i].qpos];
      const double ed = reference.qd[i] - d->qvel[arm[i].dof];
      acc[static_cast<std::size_t>(arm[i].dof)] = reference.qdd[i] + kp * e + kd * ed;
    }
    mj_mulM(m, d, force.data(), acc.data());
    for (int i = 0; i < world::kArmDof; ++i)
      d->ctrl[arm[i].actuator] =
          force[static_cast<std::size_t>(arm[i].dof)] + d->qfrc_bias[arm[i].dof];
    for (const Joint& f : fingers)
      d->ctrl[f.actuator] = gripping ? -grip
                                     : std::clamp(finger_kp * (finger_target - d->qpos[f.qpos]),
                                                  -options.grip_force, options.grip_force);
  }

  // Grips `body` (-1: nothing in particular) with its grip force, the fingers damped to close at
  // finger_speed under it; or opens them (the full force).
  void set_grip(bool closed, int body) {
    gripping = closed;
    grip = closed && body >= 0
               ? grip_force(scene.bodies.at(static_cast<std::size_t>(body)), options)
               : options.grip_force;
    for (const Joint& f : fingers)
      m->dof_damping[f.dof] = grip / options.finger_speed;
  }

  void step() {
    Stopwatch clock;
    const double cpu0 = thread_cpu_seconds();
    m->opt.noslip_iterations = gripping ? options.noslip_iterations : 0;
    const double started_at = d->time;  // MuJoCo resets the time with the state when it diverges
    mj_step1(m, d);
    control();
    mj_step2(m, d);
    stepping_s += clock.seconds();
    stepping_cpu_s += thread_cpu_seconds() - cpu0;
    peak_contacts = std::max(peak_contacts, d->ncon);
    peak_rows = std::max(peak_rows, d->nefc);
    if (++steps % 10 == 0)
      drop_off_table();
    if (d->warning[mjWARN_BADQACC].number > 0 || d->warning[mjWARN_BADQPOS].number > 0 ||
        d->warning[mjWARN_BADQVEL].number > 0)
      throw std::runtime_error(fmt::format(
          "physics: the simulation diverged at {:.3f} s (MuJoCo reset it)", started_at));
    if (d->warning[mjWARN_CONTACTFULL].number > 0 || d->warning[mjWARN_CNSTRFULL].number > 0)
      throw std::runtime_error("physics: MuJoCo's contact or constraint buffer is full");
  }

  // The table's top is a plane without edges: a body whose centre has left its footprint no longer
  // meets it, and falls; one whose centre is back over it, above its top (carried out over the
  // edge and back: labeling n=9 seed 1's pen fell through the table where it was put down), meets
  // it again.
  void drop_off_table() {
    const world::Pose to_table = scene.table.pose.inverse();
    for (std::size_t b = 0; b < body_ids.size(); ++b) {
      const Eigen::Vector3d local = to_table * body_pose(static_cast<int>(b)).translation();
      const bool over = std::abs(local.x()) <= scene.table.extents.x() / 2 &&
                        std::abs(local.y()) <= scene.table.extents.y() / 2;
      const bool off = off_table[b] ? !(over && local.z() > 0) : !over;
      if (off == static_cast<bool>(off_table[b]))
        continue;
      off_table[b] = off ? 1 : 0;
      const int first = m->body_geomadr[body_ids[b]], count = m->body_geomnum[body_ids[b]];
      for (int g = first; g < first + count; ++g) {
        const int model = table_affinity[static_cast<std::size_t>(g)];
        if (model & kTableBit)
          m->geom_conaffinity[g] = off ? (model & ~kTableBit) | kFloorBit : model;
      }
    }
  }

  // Whether body b touches finger f (a contact between their geoms).
  void touching(std::vector<char>& left, std::vector<char>& right) const {
    left.assign(scene.bodies.size(), 0);
    right.assign(scene.bodies.size(), 0);
    for (int c = 0; c < d->ncon; ++c) {
      const mjContact& k = d->contact[c];
      for (const auto& [a, b] : {std::pair{k.geom1, k.geom2}, std::pair{k.geom2, k.geom1}}) {
        const int body = geom_body[static_cast<std::size_t>(a)];
        const int finger = geom_finger[static_cast<std::size_t>(b)];
        if (body >= 0 && finger >= 0)
          (finger == 0 ? left : right)[static_cast<std::size_t>(body)] = 1;
      }
    }
  }

  int held() const {
    if (!gripping || fingers.size() < 2)
      return -1;
    std::vector<char> left, right;
    touching(left, right);
    int found = -1;
    for (std::size_t b = 0; b < left.size(); ++b) {
      if (left[b] && right[b]) {
        if (static_cast<int>(b) == grasped)
          return grasped;
        found = static_cast<int>(b);
      }
    }
    return found;
  }

  double fastest_finger() const {
    double v = 0.0;
    for (const Joint& f : fingers)
      v = std::max(v, std::abs(d->qvel[f.dof]));
    return v;
  }

  // The largest linear and angular speed of any free body.
  std::pair<double, double> fastest_body() const {
    double lin = 0.0, ang = 0.0;
    for (const int dof : body_dofs) {
      const mjtNum* v = d->qvel + dof;
      lin = std::max(lin, std::sqrt(v[0] * v[0] + v[1] * v[1] + v[2] * v[2]));
      ang = std::max(ang, std::sqrt(v[3] * v[3] + v[4] * v[4] + v[5] * v[5]));
    }
    return {lin, ang};
  }

  world::Scene scene_now() const {
    world::Scene s = scene;
    for (std::size_t b = 0; b < s.bodies.size(); ++b)
      s.bodies[b].pose = body_pose(static_cast<int>(b));
    // MuJoCo's joint limits are soft: a joint pressed against one passes it by a fraction of a
    // milliradian, which the configuration checks of scenes and demonstrations would refuse.
    s.robot.joints = arm_joints().cwiseMax(robot.lower()).cwiseMin(robot.upper());
    s.robot.gripper = std::clamp(gripper_width(), 0.0, robot.max_gripper_width());
    s.robot.attached.reset();
    if (const int h = held(); h >= 0)
      world::attach(s, robot, h);
    return s;
  }

  // Whether a move of the arm along `path` can be skipped rather than stepped (MuJoCo 2.2.2 has no
  // sleeping bodies): the hand is empty, every body is at rest, and every part of the arm keeps
  // options.sleep_clearance from every body and fixture all along the path (the motion planner's
  // dense check, with that margin).
  bool can_sleep_through(const motion::Path& path) {
    if (options.sleep_clearance <= 0 || gripping || path.size() < 2)
      return false;
    const auto [lin, ang] = fastest_body();
    if (lin > options.settle_linear || ang > options.settle_angular)
      return false;
    // The fingers may still be opening: checked at the wider of where they are and where they go.
    world::Scene now = scene_now();
    now.robot.gripper = std::max(now.robot.gripper, 2 * finger_target);
    if (!clearance)
      clearance.emplace(
          robot, now,
          world::CollisionOptions{.margin = options.sleep_clearance, .self_collision = false});
    else
      clearance->set_scene(now);
    const int bad = motion::check_path(*clearance, path, kSleepCheckStep);
    return bad < 0;
  }

  // The arm at `q` and the fingers at their target, at rest, tracking them (no step).
  void set_arm(const world::JointVector& q) {
    for (int i = 0; i < world::kArmDof; ++i) {
      d->qpos[arm[i].qpos] = q[i];
      d->qvel[arm[i].dof] = 0.0;
    }
    for (const Joint& f : fingers) {
      d->qpos[f.qpos] = finger_target;
      d->qvel[f.dof] = 0.0;
    }
    reference = {q, world::JointVector::Zero(), world::JointVector::Zero()};
  }

  // How far the tool turns along each segment of `path` (radians: the sum of the turns between
  // kTurnSamples + 1 evenly spaced configurations along it, so that a segment that turns the tool
  // one way and back, or about the base, counts).
  std::vector<double> tool_turns(const motion::Path& path) const {
    constexpr int kTurnSamples = 16;
    std::vector<double> out;
    for (std::size_t i = 0; i + 1 < path.size(); ++i) {
      double turn = 0.0;
      Eigen::Matrix3d last = robot.tcp_pose(path[i]).linear();
      for (int k = 1; k <= kTurnSamples; ++k) {
        const world::JointVector q = path[i] + (path[i + 1] - path[i]) * k / kTurnSamples;
        const Eigen::Matrix3d now = robot.tcp_pose(q).linear();
        turn += Eigen::AngleAxisd(last.transpose() * now).angle();
        last = now;
      }
      out.push_back(turn);
    }
    return out;
  }

  void hold_still() {
    reference.qd.setZero();
    reference.qdd.setZero();
  }
};

PhysicsWorld::PhysicsWorld(const world::Robot& robot, const world::Scene& scene,
                           PhysicsOptions options)
    : impl_(std::make_unique<Impl>()) {
  Impl& w = *impl_;
  w.robot = robot;
  w.options = options;
  w.scene = scene;
  w.xml = scene_mjcf(robot, scene, options);
  w.m = compile(w.xml);
  w.d = mj_makeData(w.m);
  if (!w.d)
    throw std::runtime_error("MuJoCo: cannot allocate the simulation's data");
  w.acc.assign(static_cast<std::size_t>(w.m->nv), 0.0);
  w.force.assign(static_cast<std::size_t>(w.m->nv), 0.0);
  w.geom_body.assign(static_cast<std::size_t>(w.m->ngeom), -1);
  for (int g = 0; g < w.m->ngeom; ++g) {
    w.geom_owner.push_back(owner_of(mj_id2name(w.m, mjOBJ_GEOM, g)));
    if (w.geom_owner.back().kind == GeomOwner::Kind::Body)
      w.geom_body[static_cast<std::size_t>(g)] = w.geom_owner.back().index;
  }
  w.geom_finger.assign(static_cast<std::size_t>(w.m->ngeom), -1);
  w.table_affinity.assign(w.m->geom_conaffinity, w.m->geom_conaffinity + w.m->ngeom);
  int arm = 0;
  for (std::size_t l = 0; l < robot.links().size(); ++l) {
    const world::RobotLink& link = robot.links()[l];
    if (link.joint.kind == world::RobotJoint::Kind::Fixed)
      continue;
    const int j = w.id(mjOBJ_JOINT, link_element(static_cast<int>(l)));
    Impl::Joint joint{w.m->jnt_qposadr[j], w.m->jnt_dofadr[j],
                      w.id(mjOBJ_ACTUATOR, link_element(static_cast<int>(l)))};
    if (link.finger) {
      for (std::size_t k = 0; k < link.geometry.size(); ++k)
        w.geom_finger[static_cast<std::size_t>(
            w.id(mjOBJ_GEOM, link_geom(static_cast<int>(l), static_cast<int>(k))))] =
            static_cast<int>(w.fingers.size());
      w.fingers.push_back(joint);
    } else if (link.joint.kind == world::RobotJoint::Kind::Revolute && arm < world::kArmDof) {
      w.arm[arm++] = joint;
    }
  }
  if (arm != world::kArmDof)
    throw std::logic_error("physics: the robot model has not seven arm joints");
  for (std::size_t b = 0; b < scene.bodies.size(); ++b) {
    const int id = w.id(mjOBJ_BODY, body_element(static_cast<int>(b)));
    w.body_ids.push_back(id);
    w.body_dofs.push_back(w.m->jnt_dofadr[w.m->body_jntadr[id]]);
    w.body_qpos.push_back(w.m->jnt_qposadr[w.m->body_jntadr[id]]);
    w.off_table.push_back(0);
  }
  w.limits = scaled_limits(robot, options.velocity_scale, options.acceleration_scale);
  w.carry_limits =
      scaled_limits(robot, options.carry_velocity_scale, options.carry_acceleration_scale);
  const double omega = 2 * std::numbers::pi * options.tracking_frequency;
  w.kp = omega * omega;
  w.kd = 2 * omega;
  // Each finger within a millimetre of its target at the grip force.
  w.finger_kp = options.grip_force / 0.001;
  for (int i = 0; i < world::kArmDof; ++i)
    w.d->qpos[w.arm[i].qpos] = scene.robot.joints[i];
  for (const Impl::Joint& f : w.fingers)
    w.d->qpos[f.qpos] = scene.robot.gripper / 2;
  w.reference.q = scene.robot.joints;
  w.finger_target = scene.robot.gripper / 2;
  w.set_grip(false, -1);
  if (scene.robot.attached) {
    w.set_grip(true, scene.robot.attached->body);
    w.grasped = scene.robot.attached->body;
    w.grasped_in_tcp = scene.robot.attached->tcp_to_body;
  }
  mj_forward(w.m, w.d);
}

PhysicsWorld::~PhysicsWorld() = default;
PhysicsWorld::PhysicsWorld(PhysicsWorld&&) noexcept = default;
PhysicsWorld& PhysicsWorld::operator=(PhysicsWorld&&) noexcept = default;

ExecutionReport PhysicsWorld::execute(const motion::Trajectory& trajectory,
                                      std::vector<world::Scene>* frames, double frame_period) {
  Impl& w = *impl_;
  ExecutionReport report;
  const double start = w.d->time;
  double next_frame = start + frame_period;
  const auto sample = [&] {
    if (frames && w.d->time >= next_frame) {
      frames->push_back(scene());
      next_frame += frame_period;
    }
  };
  std::string label;
  // Watches a grasped body against the fingers.
  int watch_counter = 0;
  const auto watch = [&] {
    if (++watch_counter % 10 != 0)
      return;
    const world::Pose tcp = w.tcp();
    report.tracking_error = std::max(
        report.tracking_error,
        (tcp.translation() - world::tcp_world(w.scene, w.robot, w.reference.q).translation())
            .norm());
    if (w.grasped < 0)
      return;
    const world::Pose in_tcp = tcp.inverse() * w.body_pose(w.grasped);
    const double sl = (in_tcp.translation() - w.grasped_in_tcp.translation()).norm();
    report.slip = std::max(report.slip, sl);
  };
  for (const motion::TrajectorySegment& seg : trajectory.segments) {
    label = seg.label;
    switch (seg.kind) {
      case motion::TrajectorySegment::Kind::Move: {
        if (seg.path.empty())
          break;
        const std::vector<double> turns =
            w.gripping ? w.tool_turns(seg.path) : std::vector<double>{};
        const TimedPath timed(seg.path, w.gripping ? w.carry_limits : w.limits, turns,
                              w.options.carry_turn_rate);
        const double t0 = w.d->time;
        if (w.can_sleep_through(seg.path)) {
          // Nothing can touch anything: the bodies rest while the arm goes (drawn on its way).
          for (; frames && next_frame < t0 + timed.duration(); next_frame += frame_period) {
            w.set_arm(timed.at(next_frame - t0).q);
            frames->push_back(scene());
          }
          w.set_arm(timed.at(timed.duration()).q);
          w.d->time += timed.duration();
          w.slept_s += timed.duration();
          report.slept_s += timed.duration();
          mj_forward(w.m, w.d);
          break;
        }
        while (w.d->time - t0 < timed.duration()) {
          w.reference = timed.at(w.d->time - t0);
          w.step();
          watch();
          sample();
        }
        w.reference = timed.at(timed.duration());
        break;
      }
      case motion::TrajectorySegment::Kind::Grasp: {
        w.set_grip(true, seg.body);
        const double t0 = w.d->time;
        double quiet = 0.0;
        while (w.d->time - t0 < w.options.gripper_cap && quiet < w.options.settle_quiet) {
          w.step();
          quiet = w.fastest_finger() < w.options.finger_quiet ? quiet + w.options.timestep : 0.0;
          sample();
        }
        report.grasped = seg.body;
        report.grasp_held = w.held() == seg.body;
        w.grasped = report.grasp_held ? seg.body : -1;
        if (w.grasped >= 0)
          w.grasped_in_tcp = w.tcp().inverse() * w.body_pose(w.grasped);
        break;
      }
      case motion::TrajectorySegment::Kind::Release: {
        if (w.grasped >= 0 && w.held() != w.grasped && report.lost < 0)
          report.lost = w.grasped;
        w.set_grip(false, -1);
        w.grasped = -1;
        w.finger_target = seg.gripper / 2;
        const double t0 = w.d->time;
        const auto reached = [&] {
          for (const Impl::Joint& f : w.fingers)
            if (std::abs(w.d->qpos[f.qpos] - w.finger_target) > 0.001)
              return false;
          return true;
        };
        while (w.d->time - t0 < w.options.gripper_cap && !reached()) {
          w.step();
          sample();
        }
        break;
      }
      case motion::TrajectorySegment::Kind::Effect:
        if (seg.body >= 0)
          w.scene.bodies.at(static_cast<std::size_t>(seg.body)).properties[seg.property] =
              seg.value;
        break;
    }
    if (w.grasped >= 0 && w.held() != w.grasped && report.lost < 0)
      report.lost = w.grasped;
  }
  w.hold_still();
  if (frames)
    frames->push_back(scene());
  report.seconds = w.d->time - start;
  return report;
}

SettleReport PhysicsWorld::settle(std::vector<world::Scene>* frames, double frame_period) {
  Impl& w = *impl_;
  w.hold_still();
  const PhysicsOptions& o = w.options;
  const double t0 = w.d->time;
  double next_frame = t0 + frame_period;
  double quiet = 0.0;
  SettleReport report;
  while (w.d->time - t0 < o.settle_cap) {
    w.step();
    const auto [lin, ang] = w.fastest_body();
    quiet = lin < o.settle_linear && ang < o.settle_angular ? quiet + o.timestep : 0.0;
    if (frames && w.d->time >= next_frame) {
      frames->push_back(scene());
      next_frame += frame_period;
    }
    if (quiet >= o.settle_quiet && w.d->time - t0 >= o.settle_min) {
      report.settled = true;
      break;
    }
  }
  if (frames)
    frames->push_back(scene());
  report.seconds = w.d->time - t0;
  return report;
}

void PhysicsWorld::hold(double seconds) {
  Impl& w = *impl_;
  w.hold_still();
  const double t0 = w.d->time;
  while (w.d->time - t0 < seconds)
    w.step();
}

world::Scene PhysicsWorld::scene() const {
  return impl_->scene_now();
}

int PhysicsWorld::held_body() const {
  return impl_->held();
}

double PhysicsWorld::simulated_seconds() const {
  return impl_->d->time;
}
double PhysicsWorld::slept_seconds() const {
  return impl_->slept_s;
}
double PhysicsWorld::stepping_seconds() const {
  return impl_->stepping_s;
}
double PhysicsWorld::stepping_cpu_seconds() const {
  return impl_->stepping_cpu_s;
}
long long PhysicsWorld::steps() const {
  return impl_->steps;
}
std::pair<int, int> PhysicsWorld::peak_contacts() const {
  return {impl_->peak_contacts, impl_->peak_rows};
}
const std::string& PhysicsWorld::mjcf() const {
  return impl_->xml;
}
const PhysicsOptions& PhysicsWorld::options() const {
  return impl_->options;
}

std::vector<CompiledGeom> PhysicsWorld::compiled_geometry() const {
  const Impl& w = *impl_;
  std::vector<CompiledGeom> out;
  for (int g = 0; g < w.m->ngeom; ++g) {
    CompiledGeom c;
    c.owner = w.geom_owner[static_cast<std::size_t>(g)];
    const mjtNum* size = w.m->geom_size + 3 * g;
    switch (w.m->geom_type[g]) {
      case mjGEOM_PLANE:
        c.shape = world::Shape::box(2 * size[0], 2 * size[1], 0.0);
        break;
      case mjGEOM_BOX:
        c.shape = world::Shape::box(2 * size[0], 2 * size[1], 2 * size[2]);
        break;
      case mjGEOM_CYLINDER:
        c.shape = world::Shape::cylinder(size[0], 2 * size[1]);
        break;
      case mjGEOM_SPHERE:
        c.shape = world::Shape::sphere(size[0]);
        break;
      default:
        throw std::logic_error("physics: a geom of an unexpected type");
    }
    c.pose = pose_of_matrix(w.d->geom_xpos + 3 * g, w.d->geom_xmat + 9 * g);
    out.push_back(c);
  }
  return out;
}

void PhysicsWorld::place_robot(const world::JointVector& q, double gripper) {
  Impl& w = *impl_;
  for (int i = 0; i < world::kArmDof; ++i) {
    w.d->qpos[w.arm[i].qpos] = q[i];
    w.d->qvel[w.arm[i].dof] = 0.0;
  }
  for (const Impl::Joint& f : w.fingers) {
    w.d->qpos[f.qpos] = gripper / 2;
    w.d->qvel[f.dof] = 0.0;
  }
  w.reference = {q, world::JointVector::Zero(), world::JointVector::Zero()};
  w.finger_target = gripper / 2;
  mj_forward(w.m, w.d);
}

std::vector<RobotContact> PhysicsWorld::robot_contacts() const {
  const Impl& w = *impl_;
  std::vector<RobotContact> out;
  for (int c = 0; c < w.d->ncon; ++c) {
    const mjContact& k = w.d->contact[c];
    const GeomOwner& a = w.geom_owner[static_cast<std::size_t>(k.geom1)];
    const GeomOwner& b = w.geom_owner[static_cast<std::size_t>(k.geom2)];
    if ((a.kind == GeomOwner::Kind::Robot) == (b.kind == GeomOwner::Kind::Robot))
      continue;
    const GeomOwner& robot = a.kind == GeomOwner::Kind::Robot ? a : b;
    out.push_back({robot.index, a.kind == GeomOwner::Kind::Robot ? b : a, std::max(0.0, -k.dist)});
  }
  return out;
}

}  // namespace di::physics
