#include "demo/track_files.h"

#include <fmt/format.h>

#include <algorithm>
#include <charconv>
#include <cmath>
#include <filesystem>
#include <limits>
#include <optional>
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

PropertySeries series_from_json(const JsonField& j) {
  PropertySeries s;
  if (j.json().is_number()) {
    s.emplace_back(0, j.number());
    return s;
  }
  if (!j.json().is_array() || j.json().empty())
    j.fail("expected a number or a non-empty list of [im_id, value] pairs");
  for (const JsonField& pair : j.elements()) {
    const std::vector<JsonField> iv = pair.elements(2, 2);
    const int frame = static_cast<int>(iv[0].integer(0, std::numeric_limits<int>::max()));
    const double value = iv[1].number();
    if (!s.empty() && frame <= s.back().first)
      iv[0].fail(fmt::format("im_id {} does not follow {}", frame, s.back().first));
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

// A finite decimal number, blanks around it allowed; nullopt otherwise.
std::optional<double> parse_number(std::string_view cell) {
  // std::from_chars for double is in libstdc++ 11+.
  double v = 0;
  const char* begin = cell.data();
  const char* end = cell.data() + cell.size();
  while (begin < end && (*begin == ' ' || *begin == '\t'))
    ++begin;
  while (end > begin && (end[-1] == ' ' || end[-1] == '\t' || end[-1] == '\r'))
    --end;
  const auto [ptr, ec] = std::from_chars(begin, end, v);
  if (begin == end || ec != std::errc() || ptr != end || !std::isfinite(v))
    return std::nullopt;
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
  const JsonField root(json, source);
  root.check_format("track-objects", kObjectsVersion);
  const tamp::Signature& v = tamp::standard_signature();
  TrackObjects t;
  if (const auto task = root.optional("task"))
    t.task = task->text();
  if (const auto fps = root.optional("fps")) {
    t.fps = fps->number();
    if (t.fps <= 0)
      fps->fail("the frame rate must be positive");
  }
  t.setting = world::scene_from_json(root["setting"]);
  t.setting.bodies.clear();
  t.setting.robot.attached.reset();
  if (const auto camera = root.optional("camera_in_base"))
    t.camera_in_base = world::pose_from_json(*camera);
  const JsonField objects = root["objects"];
  NameScope names("object");
  std::map<int, std::size_t> model_of;  // obj_id -> first entry
  std::vector<TrackObject> movable, fixtures;
  for (const JsonField& j : objects.elements(1)) {
    TrackObject o;
    o.object.name = j["name"].declared_name(names);
    const JsonField type = j["type"];
    o.object.type = type.text();
    if (!v.types.find_type(o.object.type))
      type.fail(fmt::format("'{}' is not a type of the vocabulary", o.object.type));
    if (const auto fixture = j.optional("fixture"))
      o.object.fixture = fixture->boolean();
    if (o.object.fixture) {
      const int f = t.setting.find_fixture(o.object.name);
      if (f < 0)
        j.fail(fmt::format("fixture '{}' is not in the setting", o.object.name));
      const world::Fixture& fx = t.setting.fixtures[static_cast<std::size_t>(f)];
      o.object.shape = std::string(world::to_string(fx.kind));
      o.object.size = fx.extents;
      if (!v.is_a(o.object.type, "place"))
        type.fail(fmt::format("a fixture is a place, not a {}", o.object.type));
      fixtures.push_back(std::move(o));
      continue;
    }
    if (!v.is_a(o.object.type, "item"))
      type.fail(fmt::format("a tracked object is an item, not a {}", o.object.type));
    o.obj_id = static_cast<int>(j["obj_id"].integer(0, std::numeric_limits<int>::max()));
    const JsonField shape = j["shape"];
    o.object.shape = shape.text();
    if (!world::body_kind_from_string(o.object.shape))
      shape.fail(fmt::format("unknown shape '{}' (box, cylinder or disc)", o.object.shape));
    if (const auto size = j.optional("size")) {
      o.object.size = vec3_from_json(*size);
      if ((o.object.size.array() <= 0).any())
        size->fail("extents must be positive");
    } else if (const auto it = models_info.find(o.obj_id); it != models_info.end()) {
      o.object.size = it->second;
      if ((o.object.size.array() <= 0).any())
        j.fail(fmt::format("the models_info size of obj_id {} is not positive", o.obj_id));
    } else {
      j.fail(fmt::format("no size: give \"size\" or a models_info entry for obj_id {}", o.obj_id));
    }
    if (const auto at = j.optional("at"))
      o.at = vec3_from_json(*at);
    if (const auto properties = j.optional("properties")) {
      for (const auto& [key, value] : properties->members())
        o.properties[key] = series_from_json(value);
    }
    if (const auto it = model_of.find(o.obj_id); it != model_of.end()) {
      const DemoObject& first = movable[it->second].object;
      if (first.type != o.object.type || first.shape != o.object.shape ||
          !first.size.isApprox(o.object.size, 1e-9)) {
        j.fail(
            fmt::format("obj_id {} is one model: '{}' must have the type, shape and size of "
                        "'{}'",
                        o.obj_id, o.object.name, first.name));
      }
    } else {
      model_of[o.obj_id] = movable.size();
    }
    movable.push_back(std::move(o));
  }
  if (movable.empty())
    objects.fail("no tracked (movable) object");
  t.objects = std::move(movable);
  for (TrackObject& f : fixtures)
    t.objects.push_back(std::move(f));
  return t;
}

TrackObjects load_track_objects(const std::string& path) {
  const Json json = read_json_file(path);
  std::map<int, Eigen::Vector3d> sizes;
  std::string models_info;
  if (json.is_object() && json.contains("models_info")) {
    const std::string name = JsonField(json, path)["models_info"].text();
    std::filesystem::path p(name);
    if (p.is_relative())
      p = std::filesystem::path(path).parent_path() / p;
    models_info = p.string();
    sizes = bop::read_models_info(read_json_file(models_info), models_info);
  }
  TrackObjects t = track_objects_from_json(json, path, sizes);
  t.models_info_path = models_info;
  return t;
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
    // Errors at the line (the column's name in the message).
    const auto fail = [&](const std::string& column, const std::string& what) {
      throw InputError(SourceLocation{source, number_of_line, 0},
                       column.empty() ? what : column + ": " + what);
    };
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
        fail("", "expected the header \"time,width\" or \"time,width,j1,...,j7\"");
      }
      for (std::size_t k = 2; k < header.size(); ++k) {
        if (header[k] != fmt::format("j{}", k - 1))
          fail("", fmt::format("column {} must be j{}, not '{}'", k + 1, k - 1, header[k]));
      }
      columns = header.size();
      continue;
    }
    if (cells.size() != columns)
      fail("", fmt::format("expected {} values, got {}", columns, cells.size()));
    GripperSample s;
    const auto number = [&](std::size_t cell, const std::string& column) {
      const std::optional<double> v = parse_number(cells[cell]);
      if (!v)
        fail(column, fmt::format("'{}' is not a finite number", trimmed(cells[cell])));
      return *v;
    };
    s.time = number(0, "time");
    s.width = number(1, "width");
    if (s.width < 0)
      fail("width", "negative gripper width");
    if (columns == 9) {
      world::JointVector q;
      for (int k = 0; k < 7; ++k)
        q[k] = number(static_cast<std::size_t>(k + 2), fmt::format("j{}", k + 1));
      s.joints = q;
    }
    if (!out.empty() && s.time <= out.back().time)
      fail("time", fmt::format("{} s does not follow {} s", s.time, out.back().time));
    out.push_back(s);
  }
  if (columns == 0)
    throw InputError(SourceLocation{source, 0, 0},
                     "empty: expected the header \"time,width\" and samples");
  if (out.empty())
    throw InputError(SourceLocation{source, 0, 0}, "no samples after the header");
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
