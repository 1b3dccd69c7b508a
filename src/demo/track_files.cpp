#include "demo/track_files.h"

#include <fmt/format.h>

#include <algorithm>
#include <charconv>
#include <cmath>
#include <filesystem>
#include <set>
#include <sstream>

#include "core/error.h"
#include "core/files.h"
#include "demo/bop.h"
#include "demo/fields.h"
#include "tamp/signature.h"
#include "world/scene_io.h"

namespace di::demo {

namespace {

constexpr int kObjectsVersion = 1;
constexpr int kActionsVersion = 1;

using field::fail;
using field::integer;
using field::member;
using field::number;
using field::text;

PropertySeries series_from_json(const Json& j, const std::string& where) {
  PropertySeries s;
  if (j.is_number()) {
    s.emplace_back(0, number(j, where));
    return s;
  }
  if (!j.is_array() || j.empty())
    fail(where, "expected a number or a non-empty list of [im_id, value] pairs");
  for (std::size_t i = 0; i < j.size(); ++i) {
    const std::string w = fmt::format("{}[{}]", where, i);
    if (!j[i].is_array() || j[i].size() != 2)
      fail(w, "expected a pair [im_id, value]");
    const int frame = integer(j[i][0], w + "[0]");
    const double value = number(j[i][1], w + "[1]");
    if (frame < 0)
      fail(w + "[0]", "im_ids are not negative");
    if (!s.empty() && frame <= s.back().first)
      fail(w + "[0]", fmt::format("im_id {} does not follow {}", frame, s.back().first));
    s.emplace_back(frame, value);
  }
  return s;
}

Json series_to_json(const PropertySeries& s) {
  if (s.size() == 1 && s.front().first == 0)
    return s.front().second;
  Json out = Json::array();
  for (const auto& [frame, value] : s)
    out.push_back({frame, value});
  return out;
}

double parse_number(std::string_view cell, const std::string& where) {
  // std::from_chars for double is in libstdc++ 11+.
  double v = 0;
  const char* begin = cell.data();
  const char* end = cell.data() + cell.size();
  while (begin < end && (*begin == ' ' || *begin == '\t'))
    ++begin;
  while (end > begin && (end[-1] == ' ' || end[-1] == '\t' || end[-1] == '\r'))
    --end;
  const auto [ptr, ec] = std::from_chars(begin, end, v);
  if (begin == end || ec != std::errc() || ptr != end)
    fail(where, fmt::format("'{}' is not a number", std::string(cell)));
  if (!std::isfinite(v))
    fail(where, "not a finite number");
  return v;
}

std::vector<std::string_view> split(std::string_view line) {
  std::vector<std::string_view> out;
  std::size_t start = 0;
  while (true) {
    const std::size_t comma = line.find(',', start);
    out.push_back(line.substr(start, comma == std::string_view::npos ? comma : comma - start));
    if (comma == std::string_view::npos)
      break;
    start = comma + 1;
  }
  return out;
}

std::string trimmed(std::string_view s) {
  while (!s.empty() && (s.front() == ' ' || s.front() == '\t'))
    s.remove_prefix(1);
  while (!s.empty() && (s.back() == ' ' || s.back() == '\t' || s.back() == '\r'))
    s.remove_suffix(1);
  return std::string(s);
}

}  // namespace

double property_at(const PropertySeries& series, int im_id) {
  if (series.empty())
    return 0.0;
  // The last pair at or before im_id; before the first pair, its value.
  auto it = std::upper_bound(series.begin(), series.end(), im_id,
                             [](int f, const std::pair<int, double>& p) { return f < p.first; });
  return it == series.begin() ? series.front().second : std::prev(it)->second;
}

TrackObjects track_objects_from_json(const Json& json, const std::string& source,
                                     const std::map<int, Eigen::Vector3d>& models_info) {
  check_format(json, "track-objects", kObjectsVersion, source);
  const tamp::Signature& v = tamp::standard_signature();
  TrackObjects t;
  if (json.contains("task"))
    t.task = text(json["task"], source + ": task");
  if (json.contains("fps")) {
    t.fps = number(json["fps"], source + ": fps");
    if (t.fps <= 0)
      fail(source + ": fps", "the frame rate must be positive");
  }
  t.setting = world::scene_from_json(member(json, "setting", source), source + ": setting");
  t.setting.bodies.clear();
  t.setting.robot.attached.reset();
  if (json.contains("camera_in_base"))
    t.camera_in_base = world::pose_from_json(json["camera_in_base"], source + ": camera_in_base");
  const Json& objects = member(json, "objects", source);
  if (!objects.is_array() || objects.empty())
    fail(source + ": objects", "expected a non-empty array");
  std::set<std::string> names;
  std::map<int, std::size_t> model_of;  // obj_id -> first entry
  std::vector<TrackObject> movable, fixtures;
  for (std::size_t i = 0; i < objects.size(); ++i) {
    const std::string w = fmt::format("{}: objects[{}]", source, i);
    const Json& j = objects[i];
    TrackObject o;
    o.object.name = text(member(j, "name", w), w + ".name");
    if (o.object.name.empty() || o.object.name.find_first_of(" \t\n()") != std::string::npos)
      fail(w + ".name",
           fmt::format("'{}' is not a name (no spaces or parentheses)", o.object.name));
    if (!names.insert(o.object.name).second)
      fail(w, fmt::format("object '{}' declared twice", o.object.name));
    o.object.type = text(member(j, "type", w), w + ".type");
    if (!v.types.find_type(o.object.type))
      fail(w + ".type", fmt::format("'{}' is not a type of the vocabulary", o.object.type));
    if (j.contains("fixture")) {
      if (!j["fixture"].is_boolean())
        fail(w + ".fixture", "expected true or false");
      o.object.fixture = j["fixture"].get<bool>();
    }
    if (o.object.fixture) {
      const int f = t.setting.find_fixture(o.object.name);
      if (f < 0)
        fail(w, fmt::format("fixture '{}' is not in the setting", o.object.name));
      const world::Fixture& fx = t.setting.fixtures[static_cast<std::size_t>(f)];
      o.object.shape = std::string(world::to_string(fx.kind));
      o.object.size = fx.extents;
      if (!v.is_a(o.object.type, "place"))
        fail(w + ".type", fmt::format("a fixture is a place, not a {}", o.object.type));
      fixtures.push_back(std::move(o));
      continue;
    }
    if (!v.is_a(o.object.type, "item"))
      fail(w + ".type", fmt::format("a tracked object is an item, not a {}", o.object.type));
    o.obj_id = integer(member(j, "obj_id", w), w + ".obj_id");
    if (o.obj_id < 0)
      fail(w + ".obj_id", "obj_ids are not negative");
    o.object.shape = text(member(j, "shape", w), w + ".shape");
    if (!world::body_kind_from_string(o.object.shape))
      fail(w + ".shape", fmt::format("unknown shape '{}' (box, cylinder or disc)", o.object.shape));
    if (j.contains("size")) {
      o.object.size = vec3_from_json(j["size"], w + ".size");
    } else if (const auto it = models_info.find(o.obj_id); it != models_info.end()) {
      o.object.size = it->second;
    } else {
      fail(w, fmt::format("no size: give \"size\" or a models_info entry for obj_id {}", o.obj_id));
    }
    if ((o.object.size.array() <= 0).any())
      fail(w + ".size", "extents must be positive");
    if (j.contains("at"))
      o.at = vec3_from_json(j["at"], w + ".at");
    if (j.contains("properties")) {
      const Json& p = j["properties"];
      if (!p.is_object())
        fail(w + ".properties", "expected an object");
      for (const auto& [key, value] : p.items())
        o.properties[key] = series_from_json(value, w + ".properties." + key);
    }
    if (const auto it = model_of.find(o.obj_id); it != model_of.end()) {
      const DemoObject& first = movable[it->second].object;
      if (first.type != o.object.type || first.shape != o.object.shape ||
          !first.size.isApprox(o.object.size, 1e-9)) {
        fail(w, fmt::format("obj_id {} is one model: '{}' must have the type, shape and size of "
                            "'{}'",
                            o.obj_id, o.object.name, first.name));
      }
    } else {
      model_of[o.obj_id] = movable.size();
    }
    movable.push_back(std::move(o));
  }
  if (movable.empty())
    fail(source + ": objects", "no tracked (movable) object");
  t.objects = std::move(movable);
  for (TrackObject& f : fixtures)
    t.objects.push_back(std::move(f));
  return t;
}

TrackObjects load_track_objects(const std::string& path) {
  const Json json = read_json_file(path);
  std::map<int, Eigen::Vector3d> sizes;
  if (json.is_object() && json.contains("models_info")) {
    const std::string name = text(json["models_info"], path + ": models_info");
    std::filesystem::path p(name);
    if (p.is_relative())
      p = std::filesystem::path(path).parent_path() / p;
    sizes = bop::read_models_info(read_json_file(p.string()), p.string());
  }
  return track_objects_from_json(json, path, sizes);
}

Json track_objects_to_json(const TrackObjects& t) {
  Json objects = Json::array();
  for (const TrackObject& o : t.objects) {
    if (o.object.fixture) {
      objects.push_back({{"name", o.object.name}, {"type", o.object.type}, {"fixture", true}});
      continue;
    }
    Json j = {{"obj_id", o.obj_id},
              {"name", o.object.name},
              {"type", o.object.type},
              {"shape", o.object.shape},
              {"size", {o.object.size.x(), o.object.size.y(), o.object.size.z()}}};
    if (o.at)
      j["at"] = {o.at->x(), o.at->y(), o.at->z()};
    if (!o.properties.empty()) {
      j["properties"] = Json::object();
      for (const auto& [name, series] : o.properties)
        j["properties"][name] = series_to_json(series);
    }
    objects.push_back(std::move(j));
  }
  Json out = {{"format", format_tag("track-objects", kObjectsVersion)},
              {"fps", t.fps},
              {"setting", world::scene_to_json(t.setting)},
              {"objects", objects}};
  if (!t.task.empty())
    out["task"] = t.task;
  if (t.camera_in_base)
    out["camera_in_base"] = world::pose_to_json(*t.camera_in_base);
  return out;
}

std::vector<GripperSample> parse_gripper_csv(const std::string& text, const std::string& source) {
  std::vector<GripperSample> out;
  std::istringstream in(text);
  std::string line;
  int number_of_line = 0;
  std::size_t columns = 0;
  while (std::getline(in, line)) {
    ++number_of_line;
    const std::string where = fmt::format("{}:{}", source, number_of_line);
    if (trimmed(line).empty())
      continue;
    const std::vector<std::string_view> cells = split(line);
    if (columns == 0) {
      std::vector<std::string> header;
      for (const auto c : cells)
        header.push_back(trimmed(c));
      const bool plain = header.size() == 2;
      const bool with_joints = header.size() == 9;
      if ((!plain && !with_joints) || header[0] != "time" || header[1] != "width") {
        fail(where, "expected the header \"time,width\" or \"time,width,j1,...,j7\"");
      }
      for (std::size_t k = 2; k < header.size(); ++k) {
        if (header[k] != fmt::format("j{}", k - 1))
          fail(where, fmt::format("column {} must be j{}, not '{}'", k + 1, k - 1, header[k]));
      }
      columns = header.size();
      continue;
    }
    if (cells.size() != columns)
      fail(where, fmt::format("expected {} values, got {}", columns, cells.size()));
    GripperSample s;
    s.time = parse_number(cells[0], where + ": time");
    s.width = parse_number(cells[1], where + ": width");
    if (s.width < 0)
      fail(where + ": width", "negative gripper width");
    if (columns == 9) {
      world::JointVector q;
      for (int k = 0; k < 7; ++k)
        q[k] = parse_number(cells[static_cast<std::size_t>(k + 2)],
                            fmt::format("{}: j{}", where, k + 1));
      s.joints = q;
    }
    if (!out.empty() && s.time <= out.back().time)
      fail(where + ": time", fmt::format("{} s does not follow {} s", s.time, out.back().time));
    out.push_back(s);
  }
  if (columns == 0)
    fail(source, "empty: expected the header \"time,width\" and samples");
  if (out.empty())
    fail(source, "no samples after the header");
  return out;
}

std::vector<GripperSample> load_gripper_csv(const std::string& path) {
  return parse_gripper_csv(read_file(path), path);
}

std::string gripper_csv(const std::vector<GripperSample>& samples) {
  const bool joints = !samples.empty() && samples.front().joints.has_value();
  std::string out = joints ? "time,width,j1,j2,j3,j4,j5,j6,j7\n" : "time,width\n";
  for (const GripperSample& s : samples) {
    out += fmt::format("{},{}", s.time, s.width);
    if (joints && s.joints) {
      for (int k = 0; k < 7; ++k)
        out += fmt::format(",{}", (*s.joints)[k]);
    }
    out += "\n";
  }
  return out;
}

std::vector<ActionSegment> track_actions_from_json(const Json& json, const std::string& source) {
  check_format(json, "track-actions", kActionsVersion, source);
  std::vector<ActionSegment> out;
  for (const JsonField& a : JsonField(json, source)["actions"].elements())
    out.push_back(action_segment_from_json(a));
  return out;
}

Json track_actions_to_json(const std::vector<ActionSegment>& actions) {
  Json list = Json::array();
  for (const ActionSegment& a : actions)
    list.push_back({{"name", a.action}, {"args", a.args}, {"first", a.first}, {"last", a.last}});
  return {{"format", format_tag("track-actions", kActionsVersion)}, {"actions", list}};
}

}  // namespace di::demo
