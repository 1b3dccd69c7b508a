#include "demo/bop.h"

#include <fmt/format.h>

#include <algorithm>
#include <charconv>
#include <cmath>
#include <initializer_list>
#include <limits>
#include <set>
#include <string>

#include "core/error.h"
#include "demo/fields.h"
#include "world/scene_io.h"

namespace di::demo::bop {

namespace {

using field::fail;
using field::integer;
using field::member;
using field::number;

// An im_id or obj_id key: a non-negative decimal integer.
int id_key(const std::string& key, const std::string& where) {
  int value = -1;
  const char* end = key.data() + key.size();
  const auto [ptr, ec] = std::from_chars(key.data(), end, value);
  if (key.empty() || ec != std::errc() || ptr != end || value < 0)
    fail(where, fmt::format("key '{}' is not an id (a non-negative integer)", key));
  return value;
}

Eigen::Matrix3d matrix3(const Json& j, const std::string& where) {
  if (!j.is_array() || j.size() != 9)
    fail(where, "expected 9 numbers (a 3x3 matrix, row-major)");
  Eigen::Matrix3d m;
  for (int r = 0; r < 3; ++r)
    for (int c = 0; c < 3; ++c) {
      const auto k = static_cast<std::size_t>(3 * r + c);
      m(r, c) = number(j[k], fmt::format("{}[{}]", where, k));
    }
  return m;
}

// Short decimal output: trackers print about 6 digits; 1e-9 keeps round trips far below noise.
double rounded(double x, double unit) {
  return std::round(x / unit) * unit;
}

Json vector_to_json(const Eigen::Vector3d& v, double unit) {
  return {rounded(v.x(), unit), rounded(v.y(), unit), rounded(v.z(), unit)};
}

// A translation in millimetres within the scene's coordinate range (world::kMaxCoordinate metres),
// so that no later average or transform of it overflows.
template <typename Where>
Eigen::Vector3d checked_translation(const Eigen::Vector3d& t_mm, const Where& where) {
  const double limit_mm = world::kMaxCoordinate * 1000.0;
  if (!(t_mm.cwiseAbs().maxCoeff() <= limit_mm)) {
    fail(where(), fmt::format("translation ({:.6g}, {:.6g}, {:.6g}) mm is beyond {:.0f} m",
                              t_mm.x(), t_mm.y(), t_mm.z(), world::kMaxCoordinate));
  }
  return t_mm;
}

world::Pose make_pose(const Eigen::Matrix3d& r, const Eigen::Vector3d& t_mm) {
  world::Pose p = world::Pose::Identity();
  p.linear() = r;
  p.translation() = t_mm / 1000.0;
  return p;
}

}  // namespace

namespace {

// Throws (naming what `where` gives) unless m is within 1e-3 of a rotation; returns the nearest.
template <typename Where>
Eigen::Matrix3d checked_rotation(const Eigen::Matrix3d& m, const Where& where) {
  const double off = (m.transpose() * m - Eigen::Matrix3d::Identity()).cwiseAbs().maxCoeff();
  if (off > 1e-3) {
    fail(where(),
         fmt::format("not a rotation matrix (R^T R differs from the identity by {:.3g})", off));
  }
  if (m.determinant() < 0)
    fail(where(), "not a rotation matrix (a reflection: determinant -1)");
  // Within 1e-3 of a rotation, the normalized quaternion of the matrix is the nearest one to
  // that order (and much cheaper than an SVD).
  return Eigen::Quaterniond(m).normalized().toRotationMatrix();
}

std::string pose_where(const std::string& source, int id, std::size_t i) {
  return fmt::format("{}: frame {}, pose {}", source, id, i);
}

// Frames in the order of their ids; a frame listed twice is refused.
std::vector<GtFrame> sorted_frames(std::vector<GtFrame> frames, const std::string& source) {
  std::sort(frames.begin(), frames.end(),
            [](const GtFrame& a, const GtFrame& b) { return a.id < b.id; });
  for (std::size_t k = 1; k < frames.size(); ++k) {
    if (frames[k].id == frames[k - 1].id)
      fail(source, fmt::format("frame {} is listed twice", frames[k].id));
  }
  return frames;
}

// scene_gt.json read as a stream of JSON events: the common case of a well-formed file without
// building a document (several times faster on long tracks). Anything it does not expect stops
// it, and the checked reader over the document then names the problem.
class GtReader : public nlohmann::json_sax<Json> {
 public:
  explicit GtReader(const std::string& source) : source_(source) {}
  std::vector<GtFrame> frames;

  bool null() override { return value(); }
  bool boolean(bool) override { return value(); }
  bool number_integer(number_integer_t v) override { return number(static_cast<double>(v), true); }
  bool number_unsigned(number_unsigned_t v) override {
    return number(static_cast<double>(v), true);
  }
  bool number_float(number_float_t v, const string_t&) override { return number(v, false); }
  bool string(string_t&) override { return value(); }
  bool binary(binary_t&) override { return false; }
  bool start_object(std::size_t) override {
    if (enter_skipped())
      return true;
    if (state_ == kList) {
      have_ = 0;
      other_keys_.clear();
    }
    return step({{kStart, kTop}, {kList, kDetection}});
  }
  bool end_object() override {
    if (leave_skipped() || step({{kTop, kDone}}))
      return true;
    if (state_ != kDetection || have_ != 7)
      return false;
    GtFrame& f = frames.back();
    const std::size_t i = f.detections.size();
    Detection d;
    d.obj_id = obj_id_;
    d.model_to_camera = make_pose(
        checked_rotation(r_,
                         [&] {
                           return fmt::format("{} (obj_id {}): cam_R_m2c",
                                              pose_where(source_, f.id, i), obj_id_);
                         }),
        checked_translation(t_, [&] {
          return fmt::format("{} (obj_id {}): cam_t_m2c", pose_where(source_, f.id, i), obj_id_);
        }));
    f.detections.push_back(d);
    state_ = kList;
    return true;
  }
  bool start_array(std::size_t) override {
    if (enter_skipped())
      return true;
    count_ = 0;
    return step({{kFrame, kList}, {kExpectR, kInR}, {kExpectT, kInT}});
  }
  bool end_array() override {
    if (leave_skipped() || step({{kList, kTop}}))
      return true;
    if ((state_ == kInR && count_ == 9) || (state_ == kInT && count_ == 3)) {
      have_ |= state_ == kInR ? 2 : 4;
      state_ = kDetection;
      return true;
    }
    return false;
  }
  bool key(string_t& k) override {
    if (skip_ > 0)
      return true;
    if (state_ == kTop) {
      int id = -1;
      const auto [ptr, ec] = std::from_chars(k.data(), k.data() + k.size(), id);
      // A frame id given twice stops the stream: the document reader refuses the duplicate key.
      if (k.empty() || ec != std::errc() || ptr != k.data() + k.size() || id < 0 ||
          !seen_ids_.insert(id).second)
        return false;
      frames.push_back({id, {}});
      state_ = kFrame;
      return true;
    }
    if (state_ != kDetection)
      return false;
    // A field given twice stops the stream too (see above).
    if (k == "obj_id" || k == "cam_R_m2c" || k == "cam_t_m2c") {
      const int bit = k == "obj_id" ? 1 : k == "cam_R_m2c" ? 2 : 4;
      if ((have_ & bit) != 0)
        return false;
      state_ = k == "obj_id" ? kExpectId : k == "cam_R_m2c" ? kExpectR : kExpectT;
    } else if (!other_keys_.insert(k).second) {
      return false;
    } else {
      state_ = kSkipValue;
    }
    return true;
  }
  bool parse_error(std::size_t, const std::string&, const nlohmann::detail::exception&) override {
    return false;
  }
  bool done() const { return state_ == kDone; }

 private:
  enum State {
    kStart,
    kTop,
    kFrame,
    kList,
    kDetection,
    kExpectId,
    kExpectR,
    kExpectT,
    kInR,
    kInT,
    kSkipValue,
    kDone
  };
  // The transition from the current state among `moves` (from, to); false (stop reading) when
  // there is none.
  bool step(std::initializer_list<std::pair<State, State>> moves) {
    for (const auto& [from, to] : moves) {
      if (state_ == from) {
        state_ = to;
        return true;
      }
    }
    return false;
  }
  // An object or array opened inside a skipped value (or as one): count the depth.
  bool enter_skipped() {
    if (skip_ == 0 && state_ != kSkipValue)
      return false;
    ++skip_;
    return true;
  }
  bool leave_skipped() {
    if (skip_ == 0)
      return false;
    if (--skip_ == 0)
      state_ = kDetection;
    return true;
  }
  // A value that is not a number: only where a detection's other fields are skipped.
  bool value() {
    if (skip_ > 0)
      return true;
    if (state_ != kSkipValue)
      return false;
    state_ = kDetection;
    return true;
  }
  bool number(double v, bool integer) {
    if (skip_ > 0)
      return true;
    switch (state_) {
      case kExpectId:
        if (!integer || v < std::numeric_limits<int>::min() || v > std::numeric_limits<int>::max())
          return false;
        obj_id_ = static_cast<int>(v);
        have_ |= 1;
        state_ = kDetection;
        return true;
      case kInR:
        if (count_ >= 9)
          return false;
        r_(count_ / 3, count_ % 3) = v;
        ++count_;
        return true;
      case kInT:
        if (count_ >= 3)
          return false;
        t_[count_] = v;
        ++count_;
        return true;
      case kSkipValue:
        state_ = kDetection;
        return true;
      default:
        return false;
    }
  }

  const std::string& source_;
  State state_ = kStart;
  int skip_ = 0;                      // depth inside a skipped value
  int have_ = 0;                      // bits: obj_id, R, t
  std::set<std::string> other_keys_;  // of the detection being read
  std::set<int> seen_ids_;            // frame ids
  int obj_id_ = 0;
  int count_ = 0;
  Eigen::Matrix3d r_ = Eigen::Matrix3d::Zero();
  Eigen::Vector3d t_ = Eigen::Vector3d::Zero();
};

}  // namespace

Eigen::Matrix3d rotation_from_json(const Json& j, const std::string& where) {
  return checked_rotation(matrix3(j, where), [&] { return where; });
}

Json rotation_to_json(const Eigen::Matrix3d& r) {
  Json out = Json::array();
  for (int i = 0; i < 3; ++i)
    for (int k = 0; k < 3; ++k)
      out.push_back(rounded(r(i, k), 1e-9));
  return out;
}

namespace {

std::vector<GtFrame> scene_gt_from_document(const Json& json, const std::string& source) {
  if (!json.is_object())
    fail(source, "expected an object mapping each im_id to its list of object poses");
  std::vector<GtFrame> frames;
  frames.reserve(json.size());
  for (const auto& [key, list] : json.items()) {
    GtFrame f;
    f.id = id_key(key, source);
    const std::string w = fmt::format("{}: frame {}", source, f.id);
    if (!list.is_array())
      fail(w, "expected a list of object poses");
    f.detections.reserve(list.size());
    for (std::size_t i = 0; i < list.size(); ++i) {
      const std::string wi = pose_where(source, f.id, i);
      Detection d;
      d.obj_id = integer(member(list[i], "obj_id", wi), wi + ": obj_id");
      const Eigen::Matrix3d r = rotation_from_json(
          member(list[i], "cam_R_m2c", wi), fmt::format("{} (obj_id {}): cam_R_m2c", wi, d.obj_id));
      const std::string wt = fmt::format("{} (obj_id {}): cam_t_m2c", wi, d.obj_id);
      const Eigen::Vector3d t = checked_translation(
          vec3_from_json(member(list[i], "cam_t_m2c", wi), wt), [&] { return wt; });
      d.model_to_camera = make_pose(r, t);
      f.detections.push_back(d);
    }
    frames.push_back(std::move(f));
  }
  return sorted_frames(std::move(frames), source);
}

std::map<int, CameraFrame> scene_camera_from_document(const Json& json, const std::string& source);
std::map<int, Eigen::Vector3d> models_info_from_document(const Json& json,
                                                         const std::string& source);

}  // namespace

std::vector<GtFrame> read_scene_gt(const Json& json, const std::string& source) {
  return with_file_located(source, [&] { return scene_gt_from_document(json, source); });
}

std::vector<GtFrame> read_scene_gt_text(const std::string& text, const std::string& source) {
  return with_file_located(source, [&] {
    GtReader reader(source);
    if (Json::sax_parse(text, &reader) && reader.done())
      return sorted_frames(std::move(reader.frames), source);
    return scene_gt_from_document(parse_json(text, source), source);
  });
}

std::map<int, CameraFrame> read_scene_camera(const Json& json, const std::string& source) {
  return with_file_located(source, [&] { return scene_camera_from_document(json, source); });
}

std::map<int, Eigen::Vector3d> read_models_info(const Json& json, const std::string& source) {
  return with_file_located(source, [&] { return models_info_from_document(json, source); });
}

namespace {

std::map<int, CameraFrame> scene_camera_from_document(const Json& json, const std::string& source) {
  if (!json.is_object())
    fail(source, "expected an object mapping each im_id to its camera");
  std::map<int, CameraFrame> out;
  for (const auto& [key, cam] : json.items()) {
    CameraFrame c;
    c.id = id_key(key, source);
    const std::string w = fmt::format("{}: frame {}", source, c.id);
    c.K = matrix3(member(cam, "cam_K", w), w + ": cam_K");
    const bool has_r = cam.is_object() && cam.contains("cam_R_w2c");
    const bool has_t = cam.is_object() && cam.contains("cam_t_w2c");
    if (has_r != has_t)
      fail(w, "cam_R_w2c and cam_t_w2c come together (one of them is missing)");
    if (has_r) {
      c.world_to_camera =
          make_pose(rotation_from_json(cam["cam_R_w2c"], w + ": cam_R_w2c"),
                    checked_translation(vec3_from_json(cam["cam_t_w2c"], w + ": cam_t_w2c"),
                                        [&] { return w + ": cam_t_w2c"; }));
    }
    if (!out.emplace(c.id, c).second)
      fail(source, fmt::format("frame {} is listed twice", c.id));
  }
  return out;
}

std::map<int, Eigen::Vector3d> models_info_from_document(const Json& json,
                                                         const std::string& source) {
  if (!json.is_object())
    fail(source, "expected an object mapping each obj_id to its model's information");
  std::map<int, Eigen::Vector3d> out;
  for (const auto& [key, info] : json.items()) {
    const int id = id_key(key, source);
    const std::string w = fmt::format("{}: obj_id {}", source, id);
    Eigen::Vector3d size{number(member(info, "size_x", w), w + ": size_x"),
                         number(member(info, "size_y", w), w + ": size_y"),
                         number(member(info, "size_z", w), w + ": size_z")};
    if ((size.array() <= 0).any())
      fail(w, "model sizes must be positive");
    out[id] = size / 1000.0;
  }
  return out;
}

}  // namespace

Json scene_gt_to_json(const std::vector<GtFrame>& frames) {
  Json out = Json::object();
  for (const GtFrame& f : frames) {
    Json list = Json::array();
    for (const Detection& d : f.detections) {
      list.push_back(
          {{"obj_id", d.obj_id},
           {"cam_R_m2c", rotation_to_json(d.model_to_camera.linear())},
           {"cam_t_m2c", vector_to_json(d.model_to_camera.translation() * 1000.0, 1e-6)}});
    }
    out[std::to_string(f.id)] = std::move(list);
  }
  return out;
}

Json scene_camera_to_json(const std::vector<CameraFrame>& frames) {
  Json out = Json::object();
  for (const CameraFrame& c : frames) {
    Json k = Json::array();
    for (int i = 0; i < 3; ++i)
      for (int j = 0; j < 3; ++j)
        k.push_back(c.K(i, j));
    Json cam = {{"cam_K", k}, {"depth_scale", 1.0}};
    if (c.world_to_camera) {
      cam["cam_R_w2c"] = rotation_to_json(c.world_to_camera->linear());
      cam["cam_t_w2c"] = vector_to_json(c.world_to_camera->translation() * 1000.0, 1e-6);
    }
    out[std::to_string(c.id)] = std::move(cam);
  }
  return out;
}

}  // namespace di::demo::bop
