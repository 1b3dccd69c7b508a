#include "world/collision.h"

#include <fcl/broadphase/broadphase_dynamic_AABB_tree.h>
#include <fcl/narrowphase/collision.h>
#include <fcl/narrowphase/collision_object.h>

#include <cmath>
#include <vector>

namespace di::world {

namespace {

using FclObject = fcl::CollisionObjectd;

// FCL bounds a rotated shape by the cube around its bounding sphere; the broadphase and the
// self-collision pre-test prune far better with the tight box computed here.
class TightObject : public FclObject {
 public:
  TightObject(const std::shared_ptr<fcl::CollisionGeometryd>& geometry, const Shape& inflated,
              const Pose& pose = Pose::Identity())
      : FclObject(geometry, pose), shape_(inflated) {
    place(pose);
  }

  void place(const Pose& pose) {
    setTransform(pose);
    const Eigen::Matrix3d& r = pose.linear();
    Eigen::Vector3d half = Eigen::Vector3d::Zero();
    switch (shape_.kind) {
      case Shape::Kind::Box:
        half = r.cwiseAbs() * (shape_.size / 2);
        break;
      case Shape::Kind::Cylinder: {
        const Eigen::Vector3d a = r.col(2);
        const double rad = shape_.size.x(), len = shape_.size.z() / 2;
        for (int i = 0; i < 3; ++i) {
          half[i] = len * std::abs(a[i]) + rad * std::sqrt(std::max(0.0, 1.0 - a[i] * a[i]));
        }
        break;
      }
      case Shape::Kind::Sphere:
        half = Eigen::Vector3d::Constant(shape_.size.x());
        break;
    }
    aabb.min_ = pose.translation() - half;
    aabb.max_ = pose.translation() + half;
  }

  bool overlaps(const TightObject& o) const {
    return (aabb.min_.array() <= o.aabb.max_.array()).all() &&
           (o.aabb.min_.array() <= aabb.max_.array()).all();
  }

 private:
  Shape shape_;
};

Shape inflate(const Shape& s, double margin) {
  Shape out = s;
  if (s.kind == Shape::Kind::Box) {
    out.size.array() += 2 * margin;
  } else if (s.kind == Shape::Kind::Cylinder) {
    out.size.x() += margin;
    out.size.y() += margin;
    out.size.z() += 2 * margin;
  } else {
    out.size.array() += margin;
  }
  return out;
}

std::unique_ptr<TightObject> make_object(const Shape& s, double margin,
                                         const Pose& pose = Pose::Identity());

std::shared_ptr<fcl::CollisionGeometryd> make_geometry(const Shape& s, double margin) {
  switch (s.kind) {
    case Shape::Kind::Box:
      return std::make_shared<fcl::Boxd>(s.size.x() + 2 * margin, s.size.y() + 2 * margin,
                                         s.size.z() + 2 * margin);
    case Shape::Kind::Cylinder:
      return std::make_shared<fcl::Cylinderd>(s.size.x() + margin, s.size.z() + 2 * margin);
    case Shape::Kind::Sphere:
      return std::make_shared<fcl::Sphered>(s.size.x() + margin);
  }
  return nullptr;
}

std::unique_ptr<TightObject> make_object(const Shape& s, double margin, const Pose& pose) {
  return std::make_unique<TightObject>(make_geometry(s, margin), inflate(s, margin), pose);
}

double bounding_radius(const Shape& s) {
  if (s.kind == Shape::Kind::Cylinder) {
    return std::hypot(s.size.x(), s.size.z() / 2);
  }
  if (s.kind == Shape::Kind::Sphere) {
    return s.size.x();
  }
  return s.size.norm() / 2;
}

enum class EnvKind { Table, Fixture, Body };

struct EnvTag {
  EnvKind kind;
  int index;
};

struct RobotPart {
  int link;
  Pose origin;
  std::unique_ptr<TightObject> object;
};

// Narrow phase, reusing one request and result (their construction shows in profiles).
bool narrow(FclObject* a, FclObject* b) {
  static thread_local const fcl::CollisionRequestd request;
  static thread_local fcl::CollisionResultd result;
  result.clear();
  fcl::collide(a, b, request, result);
  return result.isCollision();
}

}  // namespace

struct CollisionChecker::Impl {
  Robot robot;
  CollisionOptions options;
  Scene scene;  // the parts the checker needs: names, base, attachment
  std::vector<RobotPart> parts;
  std::vector<std::pair<int, int>> self_pairs;
  std::vector<std::unique_ptr<TightObject>> env;
  std::vector<EnvTag> env_tags;
  fcl::DynamicAABBTreeCollisionManagerd manager;
  std::vector<char> ignored;
  std::unique_ptr<TightObject> attached;
  Pose tcp_to_body = Pose::Identity();
  double payload_radius = 0.0;
  std::vector<int> attached_checks;  // robot parts the grasped body is checked against
  double gripper = 0.08;
  mutable std::vector<Pose> frames;
  mutable long long checks = 0;

  struct Query {
    const Impl* self;
    FclObject* object;
    bool skip_table;
    bool hit = false;
    int env = -1;
  };

  static bool callback(FclObject* a, FclObject* b, void* data) {
    auto* q = static_cast<Query*>(data);
    FclObject* other = a == q->object ? b : a;
    const auto* tag = static_cast<const EnvTag*>(other->getUserData());
    if (tag->kind == EnvKind::Table && q->skip_table) {
      return false;
    }
    if (tag->kind == EnvKind::Body && q->self->ignored[static_cast<std::size_t>(tag->index)]) {
      return false;
    }
    if (narrow(q->object, other)) {
      q->hit = true;
      q->env = static_cast<int>(tag - q->self->env_tags.data());
      return true;
    }
    return false;
  }

  std::string env_name(int e) const {
    const EnvTag& t = env_tags[static_cast<std::size_t>(e)];
    switch (t.kind) {
      case EnvKind::Table:
        return "table";
      case EnvKind::Fixture:
        return scene.fixtures[static_cast<std::size_t>(t.index)].name;
      case EnvKind::Body:
        return scene.bodies[static_cast<std::size_t>(t.index)].name;
    }
    return "?";
  }

  void place_robot(const JointVector& q) const {
    robot.link_frames(q, gripper, frames);
    const auto& links = robot.links();
    for (const RobotPart& p : parts) {
      const Pose world =
          scene.robot.base * frames[static_cast<std::size_t>(links[p.link].frame)] * p.origin;
      p.object->place(world);
    }
    if (attached) {
      attached->place(scene.robot.base * frames[static_cast<std::size_t>(robot.tcp_frame())] *
                      tcp_to_body);
    }
  }

  // Returns the colliding pair as indices: robot part (or -2 for the grasped body), and either
  // another robot part (>= 0) or an environment object (encoded as -(e + 10)). {-1, -1}: free.
  std::pair<int, int> find_contact() const {
    for (std::size_t i = 0; i < parts.size(); ++i) {
      Query q{this, parts[i].object.get(), parts[i].link == 0};
      manager.collide(parts[i].object.get(), &q, &Impl::callback);
      if (q.hit) {
        return {static_cast<int>(i), -(q.env + 10)};
      }
    }
    if (attached) {
      Query q{this, attached.get(), false};
      manager.collide(attached.get(), &q, &Impl::callback);
      if (q.hit) {
        return {-2, -(q.env + 10)};
      }
      for (int i : attached_checks) {
        TightObject* o = parts[static_cast<std::size_t>(i)].object.get();
        if (attached->overlaps(*o) && narrow(attached.get(), o)) {
          return {-2, i};
        }
      }
    }
    for (const auto& [i, j] : self_pairs) {
      TightObject* a = parts[static_cast<std::size_t>(i)].object.get();
      TightObject* b = parts[static_cast<std::size_t>(j)].object.get();
      if (a->overlaps(*b) && narrow(a, b)) {
        return {i, j};
      }
    }
    return {-1, -1};
  }

  void build_env() {
    manager.clear();
    env.clear();
    env_tags.clear();
    // Tags are referenced by pointer from the FCL objects: reserve so they never move.
    env_tags.reserve(1 + scene.fixtures.size() * 5 + scene.bodies.size());
    auto add = [&](const Shape& shape, const Pose& pose, EnvKind kind, int index) {
      auto o = make_object(shape, 0.0, pose);
      env_tags.push_back({kind, index});
      o->setUserData(&env_tags.back());
      env.push_back(std::move(o));
    };
    Pose table = scene.table.pose;
    table.translation() -= table.linear().col(2) * (scene.table.extents.z() / 2);
    add(Shape::box(scene.table.extents.x(), scene.table.extents.y(), scene.table.extents.z()),
        table, EnvKind::Table, 0);
    for (std::size_t i = 0; i < scene.fixtures.size(); ++i) {
      for (const PlacedShape& ps : fixture_geometry(scene.fixtures[i])) {
        add(ps.shape, scene.fixtures[i].pose * ps.origin, EnvKind::Fixture, static_cast<int>(i));
      }
    }
    for (std::size_t i = 0; i < scene.bodies.size(); ++i) {
      if (!scene.holding(static_cast<int>(i))) {
        add(scene.bodies[i].shape(), scene.bodies[i].pose, EnvKind::Body, static_cast<int>(i));
      }
    }
    std::vector<FclObject*> raw;
    for (auto& o : env) {
      raw.push_back(o.get());
    }
    manager.registerObjects(raw);
    manager.setup();
    ignored.assign(scene.bodies.size(), 0);

    attached.reset();
    payload_radius = 0.0;
    if (scene.robot.attached) {
      const Body& b = scene.bodies.at(static_cast<std::size_t>(scene.robot.attached->body));
      attached = make_object(b.shape(), options.margin);
      tcp_to_body = scene.robot.attached->tcp_to_body;
      payload_radius = tcp_to_body.translation().norm() + bounding_radius(b.shape());
    }
    gripper = scene.robot.gripper;
  }

  void build_robot() {
    const auto& links = robot.links();
    for (std::size_t l = 0; l < links.size(); ++l) {
      for (const PlacedShape& ps : links[l].geometry) {
        parts.push_back({static_cast<int>(l), ps.origin, make_object(ps.shape, options.margin)});
      }
    }
    const int hand = robot.hand_link();
    for (std::size_t i = 0; i < parts.size(); ++i) {
      const int l = parts[i].link;
      if (l != hand && !links[static_cast<std::size_t>(l)].finger && !robot.adjacent(l, hand)) {
        attached_checks.push_back(static_cast<int>(i));
      }
    }
    // Self pairs: not adjacent, and apart at home with the gripper open (pairs that touch there
    // are the ones the simplified shapes cannot separate).
    robot.link_frames(robot.home(), robot.max_gripper_width(), frames);
    for (const RobotPart& p : parts) {
      p.object->place(frames[static_cast<std::size_t>(links[p.link].frame)] * p.origin);
    }
    for (std::size_t i = 0; i < parts.size(); ++i) {
      for (std::size_t j = i + 1; j < parts.size(); ++j) {
        if (robot.adjacent(parts[i].link, parts[j].link)) {
          continue;
        }
        if (narrow(parts[i].object.get(), parts[j].object.get())) {
          continue;
        }
        self_pairs.emplace_back(static_cast<int>(i), static_cast<int>(j));
      }
    }
  }
};

CollisionChecker::CollisionChecker(const Robot& robot, const Scene& scene, CollisionOptions options)
    : impl_(std::make_unique<Impl>()) {
  impl_->robot = robot;
  impl_->options = options;
  impl_->build_robot();
  set_scene(scene);
}

CollisionChecker::~CollisionChecker() = default;
CollisionChecker::CollisionChecker(CollisionChecker&&) noexcept = default;
CollisionChecker& CollisionChecker::operator=(CollisionChecker&&) noexcept = default;

void CollisionChecker::set_scene(const Scene& scene) {
  impl_->scene = scene;
  impl_->build_env();
}

void CollisionChecker::set_ignored(int body, bool ignored) {
  impl_->ignored.at(static_cast<std::size_t>(body)) = ignored ? 1 : 0;
}

void CollisionChecker::clear_ignored() {
  std::fill(impl_->ignored.begin(), impl_->ignored.end(), 0);
}

void CollisionChecker::set_gripper(double width) {
  impl_->gripper = width;
}

bool CollisionChecker::valid(const JointVector& q) const {
  ++impl_->checks;
  if (!impl_->robot.within_limits(q)) {
    return false;
  }
  impl_->place_robot(q);
  return impl_->find_contact().first == -1;
}

std::optional<std::pair<std::string, std::string>> CollisionChecker::first_contact(
    const JointVector& q) const {
  ++impl_->checks;
  if (!impl_->robot.within_limits(q)) {
    return std::make_pair(std::string("joint limits"), std::string());
  }
  impl_->place_robot(q);
  const auto [a, b] = impl_->find_contact();
  if (a == -1) {
    return std::nullopt;
  }
  const auto& links = impl_->robot.links();
  auto part_name = [&](int i) {
    if (i == -2) {
      return impl_->scene.bodies.at(static_cast<std::size_t>(impl_->scene.robot.attached->body))
          .name;
    }
    return links[static_cast<std::size_t>(impl_->parts[static_cast<std::size_t>(i)].link)].name;
  };
  return std::make_pair(part_name(a), b >= 0 ? part_name(b) : impl_->env_name(-b - 10));
}

std::optional<std::string> CollisionChecker::hand_contact(const Pose& tcp,
                                                          double gripper_width) const {
  Impl& m = *impl_;
  m.robot.link_frames(m.robot.home(), gripper_width, m.frames);
  const Pose tcp_to_world = tcp * m.frames[static_cast<std::size_t>(m.robot.tcp_frame())].inverse();
  const auto& links = m.robot.links();
  const int hand = m.robot.hand_link();
  for (const RobotPart& p : m.parts) {
    const RobotLink& link = links[static_cast<std::size_t>(p.link)];
    if (p.link != hand && !link.finger)
      continue;
    p.object->place(tcp_to_world * m.frames[static_cast<std::size_t>(link.frame)] * p.origin);
    Impl::Query q{&m, p.object.get(), false};
    m.manager.collide(p.object.get(), &q, &Impl::callback);
    if (q.hit)
      return m.env_name(q.env);
  }
  return std::nullopt;
}

long long CollisionChecker::checks() const {
  return impl_->checks;
}
const Robot& CollisionChecker::robot() const {
  return impl_->robot;
}
const CollisionOptions& CollisionChecker::options() const {
  return impl_->options;
}
double CollisionChecker::payload_radius() const {
  return impl_->payload_radius;
}
int CollisionChecker::self_pairs() const {
  return static_cast<int>(impl_->self_pairs.size());
}

}  // namespace di::world
