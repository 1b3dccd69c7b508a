// demonstration@1 files: writing, and reading every field through the checked readers of
// core/json.h. Kept apart from recording and abstraction (demonstration.cpp), so that the loader
// needs only the vocabulary's signature and the scene reader (the fuzz build compiles just this).
#include <fmt/format.h>

#include <algorithm>
#include <set>

#include "core/error.h"
#include "demo/demonstration.h"
#include "tamp/arguments.h"
#include "tamp/signature.h"
#include "world/scene_io.h"

namespace di::demo {

namespace {

constexpr const char* kKind = "demonstration";
constexpr int kFormatVersion = 1;

DemoObject object_from_json(const JsonField& j, const world::Scene& setting, NameScope& names) {
  const tamp::Signature& sig = tamp::standard_signature();
  DemoObject o;
  o.name = j["name"].declared_name(names);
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

// The movable objects (not fixtures), in their order: the order of a frame's poses.
std::vector<const DemoObject*> movable_objects(std::span<const DemoObject> objects) {
  std::vector<const DemoObject*> movable;
  for (const DemoObject& o : objects)
    if (!o.fixture)
      movable.push_back(&o);
  return movable;
}

// "setting": the scene without its movable bodies (the frames give their poses).
world::Scene setting_from_json(const JsonField& j) {
  world::Scene setting = world::scene_from_json(j);
  setting.bodies.clear();
  setting.robot.attached.reset();
  return setting;
}

// "objects": at least one, no name twice (without regard to case).
std::vector<DemoObject> objects_from_json(const JsonField& j, const world::Scene& setting) {
  std::vector<DemoObject> objects;
  NameScope names("object");
  for (const JsonField& oj : j.elements(1))
    objects.push_back(object_from_json(oj, setting, names));
  return objects;
}

// A frame's "objects": the pose and properties of every movable object, and no unknown name.
void object_states_from_json(const JsonField& objects,
                             const std::vector<const DemoObject*>& movable,
                             const std::set<std::string>& names, Frame& f) {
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
}

// A frame's "robot": the arm's joints, the gripper width and what the hand holds.
void robot_state_from_json(const JsonField& robot, const std::vector<const DemoObject*>& movable,
                           Frame& f) {
  const std::vector<JsonField> joints = robot["joints"].elements(world::kArmDof, world::kArmDof);
  for (std::size_t k = 0; k < joints.size(); ++k)
    f.joints[static_cast<Eigen::Index>(k)] = joints[k].number();
  f.gripper = robot["gripper"].number();
  if (f.gripper < 0)
    robot["gripper"].fail("negative gripper width");
  // "held": null says the hand is empty; no "held" leaves it to the gripper and the poses.
  if (robot.json().contains("held")) {
    if (robot.json()["held"].is_null()) {
      f.held = -1;
    } else {
      const JsonField held = robot["held"];
      const std::string name = held.text();
      const auto it = std::find_if(movable.begin(), movable.end(),
                                   [&](const DemoObject* o) { return o->name == name; });
      if (it == movable.end())
        held.fail(fmt::format("'{}' is not a movable object", name));
      f.held = static_cast<int>(it - movable.begin());
    }
  }
}

Frame frame_from_json(const JsonField& j, const std::vector<const DemoObject*>& movable,
                      const std::set<std::string>& names) {
  Frame f;
  f.time = j["time"].number();
  object_states_from_json(j["objects"], movable, names, f);
  robot_state_from_json(j["robot"], movable, f);
  return f;
}

// "frames": at least one, in time order, each over `objects`.
std::vector<Frame> frames_from_json(const JsonField& j, std::span<const DemoObject> objects) {
  const std::vector<const DemoObject*> movable = movable_objects(objects);
  std::set<std::string> names;
  for (const DemoObject& o : objects)
    names.insert(o.name);
  std::vector<Frame> frames;
  for (const JsonField& fj : j.elements(1)) {
    Frame f = frame_from_json(fj, movable, names);
    if (!frames.empty() && f.time < frames.back().time)
      fj["time"].fail("time goes backwards");
    frames.push_back(std::move(f));
  }
  return frames;
}

Json slack_to_json(const tamp::Slack& s) {
  return {{"distance", s.distance}, {"angle", s.angle}, {"fraction", s.fraction}};
}

tamp::Slack slack_from_json(const JsonField& j) {
  tamp::Slack s;
  s.distance = j["distance"].number_in(0, 1);
  s.angle = j["angle"].number_in(0, 3.2);
  s.fraction = j["fraction"].number();
  if (s.fraction < 0 || s.fraction >= 1)
    j["fraction"].fail("expected a fraction from 0 to below 1");
  return s;
}

// "actions": segments over the frames, each checked against the vocabulary and the objects, in
// order.
std::vector<ActionSegment> actions_from_json(const JsonField& j,
                                             std::span<const DemoObject> objects, int frames) {
  std::vector<ActionSegment> actions;
  int previous_last = 0;
  for (const JsonField& aj : j.elements()) {
    ActionSegment a = action_segment_from_json(aj, frames - 1);
    check_action(a, objects, frames, previous_last, aj.where());
    previous_last = a.last;
    actions.push_back(std::move(a));
  }
  return actions;
}

}  // namespace

ActionSegment action_segment_from_json(const JsonField& j, std::int64_t max_frame) {
  ActionSegment a;
  a.action = j["name"].text();
  for (const JsonField& arg : j["args"].elements())
    a.args.push_back(arg.text());
  // Frame indices: anything else (negative, beyond the frames, beyond int) names the field.
  a.first = static_cast<int>(j["first"].integer(0, max_frame));
  a.last = static_cast<int>(j["last"].integer(0, max_frame));
  return a;
}

void check_action(const ActionSegment& a, std::span<const DemoObject> objects, int frames,
                  int previous_last, const std::string& w) {
  const tamp::Signature& sig = tamp::standard_signature();
  const auto id = sig.find_action(a.action);
  if (!id)
    field::fail(w + ".name", fmt::format("unknown action '{}'", a.action));
  std::vector<tamp::ArgumentInfo> args;
  for (const std::string& name : a.args) {
    const auto it = std::find_if(objects.begin(), objects.end(),
                                 [&](const DemoObject& o) { return o.name == name; });
    if (it == objects.end())
      args.push_back({.name = name, .type = std::nullopt, .fixture = std::nullopt, .known = false});
    else
      args.push_back({.name = name, .type = it->type, .fixture = std::nullopt, .known = true});
  }
  if (const auto e = tamp::argument_error(sig, sig.actions[static_cast<std::size_t>(*id)], args)) {
    field::fail(e->argument ? fmt::format("{}.args[{}]", w, *e->argument) : w + ".args",
                e->message);
  }
  if (a.first < 0 || a.last >= frames) {
    field::fail(w, fmt::format("segment [{}, {}] is out of range (frames 0 to {})", a.first, a.last,
                               frames - 1));
  }
  if (a.first > a.last)
    field::fail(w, fmt::format("segment [{}, {}] ends before it starts", a.first, a.last));
  if (a.first < previous_last) {
    field::fail(w, fmt::format("segment [{}, {}] starts before the previous one ends (frame {})",
                               a.first, a.last, previous_last));
  }
}

Json demonstration_to_json(const Demonstration& d) {
  Json objects = Json::array();
  for (const DemoObject& o : d.objects) {
    objects.push_back({{"name", o.name},
                       {"type", o.type},
                       {"fixture", o.fixture},
                       {"shape", o.shape},
                       {"size", {o.size.x(), o.size.y(), o.size.z()}}});
  }
  const std::vector<const DemoObject*> movable = movable_objects(d.objects);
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
    Json robot = {
        {"joints", std::vector<double>(f.joints.data(), f.joints.data() + world::kArmDof)},
        {"gripper", f.gripper}};
    if (f.held) {
      robot["held"] =
          *f.held < 0 ? Json(nullptr) : Json(movable[static_cast<std::size_t>(*f.held)]->name);
    }
    frames.push_back({{"time", f.time}, {"objects", objs}, {"robot", robot}});
  }
  Json actions = Json::array();
  for (const ActionSegment& a : d.actions) {
    actions.push_back({{"name", a.action}, {"args", a.args}, {"first", a.first}, {"last", a.last}});
  }
  Json out = {
      {"format", format_tag(kKind, kFormatVersion)}, {"task", d.task},   {"objects", objects},
      {"setting", world::scene_to_json(d.setting)},  {"frames", frames}, {"actions", actions}};
  if (d.hysteresis)
    out["hysteresis"] = slack_to_json(*d.hysteresis);
  return out;
}

// The sections in the order their errors are reported.
Demonstration demonstration_from_json(const JsonField& json) {
  json.check_format(kKind, kFormatVersion);
  Demonstration d;
  // A real recording may name no task (""); else the task is a label, a PDDL name like the rest.
  if (const auto task = json.optional("task"); task && !task->text().empty())
    d.task = task->pddl_name("task name");
  d.setting = setting_from_json(json["setting"]);
  d.objects = objects_from_json(json["objects"], d.setting);
  d.frames = frames_from_json(json["frames"], d.objects);
  if (const auto hysteresis = json.optional("hysteresis"))
    d.hysteresis = slack_from_json(*hysteresis);
  d.actions = actions_from_json(json["actions"], d.objects, static_cast<int>(d.frames.size()));
  return d;
}

Demonstration demonstration_from_json(const Json& json, const std::string& source) {
  return demonstration_from_json(JsonField(json, source));
}

}  // namespace di::demo
