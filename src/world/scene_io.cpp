#include "world/scene_io.h"

#include <fmt/format.h>

#include <set>

#include "core/error.h"
#include "core/files.h"

namespace di::world {

namespace {

constexpr const char* kKind = "scene";
constexpr int kVersion = 1;
// Sanity bounds: a tabletop scene in metres. Larger numbers are typos or unit errors, and would
// only reach the geometry code as overflowing products.
constexpr double kMaxJointValue = 100.0;  // radians; the robot's own limits are checked apart

template <int N>
Eigen::Matrix<double, N, 1> vec(const JsonField& j, double lo, double hi) {
  const std::vector<JsonField> e = j.elements(N, N);
  Eigen::Matrix<double, N, 1> v;
  for (int i = 0; i < N; ++i)
    v[i] = e[static_cast<std::size_t>(i)].number_in(lo, hi);
  return v;
}

Json vec_to_json(const Eigen::VectorXd& v) {
  Json a = Json::array();
  for (Eigen::Index i = 0; i < v.size(); ++i) {
    a.push_back(v[i]);
  }
  return a;
}

Json properties_to_json(const Properties& p) {
  Json j = Json::object();
  for (const auto& [k, v] : p) {
    j[k] = v;
  }
  return j;
}

template <class Parse>
auto kind_from_json(const JsonField& j, Parse parse, const char* what, const char* known) {
  const std::string text = j.text();
  const auto kind = parse(text);
  if (!kind)
    j.fail(fmt::format("unknown {} '{}' ({})", what, text, known));
  return *kind;
}

}  // namespace

Eigen::Vector3d extents_from_json(const JsonField& j, bool flat_allowed) {
  const Eigen::Vector3d v = vec<3>(j, 0.0, kMaxExtent);
  if (v.x() <= 0 || v.y() <= 0 || (!flat_allowed && v.z() <= 0))
    j.fail(flat_allowed ? "footprint must be positive and height non-negative"
                        : "every extent must be positive");
  return v;
}

Properties properties_from_json(const JsonField& j) {
  Properties props;
  for (const auto& [key, value] : j.members())
    props[key] = value.number_in(-kMaxPropertyValue, kMaxPropertyValue);
  return props;
}

Json pose_to_json(const Pose& p) {
  const Eigen::Quaterniond q(p.linear());
  return Json{{"position", vec_to_json(p.translation())},
              {"quaternion", Json::array({q.x(), q.y(), q.z(), q.w()})}};
}

Pose pose_from_json(const JsonField& j) {
  Pose p = Pose::Identity();
  p.translation() = vec<3>(j["position"], -kMaxCoordinate, kMaxCoordinate);
  if (const auto qj = j.optional("quaternion")) {
    const Eigen::Vector4d q = vec<4>(*qj, -kMaxCoordinate, kMaxCoordinate);
    if (q.norm() < 1e-9)
      qj->fail("not a rotation (zero quaternion)");
    p.linear() = Eigen::Quaterniond(q[3], q[0], q[1], q[2]).normalized().toRotationMatrix();
  }
  return p;
}

Pose pose_from_json(const Json& j, const std::string& where) {
  return pose_from_json(JsonField::described(j, where));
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

Scene scene_from_json(const JsonField& json) {
  json.check_format(kKind, kVersion);
  Scene s;
  NameScope names("name of a body or fixture");
  if (const auto t = json.optional("table")) {
    s.table.pose = pose_from_json((*t)["pose"]);
    s.table.extents = extents_from_json((*t)["size"], false);
  }
  const JsonField r = json["robot"];
  if (const auto base = r.optional("base"))
    s.robot.base = pose_from_json(*base);
  s.robot.joints = vec<kArmDof>(r["joints"], -kMaxJointValue, kMaxJointValue);
  if (const auto g = r.optional("gripper"))
    s.robot.gripper = g->number_in(0.0, kMaxExtent);
  if (const auto fixtures = json.optional("fixtures")) {
    for (const JsonField& fj : fixtures->elements()) {
      Fixture f;
      f.name = fj["name"].declared_name(names);
      f.kind = kind_from_json(fj["kind"], fixture_kind_from_string, "fixture kind",
                              "zone, plate, tray, sink, stove, bin, pen_holder, peg");
      f.extents = extents_from_json(fj["size"], true);
      f.pose = pose_from_json(fj["pose"]);
      if (const auto props = fj.optional("properties"))
        f.properties = properties_from_json(*props);
      s.fixtures.push_back(std::move(f));
    }
  }
  if (const auto bodies = json.optional("bodies")) {
    for (const JsonField& bj : bodies->elements()) {
      Body b;
      b.name = bj["name"].declared_name(names);
      b.kind =
          kind_from_json(bj["kind"], body_kind_from_string, "body kind", "box, cylinder, disc");
      if (b.kind == Body::Kind::Box) {
        b.extents = extents_from_json(bj["size"], false);
      } else {
        const JsonField radius = bj["radius"], height = bj["height"];
        const double rv = radius.number_in(0.0, kMaxExtent / 2);
        const double hv = height.number_in(0.0, kMaxExtent);
        if (rv <= 0)
          radius.fail("expected a positive number");
        if (hv <= 0)
          height.fail("expected a positive number");
        b.extents = Eigen::Vector3d(2 * rv, 2 * rv, hv);
      }
      b.pose = pose_from_json(bj["pose"]);
      if (const auto props = bj.optional("properties"))
        b.properties = properties_from_json(*props);
      s.bodies.push_back(std::move(b));
    }
  }
  if (const auto a = r.optional("attached")) {
    const JsonField body = (*a)["body"];
    const int index = s.find_body(body.text());
    if (index < 0)
      body.fail(fmt::format("no body named '{}'", body.text()));
    Attachment attachment;
    attachment.body = index;
    attachment.tcp_to_body = pose_from_json((*a)["tcp_to_body"]);
    s.robot.attached = attachment;
  }
  return s;
}

Scene scene_from_json(const Json& json, const std::string& source) {
  return scene_from_json(JsonField(json, source));
}

Scene load_scene(const std::string& path) {
  return scene_from_json(read_json_file(path), path);
}

void save_scene(const Scene& scene, const std::string& path) {
  write_json_file(path, scene_to_json(scene), 2);
}

}  // namespace di::world
