#include "world/scene_io.h"

#include <fmt/format.h>

#include <cmath>
#include <set>

#include "core/error.h"
#include "core/files.h"

namespace di::world {

namespace {

constexpr const char* kKind = "scene";
constexpr int kVersion = 1;

[[noreturn]] void fail(const std::string& where, const std::string& what) {
  throw InputError(fmt::format("{}: {}", where, what));
}

const Json& member(const Json& j, const char* key, const std::string& where) {
  if (!j.is_object()) {
    fail(where, "expected an object");
  }
  auto it = j.find(key);
  if (it == j.end()) {
    fail(where, fmt::format("missing \"{}\"", key));
  }
  return *it;
}

double number(const Json& j, const std::string& where) {
  if (!j.is_number()) {
    fail(where, "expected a number");
  }
  const double v = j.get<double>();
  if (!std::isfinite(v)) {
    fail(where, "expected a finite number");
  }
  return v;
}

double positive(const Json& j, const std::string& where) {
  const double v = number(j, where);
  if (v <= 0.0) {
    fail(where, fmt::format("expected a positive number, got {}", v));
  }
  return v;
}

std::string text(const Json& j, const std::string& where) {
  if (!j.is_string() || j.get<std::string>().empty()) {
    fail(where, "expected a non-empty string");
  }
  return j.get<std::string>();
}

template <int N>
Eigen::Matrix<double, N, 1> vec(const Json& j, const std::string& where) {
  if (!j.is_array() || j.size() != N) {
    fail(where, fmt::format("expected an array of {} numbers", N));
  }
  Eigen::Matrix<double, N, 1> v;
  for (int i = 0; i < N; ++i) {
    v[i] = number(j[static_cast<std::size_t>(i)], fmt::format("{}[{}]", where, i));
  }
  return v;
}

Json vec_to_json(const Eigen::VectorXd& v) {
  Json a = Json::array();
  for (Eigen::Index i = 0; i < v.size(); ++i) {
    a.push_back(v[i]);
  }
  return a;
}

Properties properties_from_json(const Json& parent, const std::string& where) {
  Properties props;
  auto it = parent.find("properties");
  if (it == parent.end()) {
    return props;
  }
  if (!it->is_object()) {
    fail(where + ".properties", "expected an object of numbers");
  }
  for (const auto& [k, v] : it->items()) {
    props[k] = number(v, fmt::format("{}.properties.{}", where, k));
  }
  return props;
}

Json properties_to_json(const Properties& p) {
  Json j = Json::object();
  for (const auto& [k, v] : p) {
    j[k] = v;
  }
  return j;
}

}  // namespace

Json pose_to_json(const Pose& p) {
  const Eigen::Quaterniond q(p.linear());
  return Json{{"position", vec_to_json(p.translation())},
              {"quaternion", Json::array({q.x(), q.y(), q.z(), q.w()})}};
}

Pose pose_from_json(const Json& j, const std::string& where) {
  Pose p = Pose::Identity();
  p.translation() = vec<3>(member(j, "position", where), where + ".position");
  if (j.contains("quaternion")) {
    const Eigen::Vector4d q = vec<4>(j["quaternion"], where + ".quaternion");
    if (q.norm() < 1e-9) {
      fail(where + ".quaternion", "zero quaternion");
    }
    p.linear() = Eigen::Quaterniond(q[3], q[0], q[1], q[2]).normalized().toRotationMatrix();
  }
  return p;
}

Json scene_to_json(const Scene& s) {
  Json j;
  j["format"] = format_tag(kKind, kVersion);
  j["table"] = {{"pose", pose_to_json(s.table.pose)}, {"size", vec_to_json(s.table.extents)}};
  Json robot = {{"base", pose_to_json(s.robot.base)},
                {"joints", vec_to_json(s.robot.joints)},
                {"gripper", s.robot.gripper}};
  if (s.robot.attached) {
    robot["attached"] = {
        {"body", s.bodies.at(static_cast<std::size_t>(s.robot.attached->body)).name},
        {"tcp_to_body", pose_to_json(s.robot.attached->tcp_to_body)}};
  }
  j["robot"] = robot;
  Json fixtures = Json::array();
  for (const Fixture& f : s.fixtures) {
    fixtures.push_back({{"name", f.name},
                        {"kind", std::string(to_string(f.kind))},
                        {"size", vec_to_json(f.extents)},
                        {"pose", pose_to_json(f.pose)},
                        {"properties", properties_to_json(f.properties)}});
  }
  j["fixtures"] = fixtures;
  Json bodies = Json::array();
  for (const Body& b : s.bodies) {
    Json jb = {{"name", b.name}, {"kind", std::string(to_string(b.kind))}};
    if (b.kind == Body::Kind::Box) {
      jb["size"] = vec_to_json(b.extents);
    } else {
      jb["radius"] = b.radius();
      jb["height"] = b.height();
    }
    jb["pose"] = pose_to_json(b.pose);
    jb["properties"] = properties_to_json(b.properties);
    bodies.push_back(jb);
  }
  j["bodies"] = bodies;
  return j;
}

Scene scene_from_json(const Json& json, const std::string& source) {
  check_format(json, kKind, kVersion, source);
  Scene s;
  std::set<std::string> names;
  if (json.contains("table")) {
    const std::string w = source + ": table";
    const Json& t = json["table"];
    s.table.pose = pose_from_json(member(t, "pose", w), w + ".pose");
    const Eigen::Vector3d size = vec<3>(member(t, "size", w), w + ".size");
    if ((size.array() <= 0).any()) {
      fail(w + ".size", "every extent must be positive");
    }
    s.table.extents = size;
  }
  {
    const std::string w = source + ": robot";
    const Json& r = member(json, "robot", source);
    if (r.contains("base")) {
      s.robot.base = pose_from_json(r["base"], w + ".base");
    }
    s.robot.joints = vec<kArmDof>(member(r, "joints", w), w + ".joints");
    if (r.contains("gripper")) {
      s.robot.gripper = number(r["gripper"], w + ".gripper");
      if (s.robot.gripper < 0.0) {
        fail(w + ".gripper", "the gripper opening cannot be negative");
      }
    }
  }
  if (json.contains("fixtures")) {
    const Json& fs = json["fixtures"];
    if (!fs.is_array()) {
      fail(source + ": fixtures", "expected an array");
    }
    for (std::size_t i = 0; i < fs.size(); ++i) {
      const std::string w = fmt::format("{}: fixtures[{}]", source, i);
      Fixture f;
      f.name = text(member(fs[i], "name", w), w + ".name");
      if (!names.insert(f.name).second) {
        fail(w + ".name", fmt::format("duplicate name '{}'", f.name));
      }
      const std::string kind = text(member(fs[i], "kind", w), w + ".kind");
      auto k = fixture_kind_from_string(kind);
      if (!k) {
        fail(w + ".kind", fmt::format("unknown fixture kind '{}' (zone, plate, tray, sink, stove, "
                                      "bin, pen_holder, peg)",
                                      kind));
      }
      f.kind = *k;
      f.extents = vec<3>(member(fs[i], "size", w), w + ".size");
      if (f.extents.x() <= 0 || f.extents.y() <= 0 || f.extents.z() < 0) {
        fail(w + ".size", "footprint must be positive and height non-negative");
      }
      f.pose = pose_from_json(member(fs[i], "pose", w), w + ".pose");
      f.properties = properties_from_json(fs[i], w);
      s.fixtures.push_back(std::move(f));
    }
  }
  if (json.contains("bodies")) {
    const Json& bs = json["bodies"];
    if (!bs.is_array()) {
      fail(source + ": bodies", "expected an array");
    }
    for (std::size_t i = 0; i < bs.size(); ++i) {
      const std::string w = fmt::format("{}: bodies[{}]", source, i);
      Body b;
      b.name = text(member(bs[i], "name", w), w + ".name");
      if (!names.insert(b.name).second) {
        fail(w + ".name", fmt::format("duplicate name '{}'", b.name));
      }
      const std::string kind = text(member(bs[i], "kind", w), w + ".kind");
      auto k = body_kind_from_string(kind);
      if (!k) {
        fail(w + ".kind", fmt::format("unknown body kind '{}' (box, cylinder, disc)", kind));
      }
      b.kind = *k;
      if (b.kind == Body::Kind::Box) {
        b.extents = vec<3>(member(bs[i], "size", w), w + ".size");
        if ((b.extents.array() <= 0).any()) {
          fail(w + ".size", "every extent must be positive");
        }
      } else {
        const double r = positive(member(bs[i], "radius", w), w + ".radius");
        const double h = positive(member(bs[i], "height", w), w + ".height");
        b.extents = Eigen::Vector3d(2 * r, 2 * r, h);
      }
      b.pose = pose_from_json(member(bs[i], "pose", w), w + ".pose");
      b.properties = properties_from_json(bs[i], w);
      s.bodies.push_back(std::move(b));
    }
  }
  if (const Json& r = json["robot"]; r.contains("attached") && !r["attached"].is_null()) {
    const std::string w = source + ": robot.attached";
    const std::string name = text(member(r["attached"], "body", w), w + ".body");
    const int index = s.find_body(name);
    if (index < 0) {
      fail(w + ".body", fmt::format("no body named '{}'", name));
    }
    Attachment a;
    a.body = index;
    a.tcp_to_body = pose_from_json(member(r["attached"], "tcp_to_body", w), w + ".tcp_to_body");
    s.robot.attached = a;
  }
  return s;
}

Scene load_scene(const std::string& path) {
  return scene_from_json(parse_json(read_file(path), path), path);
}

void save_scene(const Scene& scene, const std::string& path) {
  write_file_atomically(path, scene_to_json(scene).dump(2) + "\n");
}

}  // namespace di::world
