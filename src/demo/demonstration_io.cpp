// demonstration@1 files: writing, and reading every field through the checked readers of
// core/json.h. Kept apart from recording and abstraction (demonstration.cpp), so that the loader
// needs only the vocabulary's signature and the scene reader (the fuzz build compiles just this).
#include <fmt/format.h>

#include <algorithm>
#include <set>

#include "core/error.h"
#include "demo/demonstration.h"
#include "tamp/signature.h"
#include "world/scene_io.h"

namespace di::demo {

namespace {

constexpr const char* kKind = "demonstration";
constexpr int kFormatVersion = 1;

DemoObject object_from_json(const JsonField& j, const world::Scene& setting) {
  const tamp::Signature& sig = tamp::standard_signature();
  DemoObject o;
  o.name = j["name"].name();
  const JsonField type = j["type"];
  o.type = type.text();
  if (!sig.types.find_type(o.type))
    type.fail(fmt::format("'{}' is not a type of the vocabulary", o.type));
  if (const auto fixture = j.optional("fixture"))
    o.fixture = fixture->boolean();
  const JsonField shape = j["shape"];
  o.shape = shape.text();
  o.size = world::extents_from_json(j["size"], o.fixture);
  if (o.fixture) {
    if (setting.find_fixture(o.name) < 0)
      j.fail(fmt::format("fixture '{}' is not in the setting", o.name));
  } else if (!world::body_kind_from_string(o.shape)) {
    shape.fail(fmt::format("unknown shape '{}' (box, cylinder or disc)", o.shape));
  }
  return o;
}

Frame frame_from_json(const JsonField& j, const std::vector<const DemoObject*>& movable,
                      const std::set<std::string>& names) {
  Frame f;
  f.time = j["time"].number();
  const JsonField objects = j["objects"];
  for (const DemoObject* o : movable) {
    if (!objects.has(o->name.c_str()))
      objects.fail(fmt::format("missing the pose of '{}'", o->name));
    const JsonField oj = objects[o->name.c_str()];
    f.poses.push_back(world::pose_from_json(oj));
    f.properties.push_back(oj.has("properties") ? world::properties_from_json(oj["properties"])
                                                : world::Properties{});
  }
  for (const auto& [key, value] : objects.members()) {
    if (!names.contains(key))
      value.fail(fmt::format("unknown object '{}'", key));
  }
  const JsonField robot = j["robot"];
  const std::vector<JsonField> joints = robot["joints"].elements(7, 7);
  for (std::size_t k = 0; k < joints.size(); ++k)
    f.joints[static_cast<Eigen::Index>(k)] = joints[k].number();
  f.gripper = robot["gripper"].number();
  if (f.gripper < 0)
    robot["gripper"].fail("negative gripper width");
  return f;
}

ActionSegment action_from_json(const JsonField& j, const std::vector<DemoObject>& objects,
                               int frame_count) {
  const tamp::Signature& sig = tamp::standard_signature();
  ActionSegment a;
  const JsonField name = j["name"];
  a.action = name.text();
  const auto id = sig.find_action(a.action);
  if (!id)
    name.fail(fmt::format("unknown action '{}'", a.action));
  const auto& types = sig.actions[static_cast<std::size_t>(*id)].parameter_types;
  const JsonField args = j["args"];
  const std::vector<JsonField> given = args.elements();
  if (given.size() != types.size()) {
    args.fail(
        fmt::format("'{}' takes {} argument(s), got {}", a.action, types.size(), given.size()));
  }
  for (std::size_t k = 0; k < given.size(); ++k) {
    const std::string arg = given[k].text();
    const auto it = std::find_if(objects.begin(), objects.end(),
                                 [&](const DemoObject& o) { return o.name == arg; });
    if (it == objects.end())
      given[k].fail(fmt::format("unknown object '{}'", arg));
    if (!sig.is_a(it->type, types[k])) {
      given[k].fail(
          fmt::format("'{}' is a {}, '{}' needs a {}", arg, it->type, a.action, types[k]));
    }
    a.args.push_back(arg);
  }
  // Frame indices: anything else (negative, beyond the frames, beyond int) names the field.
  a.first = static_cast<int>(j["first"].integer(0, frame_count - 1));
  a.last = static_cast<int>(j["last"].integer(0, frame_count - 1));
  if (a.first > a.last)
    j.fail(fmt::format("segment [{}, {}] ends before it starts", a.first, a.last));
  return a;
}

}  // namespace

Json demonstration_to_json(const Demonstration& d) {
  Json objects = Json::array();
  for (const DemoObject& o : d.objects) {
    objects.push_back({{"name", o.name},
                       {"type", o.type},
                       {"fixture", o.fixture},
                       {"shape", o.shape},
                       {"size", {o.size.x(), o.size.y(), o.size.z()}}});
  }
  std::vector<const DemoObject*> movable;
  for (const DemoObject& o : d.objects)
    if (!o.fixture)
      movable.push_back(&o);
  Json frames = Json::array();
  for (const Frame& f : d.frames) {
    Json objs = Json::object();
    for (std::size_t i = 0; i < movable.size(); ++i) {
      Json o = world::pose_to_json(f.poses[i]);
      o["properties"] = Json::object();
      for (const auto& [k, v] : f.properties[i])
        o["properties"][k] = v;
      objs[movable[i]->name] = o;
    }
    frames.push_back({{"time", f.time},
                      {"objects", objs},
                      {"robot",
                       {{"joints", std::vector<double>(f.joints.data(), f.joints.data() + 7)},
                        {"gripper", f.gripper}}}});
  }
  Json actions = Json::array();
  for (const ActionSegment& a : d.actions) {
    actions.push_back({{"name", a.action}, {"args", a.args}, {"first", a.first}, {"last", a.last}});
  }
  return {{"format", format_tag(kKind, kFormatVersion)}, {"task", d.task},   {"objects", objects},
          {"setting", world::scene_to_json(d.setting)},  {"frames", frames}, {"actions", actions}};
}

Demonstration demonstration_from_json(const JsonField& json) {
  json.check_format(kKind, kFormatVersion);
  Demonstration d;
  if (const auto task = json.optional("task"))
    d.task = task->text();
  d.setting = world::scene_from_json(json["setting"]);
  d.setting.bodies.clear();
  d.setting.robot.attached.reset();
  std::set<std::string> names;
  for (const JsonField& oj : json["objects"].elements(1)) {
    DemoObject o = object_from_json(oj, d.setting);
    if (!names.insert(o.name).second)
      oj.fail(fmt::format("object '{}' declared twice", o.name));
    d.objects.push_back(std::move(o));
  }
  std::vector<const DemoObject*> movable;
  for (const DemoObject& o : d.objects)
    if (!o.fixture)
      movable.push_back(&o);
  for (const JsonField& fj : json["frames"].elements(1)) {
    Frame f = frame_from_json(fj, movable, names);
    if (!d.frames.empty() && f.time < d.frames.back().time)
      fj["time"].fail("time goes backwards");
    d.frames.push_back(std::move(f));
  }
  int previous_last = 0;
  for (const JsonField& aj : json["actions"].elements()) {
    ActionSegment a = action_from_json(aj, d.objects, static_cast<int>(d.frames.size()));
    if (a.first < previous_last) {
      aj.fail(fmt::format("segment [{}, {}] starts before the previous one ends (frame {})",
                          a.first, a.last, previous_last));
    }
    previous_last = a.last;
    d.actions.push_back(std::move(a));
  }
  return d;
}

Demonstration demonstration_from_json(const Json& json, const std::string& source) {
  return demonstration_from_json(JsonField(json, source));
}

void save_demonstration(const Demonstration& d, const std::string& path) {
  write_json_file(path, demonstration_to_json(d));
}

}  // namespace di::demo
