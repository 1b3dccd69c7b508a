#include "world/robot.h"

#include <fmt/format.h>

#include <console_bridge/console.h>
#include <urdf_parser/urdf_parser.h>

#include <algorithm>
#include <cctype>
#include <cmath>
#include <kdl/chain.hpp>
#include <kdl/chainiksolverpos_lma.hpp>
#include <kdl/frames.hpp>
#include <kdl/jntarray.hpp>
#include <map>
#include <numbers>
#include <string_view>

#include "core/data_dir.h"
#include "core/error.h"
#include "core/files.h"

namespace di::world {

struct FingerJoint {
  int link = 0;  // index into links
  Pose origin = Pose::Identity();
  Eigen::Vector3d axis = Eigen::Vector3d::UnitY();
  double upper = 0.04;
};

// One segment of the chain, for forward kinematics without KDL's Joint::pose: that caches the
// last rotation in mutable members, so two threads using one Robot race on it (wrong frames, seen
// as results that changed with the thread count). This is the same arithmetic, with no state.
struct SegmentModel {
  bool revolute = false;
  KDL::Vector origin;  // of the joint axis, in the parent frame
  KDL::Vector axis;    // unit
  KDL::Frame tip;      // the child frame in the joint frame (KDL::Segment's f_tip)
  // KDL::Segment::pose(q): for a revolute joint the joint frame is (Rot2(axis, q), origin).
  KDL::Frame pose(double q) const {
    return revolute ? KDL::Frame(KDL::Rotation::Rot2(axis, q), origin) * tip : tip;
  }
};

struct Robot::Impl {
  std::string name;
  // For IK only, and copied for each call: KDL's solvers evaluate its joints, whose pose cache is
  // not thread-safe (see SegmentModel).
  KDL::Chain chain;
  std::vector<SegmentModel> segments;
  JointVector lower, upper, home;
  std::vector<std::string> joint_names;  // of the revolute joints, base first
  std::vector<RobotLink> links;
  std::vector<FingerJoint> fingers;
  std::vector<char> adjacency;  // links.size()^2
  int hand_link = -1;
  int hand_frame = 0;
  int tcp_frame = 0;
  int frame_count = 0;
  // Per revolute joint: sum of the link offsets after it, the reach of the tcp from its axis.
  JointVector reach;
};

namespace {

KDL::Frame to_kdl(const urdf::Pose& p) {
  return KDL::Frame(
      KDL::Rotation::Quaternion(p.rotation.x, p.rotation.y, p.rotation.z, p.rotation.w),
      KDL::Vector(p.position.x, p.position.y, p.position.z));
}

Pose to_eigen(const urdf::Pose& p) {
  Pose out = Pose::Identity();
  out.translation() = Eigen::Vector3d(p.position.x, p.position.y, p.position.z);
  out.linear() = Eigen::Quaterniond(p.rotation.w, p.rotation.x, p.rotation.y, p.rotation.z)
                     .normalized()
                     .toRotationMatrix();
  return out;
}

Pose to_eigen(const KDL::Frame& f) {
  Pose out = Pose::Identity();
  for (int r = 0; r < 3; ++r) {
    for (int c = 0; c < 3; ++c) {
      out.linear()(r, c) = f.M(r, c);
    }
    out.translation()(r) = f.p(r);
  }
  return out;
}

KDL::Frame to_kdl(const Pose& p) {
  const Eigen::Matrix3d& m = p.linear();
  return KDL::Frame(KDL::Rotation(m(0, 0), m(0, 1), m(0, 2), m(1, 0), m(1, 1), m(1, 2), m(2, 0),
                                  m(2, 1), m(2, 2)),
                    KDL::Vector(p.translation().x(), p.translation().y(), p.translation().z()));
}

std::vector<PlacedShape> link_geometry(const urdf::Link& link, const std::string& source) {
  std::vector<PlacedShape> out;
  std::vector<urdf::CollisionSharedPtr> collisions = link.collision_array;
  if (collisions.empty() && link.collision) {
    collisions.push_back(link.collision);
  }
  for (const auto& c : collisions) {
    if (!c || !c->geometry) {
      continue;
    }
    PlacedShape placed;
    placed.origin = to_eigen(c->origin);
    switch (c->geometry->type) {
      case urdf::Geometry::BOX: {
        const auto& b = static_cast<const urdf::Box&>(*c->geometry);
        placed.shape = Shape::box(b.dim.x, b.dim.y, b.dim.z);
        break;
      }
      case urdf::Geometry::CYLINDER: {
        const auto& cy = static_cast<const urdf::Cylinder&>(*c->geometry);
        placed.shape = Shape::cylinder(cy.radius, cy.length);
        break;
      }
      case urdf::Geometry::SPHERE: {
        const auto& s = static_cast<const urdf::Sphere&>(*c->geometry);
        placed.shape = Shape::sphere(s.radius);
        break;
      }
      default:
        throw InputError(
            fmt::format("{}: link '{}': only box, cylinder and sphere collision geometry is "
                        "supported (meshes are not)",
                        source, link.name));
    }
    out.push_back(placed);
  }
  return out;
}

void wrap_into_limits(JointVector& q, const JointVector& lo, const JointVector& hi) {
  constexpr double kTwoPi = 2.0 * std::numbers::pi;
  for (int i = 0; i < kArmDof; ++i) {
    while (q[i] > hi[i] && q[i] - kTwoPi >= lo[i]) {
      q[i] -= kTwoPi;
    }
    while (q[i] < lo[i] && q[i] + kTwoPi <= hi[i]) {
      q[i] += kTwoPi;
    }
  }
}

// What a URDF may hold before urdfdom reads it: its XML parser recurses once per nesting level
// (60,000 levels overflow the stack) and its tree builder once per link, so both are capped here by
// a scan of the markup (comments, CDATA, declarations and quoted attribute values skipped).
constexpr int kMaxUrdfNesting = 256;
constexpr int kMaxUrdfLinks = 1000;

void check_urdf_markup(const std::string& xml, const std::string& path) {
  int depth = 0;
  int links = 0;
  int line = 1;
  const auto fail_at = [&](const std::string& what) {
    throw InputError(SourceLocation{path, line, 0}, what);
  };
  const auto skip_to = [&](std::size_t& i, std::string_view end) {
    const std::size_t at = xml.find(end, i);
    const std::size_t stop = at == std::string::npos ? xml.size() : at + end.size();
    line += static_cast<int>(std::count(xml.begin() + static_cast<std::ptrdiff_t>(i),
                                        xml.begin() + static_cast<std::ptrdiff_t>(stop), '\n'));
    i = stop;
  };
  for (std::size_t i = 0; i < xml.size();) {
    if (xml[i] == '\n')
      ++line;
    if (xml[i] != '<') {
      ++i;
      continue;
    }
    const std::string_view rest = std::string_view(xml).substr(i);
    if (rest.starts_with("<!--")) {
      skip_to(i, "-->");
    } else if (rest.starts_with("<![CDATA[")) {
      skip_to(i, "]]>");
    } else if (rest.starts_with("<?")) {
      skip_to(i, "?>");
    } else if (rest.starts_with("<!")) {
      skip_to(i, ">");
    } else if (rest.starts_with("</")) {
      --depth;
      skip_to(i, ">");
    } else {
      if (rest.starts_with("<link") && rest.size() > 5 &&
          (std::isspace(static_cast<unsigned char>(rest[5])) || rest[5] == '>' || rest[5] == '/'))
        ++links;
      // The end of the tag, past quoted attribute values.
      std::size_t j = i + 1;
      char quote = 0;
      for (; j < xml.size(); ++j) {
        if (xml[j] == '\n')
          ++line;
        if (quote != 0) {
          quote = xml[j] == quote ? 0 : quote;
        } else if (xml[j] == '"' || xml[j] == '\'') {
          quote = xml[j];
        } else if (xml[j] == '>') {
          break;
        }
      }
      if (j >= xml.size() || xml[j - 1] != '/')
        ++depth;
      i = j + 1;
    }
    if (depth > kMaxUrdfNesting)
      fail_at(fmt::format("XML elements nested more than {} deep", kMaxUrdfNesting));
    if (links > kMaxUrdfLinks)
      fail_at(fmt::format("more than {} links", kMaxUrdfLinks));
  }
}

}  // namespace

Robot Robot::load(const std::string& urdf_path, const std::string& base_link,
                  const std::string& tcp_link) {
  const std::string xml = read_file(urdf_path);
  check_urdf_markup(xml, urdf_path);
  // urdfdom reports through console_bridge on stderr ("Error document empty"); the InputError
  // below says what is wrong, in our terms.
  console_bridge::setLogLevel(console_bridge::CONSOLE_BRIDGE_LOG_NONE);
  urdf::ModelInterfaceSharedPtr model = urdf::parseURDF(xml);
  if (!model) {
    throw InputError(SourceLocation{urdf_path, 0, 0}, "not a valid URDF robot description");
  }
  auto impl = std::make_shared<Impl>();
  impl->name = model->getName();

  urdf::LinkConstSharedPtr tip = model->getLink(tcp_link);
  if (!tip) {
    throw InputError(SourceLocation{urdf_path, 0, 0}, fmt::format("no link '{}'", tcp_link));
  }
  if (!model->getLink(base_link)) {
    throw InputError(SourceLocation{urdf_path, 0, 0}, fmt::format("no link '{}'", base_link));
  }
  // Joints from the base to the tip, found by walking up from the tip.
  std::vector<urdf::JointConstSharedPtr> joints;
  for (urdf::LinkConstSharedPtr l = tip; l->name != base_link;) {
    urdf::JointConstSharedPtr j = l->parent_joint;
    if (!j) {
      throw InputError(
          fmt::format("{}: link '{}' is not below '{}'", urdf_path, tcp_link, base_link));
    }
    joints.push_back(j);
    l = model->getLink(j->parent_link_name);
  }
  std::reverse(joints.begin(), joints.end());

  std::vector<double> lo, hi;
  std::map<std::string, int> link_index;
  auto add_link = [&](const urdf::Link& l, int frame, int parent, bool finger) {
    RobotLink rl;
    rl.name = l.name;
    rl.frame = frame;
    rl.parent = parent;
    rl.finger = finger;
    rl.geometry = link_geometry(l, urdf_path);
    link_index[l.name] = static_cast<int>(impl->links.size());
    impl->links.push_back(std::move(rl));
  };
  add_link(*model->getLink(base_link), 0, -1, false);
  for (std::size_t k = 0; k < joints.size(); ++k) {
    const urdf::Joint& j = *joints[k];
    const KDL::Frame origin = to_kdl(j.parent_to_joint_origin_transform);
    const KDL::Vector axis = origin.M * KDL::Vector(j.axis.x, j.axis.y, j.axis.z);
    KDL::Joint kj(j.name, KDL::Joint::Fixed);
    switch (j.type) {
      case urdf::Joint::REVOLUTE:
      case urdf::Joint::CONTINUOUS:
        kj = KDL::Joint(j.name, origin.p, axis, KDL::Joint::RotAxis);
        impl->joint_names.push_back(j.name);
        lo.push_back(j.type == urdf::Joint::REVOLUTE && j.limits ? j.limits->lower
                                                                 : -std::numbers::pi);
        hi.push_back(j.type == urdf::Joint::REVOLUTE && j.limits ? j.limits->upper
                                                                 : std::numbers::pi);
        break;
      case urdf::Joint::FIXED:
        break;
      default:
        throw InputError(
            fmt::format("{}: joint '{}' between '{}' and '{}' must be revolute or fixed", urdf_path,
                        j.name, base_link, tcp_link));
    }
    impl->chain.addSegment(KDL::Segment(j.child_link_name, kj, origin));
    impl->segments.push_back({kj.getType() == KDL::Joint::RotAxis, kj.JointOrigin(), kj.JointAxis(),
                              kj.pose(0.0).Inverse() * origin});
    add_link(*model->getLink(j.child_link_name), static_cast<int>(k) + 1,
             link_index.at(j.parent_link_name), false);
  }
  if (static_cast<int>(lo.size()) != kArmDof) {
    throw InputError(SourceLocation{urdf_path, 0, 0},
                     fmt::format("expected {} revolute joints from '{}' to '{}', found {}", kArmDof,
                                 base_link, tcp_link, lo.size()));
  }
  for (int i = 0; i < kArmDof; ++i) {
    impl->lower[i] = lo[i];
    impl->upper[i] = hi[i];
  }
  impl->tcp_frame = static_cast<int>(joints.size());
  int frame = impl->tcp_frame + 1;

  // Prismatic joints hanging off the chain are the gripper's fingers.
  for (const auto& [name, joint] : model->joints_) {
    if (joint->type != urdf::Joint::PRISMATIC || !link_index.contains(joint->parent_link_name) ||
        link_index.contains(joint->child_link_name)) {
      continue;
    }
    const int parent = link_index.at(joint->parent_link_name);
    impl->hand_link = parent;
    impl->hand_frame = impl->links[parent].frame;
    FingerJoint fj;
    fj.origin = to_eigen(joint->parent_to_joint_origin_transform);
    fj.axis = Eigen::Vector3d(joint->axis.x, joint->axis.y, joint->axis.z).normalized();
    fj.upper = joint->limits ? joint->limits->upper : 0.04;
    fj.link = static_cast<int>(impl->links.size());
    add_link(*model->getLink(joint->child_link_name), frame++, parent, true);
    impl->fingers.push_back(fj);
  }
  if (impl->hand_link < 0) {
    // No gripper: the tcp's nearest link with geometry stands in for the hand.
    impl->hand_link = static_cast<int>(impl->links.size()) - 1;
    impl->hand_frame = impl->links.back().frame;
  }
  impl->frame_count = frame;

  // Adjacency through geometry-less links.
  const int n = static_cast<int>(impl->links.size());
  auto effective_parent = [&](int i) {
    int p = impl->links[i].parent;
    while (p >= 0 && impl->links[p].geometry.empty()) {
      p = impl->links[p].parent;
    }
    return p;
  };
  impl->adjacency.assign(static_cast<std::size_t>(n * n), 0);
  for (int i = 0; i < n; ++i) {
    impl->adjacency[i * n + i] = 1;
    const int p = effective_parent(i);
    if (p >= 0) {
      impl->adjacency[i * n + p] = impl->adjacency[p * n + i] = 1;
    }
  }
  // Fingers of one hand share a parent and slide towards each other: never a meaningful collision.
  for (const auto& a : impl->fingers) {
    for (const auto& b : impl->fingers) {
      impl->adjacency[a.link * n + b.link] = 1;
    }
  }

  // Reach from each joint's axis: the chain's offsets after it.
  int joint = kArmDof - 1;
  double sum = 0.0;
  for (int k = static_cast<int>(impl->chain.getNrOfSegments()) - 1; k >= 0; --k) {
    const KDL::Segment& s = impl->chain.getSegment(k);
    if (s.getJoint().getType() != KDL::Joint::Fixed) {
      impl->reach[joint--] = sum;
    }
    sum += s.getFrameToTip().p.Norm();
  }

  constexpr double kPi = std::numbers::pi;
  impl->home << 0.0, -kPi / 4, 0.0, -3 * kPi / 4, 0.0, kPi / 2, kPi / 4;
  for (int i = 0; i < kArmDof; ++i) {
    impl->home[i] = std::clamp(impl->home[i], impl->lower[i], impl->upper[i]);
  }
  Robot r;
  r.impl_ = std::move(impl);
  return r;
}

std::string Robot::default_urdf_path() {
  return data_path("robots/panda.urdf");
}

Robot Robot::panda() {
  static const Robot robot = load(default_urdf_path());
  return robot;
}

const std::string& Robot::name() const {
  return impl_->name;
}
const JointVector& Robot::lower() const {
  return impl_->lower;
}
const JointVector& Robot::upper() const {
  return impl_->upper;
}
const JointVector& Robot::home() const {
  return impl_->home;
}
double Robot::max_gripper_width() const {
  return impl_->fingers.empty() ? 0.0 : 2.0 * impl_->fingers.front().upper;
}
bool Robot::within_limits(const JointVector& q) const {
  return (q.array() >= impl_->lower.array() - kLimitTolerance).all() &&
         (q.array() <= impl_->upper.array() + kLimitTolerance).all();
}

const std::vector<std::string>& Robot::joint_names() const {
  return impl_->joint_names;
}

void Robot::check_configuration(const JointVector& q, double gripper,
                                const std::string& where) const {
  for (int i = 0; i < kArmDof; ++i) {
    const double lo = impl_->lower[i], hi = impl_->upper[i];
    if (!(q[i] >= lo - kLimitTolerance && q[i] <= hi + kLimitTolerance)) {
      throw InputError(fmt::format(
          "{}: joint {} ({}) is {:.6g} rad, outside the limits of {} [{:.6g}, {:.6g}]", where,
          i + 1, impl_->joint_names[static_cast<std::size_t>(i)], q[i], impl_->name, lo, hi));
    }
  }
  const double max_width = max_gripper_width();
  if (!(gripper >= 0.0 && gripper <= max_width + kLimitTolerance)) {
    throw InputError(
        fmt::format("{}: the gripper opening is {:.6g} m, outside the limits of {} [0, {:.6g}]",
                    where, gripper, impl_->name, max_width));
  }
}
const std::vector<RobotLink>& Robot::links() const {
  return impl_->links;
}
int Robot::find_link(const std::string& name) const {
  for (std::size_t i = 0; i < impl_->links.size(); ++i) {
    if (impl_->links[i].name == name) {
      return static_cast<int>(i);
    }
  }
  return -1;
}
int Robot::hand_link() const {
  return impl_->hand_link;
}
bool Robot::adjacent(int a, int b) const {
  const int n = static_cast<int>(impl_->links.size());
  return impl_->adjacency[a * n + b] != 0;
}
int Robot::tcp_frame() const {
  return impl_->tcp_frame;
}

void Robot::link_frames(const JointVector& q, double gripper_width,
                        std::vector<Pose>& frames) const {
  const Impl& m = *impl_;
  frames.resize(static_cast<std::size_t>(m.frame_count));
  frames[0] = Pose::Identity();
  KDL::Frame f = KDL::Frame::Identity();
  int j = 0;
  for (std::size_t k = 0; k < m.segments.size(); ++k) {
    const SegmentModel& s = m.segments[k];
    f = f * s.pose(s.revolute ? q[j++] : 0.0);
    frames[k + 1] = to_eigen(f);
  }
  const double d =
      std::clamp(gripper_width / 2.0, 0.0, m.fingers.empty() ? 0.0 : m.fingers[0].upper);
  for (const FingerJoint& fj : m.fingers) {
    Pose local = fj.origin;
    local.translation() += fj.origin.linear() * (fj.axis * d);
    frames[static_cast<std::size_t>(m.links[fj.link].frame)] = frames[m.hand_frame] * local;
  }
}

Pose Robot::tcp_pose(const JointVector& q) const {
  KDL::Frame f = KDL::Frame::Identity();
  int j = 0;
  for (const SegmentModel& s : impl_->segments)
    f = f * s.pose(s.revolute ? q[j++] : 0.0);
  return to_eigen(f);
}

JointVector Robot::random_configuration(Rng& rng) const {
  JointVector q;
  for (int i = 0; i < kArmDof; ++i) {
    q[i] = rng.uniform(impl_->lower[i], impl_->upper[i]);
  }
  return q;
}

std::optional<JointVector> Robot::ik(const Pose& target, const JointVector& seed, Rng& rng,
                                     const IkOptions& options) const {
  return ik_filtered(target, seed, rng, nullptr, options);
}

std::optional<JointVector> Robot::ik_filtered(const Pose& target, const JointVector& seed, Rng& rng,
                                              const std::function<bool(const JointVector&)>& accept,
                                              const IkOptions& options) const {
  Eigen::Matrix<double, 6, 1> weights;
  weights << 1.0, 1.0, 1.0, 0.5, 0.5, 0.5;
  const KDL::Chain chain = impl_->chain;  // this call's own joint caches (see SegmentModel)
  KDL::ChainIkSolverPos_LMA solver(chain, weights, 1e-6, 200, 1e-15);
  const KDL::Frame goal = to_kdl(target);
  KDL::JntArray q_init(kArmDof), q_out(kArmDof);
  for (int attempt = 0; attempt <= options.restarts; ++attempt) {
    const JointVector start = attempt == 0 ? seed : random_configuration(rng);
    for (int i = 0; i < kArmDof; ++i) {
      q_init(i) = start[i];
    }
    solver.CartToJnt(q_init, goal, q_out);
    JointVector q;
    for (int i = 0; i < kArmDof; ++i) {
      q[i] = q_out(i);
    }
    wrap_into_limits(q, impl_->lower, impl_->upper);
    if (!within_limits(q)) {
      continue;
    }
    const Pose reached = tcp_pose(q);
    const double dp = (reached.translation() - target.translation()).norm();
    const double dr = Eigen::AngleAxisd(reached.linear().transpose() * target.linear()).angle();
    if (dp > options.position_tolerance || std::abs(dr) > options.orientation_tolerance) {
      continue;
    }
    if (accept && !accept(q)) {
      continue;
    }
    return q;
  }
  return std::nullopt;
}

JointVector Robot::sweep_radii(double payload_radius) const {
  // Beyond the tcp: the hand's half-width, or the grasped body if larger.
  const double beyond = std::max(0.11, payload_radius + 0.02);
  return impl_->reach.array() + beyond;
}

}  // namespace di::world
