#include "demo/track_import.h"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <map>
#include <numeric>
#include <set>

#include "core/error.h"
#include "core/files.h"
#include "demo/support.h"
#include "world/robot.h"

namespace di::demo {

namespace {

using world::Pose;

[[noreturn]] void fail(const std::string& where, const std::string& what) {
  throw InputError(SourceLocation{where, 0, 0}, what);
}

// One instance's observations over the frames.
using Track = std::vector<std::optional<Pose>>;

struct Context {
  Context(const TrackInputs& i, const TrackImportOptions& o, const world::Robot& r)
      : in(i), options(o), robot(r) {}
  const TrackInputs& in;
  const TrackImportOptions& options;
  const world::Robot& robot;
  int first_id = 0;  // im_id of frame 0
  int frames = 0;
  std::vector<double> width;                              // gripper per frame
  std::vector<std::optional<world::JointVector>> joints;  // per frame, with a joint log
  std::vector<std::optional<Pose>> tcp;                   // world, with a joint log
  std::vector<int> movable;  // indices into in.objects.objects of the tracked ones
  TrackImportReport report;

  int im_id(int frame) const { return first_id + frame; }
  const TrackObject& object(int m) const {
    return in.objects.objects[static_cast<std::size_t>(movable[static_cast<std::size_t>(m)])];
  }
  std::string label(int m) const {
    return fmt::format("{} (obj_id {})", object(m).object.name, object(m).obj_id);
  }
};

// --- 1. world poses -----------------------------------------------------------------------

// Detections of each movable object's model per frame: det[m_first][frame] = poses, where
// m_first is the first movable index of the obj_id.
struct Detections {
  std::map<int, std::vector<int>> instances;               // obj_id -> movable indices
  std::map<int, std::vector<std::vector<Pose>>> by_frame;  // obj_id -> per frame
};

Detections world_detections(Context& c) {
  Detections d;
  std::set<int> ignored;  // obj_ids of fixtures
  for (std::size_t m = 0; m < c.movable.size(); ++m)
    d.instances[c.object(static_cast<int>(m)).obj_id].push_back(static_cast<int>(m));
  for (const TrackObject& o : c.in.objects.objects)
    if (o.object.fixture && o.obj_id >= 0)
      ignored.insert(o.obj_id);
  for (const auto& [id, list] : d.instances)
    d.by_frame[id].assign(static_cast<std::size_t>(c.frames), {});
  for (const bop::GtFrame& f : c.in.poses) {
    const Pose cam = camera_in_world(c.in, f.id);
    const int k = f.id - c.first_id;
    for (const bop::Detection& det : f.detections) {
      ++c.report.detections;
      if (ignored.contains(det.obj_id))
        continue;
      const auto it = d.instances.find(det.obj_id);
      if (it == d.instances.end()) {
        fail(c.in.poses_source, fmt::format("frame {}: obj_id {} is not in {}", f.id, det.obj_id,
                                            c.in.objects_source));
      }
      auto& here = d.by_frame[det.obj_id][static_cast<std::size_t>(k)];
      here.push_back(cam * det.model_to_camera);
      if (here.size() > it->second.size()) {
        fail(c.in.poses_source,
             fmt::format("frame {}: {} poses of obj_id {}, but {} declares {}", f.id, here.size(),
                         det.obj_id, c.in.objects_source, it->second.size()));
      }
    }
  }
  return d;
}

// --- 2. gripper ---------------------------------------------------------------------------

void gripper_per_frame(Context& c) {
  const auto n = static_cast<std::size_t>(c.frames);
  c.width.assign(n, 0.08);
  c.joints.assign(n, std::nullopt);
  c.tcp.assign(n, std::nullopt);
  if (!c.in.gripper)
    return;
  const std::vector<GripperSample>& g = *c.in.gripper;
  // The limits every reader of the demonstration checks, at the sample that breaks them.
  const world::Robot& panda = world::Robot::panda();
  for (const GripperSample& s : g) {
    if (s.joints) {
      panda.check_configuration(*s.joints, std::min(s.width, panda.max_gripper_width()),
                                fmt::format("{}: the sample at {} s", c.in.gripper_source, s.time));
    }
  }
  const double fps = c.in.objects.fps;
  const double eps = 1e-6;
  for (int k = 0; k < c.frames; ++k) {
    const double t = c.im_id(k) / fps;
    if (t < g.front().time - eps || t > g.back().time + eps) {
      fail(c.in.gripper_source,
           fmt::format("the log covers {} s to {} s, but frame {} is at {} s (frame rate {} in {})",
                       g.front().time, g.back().time, c.im_id(k), t, fps, c.in.objects_source));
    }
    auto hi = std::lower_bound(g.begin(), g.end(), t,
                               [](const GripperSample& s, double time) { return s.time < time; });
    if (hi == g.end())
      hi = std::prev(g.end());
    auto lo = hi == g.begin() ? hi : std::prev(hi);
    const double span = hi->time - lo->time;
    const double a = span > 0 ? std::clamp((t - lo->time) / span, 0.0, 1.0) : 0.0;
    const auto idx = static_cast<std::size_t>(k);
    c.width[idx] = (1 - a) * lo->width + a * hi->width;
    if (lo->joints && hi->joints) {
      const world::JointVector q = (1 - a) * *lo->joints + a * *hi->joints;
      c.joints[idx] = q;
      c.tcp[idx] = c.in.objects.setting.robot.base * c.robot.tcp_pose(q);
    }
  }
}

// --- 3. association -------------------------------------------------------------------------

struct TrackState {
  Eigen::Vector3d last = Eigen::Vector3d::Zero();  // last observed position
  Eigen::Vector3d mean = Eigen::Vector3d::Zero();  // running mean while at rest
  int seen = -1;                                   // frame of the last observation
};

Eigen::Vector3d predicted(const Context& c, const TrackState& s, int m, int k) {
  // A held instance follows the hand.
  const auto sf = static_cast<std::size_t>(s.seen);
  const auto kf = static_cast<std::size_t>(k);
  const Eigen::Vector3d size = c.object(m).object.size;
  if (c.tcp[sf] && c.tcp[kf] && gripper_closed_on(c.width[sf], size, c.options.gripper_margin) &&
      gripper_closed_on(c.width[kf], size, c.options.gripper_margin) &&
      (s.last - c.tcp[sf]->translation()).norm() < c.options.tcp_distance) {
    return s.last + (c.tcp[kf]->translation() - c.tcp[sf]->translation());
  }
  // At rest the mean of recent observations is steadier than the last one.
  return (s.last - s.mean).norm() > 0.02 ? s.last : s.mean;
}

void observe(TrackState& s, const Eigen::Vector3d& p, int k) {
  s.mean = s.seen < 0 || (p - s.mean).norm() > 0.02 ? p : 0.5 * (s.mean + p);
  s.last = p;
  s.seen = k;
}

// Greedy nearest-neighbour matching of tracks to detections within `gate`; a pair with a rival
// (another free track or detection within `ambiguity` of the same distance) is not made: the
// detection is left out (track_of = -2) and rivals[j] names the tracks it could be.
void match(const Context& c, const std::vector<Eigen::Vector3d>& pred,
           const std::vector<Pose>& dets, double gate, std::vector<int>& track_of,
           std::vector<int>& det_of, std::vector<char>& ambiguous,
           std::vector<std::vector<std::size_t>>& rivals) {
  struct Pair {
    double d;
    std::size_t t, j;
  };
  const std::size_t m = pred.size(), n = dets.size();
  std::vector<double> dist(m * n);
  std::vector<Pair> pairs;
  for (std::size_t t = 0; t < m; ++t) {
    for (std::size_t j = 0; j < n; ++j) {
      dist[t * n + j] = (dets[j].translation() - pred[t]).norm();
      if (det_of[t] < 0 && !ambiguous[t] && track_of[j] == -1 && dist[t * n + j] < gate)
        pairs.push_back({dist[t * n + j], t, j});
    }
  }
  auto free_track = [&](std::size_t t) { return det_of[t] < 0 && !ambiguous[t]; };
  auto free_det = [&](std::size_t j) { return track_of[j] == -1; };
  std::sort(pairs.begin(), pairs.end(), [](const Pair& a, const Pair& b) { return a.d < b.d; });
  for (const Pair& p : pairs) {
    if (!free_track(p.t) || !free_det(p.j))
      continue;
    // A rival: another free track as close to this detection, or another free detection as
    // close to this track (within `ambiguity`, and within the gate).
    const double limit = std::min(gate, p.d + c.options.ambiguity);
    bool rival = false;
    std::vector<std::size_t> could_be = {p.t};
    for (std::size_t t = 0; t < m; ++t) {
      if (t != p.t && free_track(t) && dist[t * n + p.j] < limit) {
        rival = true;
        could_be.push_back(t);
      }
    }
    for (std::size_t j = 0; j < n && !rival; ++j)
      rival = j != p.j && free_det(j) && dist[p.t * n + j] < limit;
    if (rival) {
      ambiguous[p.t] = 1;
      track_of[p.j] = -2;  // left out
      rivals[p.j] = std::move(could_be);
      continue;
    }
    det_of[p.t] = static_cast<int>(p.j);
    track_of[p.j] = static_cast<int>(p.t);
  }
}

// The instances of one obj_id (movable indices `ids`) through the frames.
std::vector<Track> associate(Context& c, int obj_id, const std::vector<int>& ids,
                             const std::vector<std::vector<Pose>>& by_frame) {
  const std::size_t m = ids.size();
  std::vector<Track> tracks(m, Track(static_cast<std::size_t>(c.frames)));
  if (m == 1) {
    for (int k = 0; k < c.frames; ++k)
      if (!by_frame[static_cast<std::size_t>(k)].empty())
        tracks[0][static_cast<std::size_t>(k)] = by_frame[static_cast<std::size_t>(k)].front();
    return tracks;
  }
  // Names are given in the first frame that shows every instance.
  int k0 = -1;
  for (int k = 0; k < c.frames && k0 < 0; ++k)
    if (by_frame[static_cast<std::size_t>(k)].size() == m)
      k0 = k;
  if (k0 < 0) {
    std::vector<std::string> names;
    for (int i : ids)
      names.push_back(c.object(i).object.name);
    fail(c.in.poses_source,
         fmt::format("no frame shows all {} instances of obj_id {} ({}), so they cannot be named",
                     m, obj_id, fmt::join(names, ", ")));
  }
  const std::vector<Pose>& start = by_frame[static_cast<std::size_t>(k0)];
  std::vector<Eigen::Vector3d> hints;
  for (int i : ids)
    if (c.object(i).at)
      hints.push_back(*c.object(i).at);
  const std::vector<std::size_t> order =
      assign_instances(start, hints.size() == m ? &hints : nullptr);
  std::vector<TrackState> init(m);
  for (std::size_t t = 0; t < m; ++t) {
    tracks[t][static_cast<std::size_t>(k0)] = start[order[t]];
    observe(init[t], start[order[t]].translation(), k0);
  }
  for (const int dir : {+1, -1}) {
    std::vector<TrackState> state = init;
    for (int k = k0 + dir; k >= 0 && k < c.frames; k += dir) {
      const std::vector<Pose>& dets = by_frame[static_cast<std::size_t>(k)];
      if (dets.empty())
        continue;
      std::vector<Eigen::Vector3d> pred(m);
      for (std::size_t t = 0; t < m; ++t)
        pred[t] = predicted(c, state[t], ids[t], k);
      std::vector<int> track_of(dets.size(), -1), det_of(m, -1);
      std::vector<char> ambiguous(m, 0);
      std::vector<std::vector<std::size_t>> could_be(dets.size());
      match(c, pred, dets, c.options.gate, track_of, det_of, ambiguous, could_be);
      // Instances that moved farther (a fast hand without a joint log): a second, wider pass.
      match(c, pred, dets, c.options.max_jump, track_of, det_of, ambiguous, could_be);
      for (std::size_t j = 0; j < dets.size(); ++j) {
        if (track_of[j] >= 0)
          continue;
        const Eigen::Vector3d p = dets[j].translation();
        std::vector<std::string> rivals;
        for (const std::size_t t : could_be[j])
          rivals.push_back(c.object(ids[t]).object.name);
        c.report.warnings.push_back(
            {c.im_id(k),
             track_of[j] == -2
                 ? fmt::format("{}: frame {}: the pose of obj_id {} at ({:.3f}, {:.3f}, {:.3f}) "
                               "could be {}; left out",
                               c.in.poses_source, c.im_id(k), obj_id, p.x(), p.y(), p.z(),
                               fmt::join(rivals, " or "))
                 : fmt::format("{}: frame {}: the pose of obj_id {} at ({:.3f}, {:.3f}, {:.3f}) "
                               "matches no instance; left out",
                               c.in.poses_source, c.im_id(k), obj_id, p.x(), p.y(), p.z())});
      }
      for (std::size_t t = 0; t < m; ++t) {
        if (det_of[t] < 0)
          continue;
        const Pose& p = dets[static_cast<std::size_t>(det_of[t])];
        tracks[t][static_cast<std::size_t>(k)] = p;
        observe(state[t], p.translation(), k);
      }
    }
  }
  return tracks;
}

// --- 4. gaps --------------------------------------------------------------------------------

Pose interpolate(const Pose& a, const Pose& b, double s) {
  Pose p = Pose::Identity();
  p.translation() = (1 - s) * a.translation() + s * b.translation();
  p.linear() = Eigen::Quaterniond(a.linear())
                   .slerp(s, Eigen::Quaterniond(b.linear()))
                   .normalized()
                   .toRotationMatrix();
  return p;
}

std::vector<Pose> fill_gaps(Context& c, int m, const Track& track) {
  const int n = c.frames;
  std::vector<int> seen;
  for (int k = 0; k < n; ++k)
    if (track[static_cast<std::size_t>(k)])
      seen.push_back(k);
  if (seen.empty()) {
    fail(c.in.poses_source, fmt::format("{} is never detected (frames {} to {})", c.label(m),
                                        c.im_id(0), c.im_id(n - 1)));
  }
  auto too_long = [&](int from, int to) {
    fail(c.in.poses_source,
         fmt::format("{} is missing from frame {} to frame {} ({} frames; at most {} are "
                     "interpolated)",
                     c.label(m), c.im_id(from), c.im_id(to), to - from + 1, c.options.max_gap));
  };
  if (seen.front() > c.options.max_gap)
    too_long(0, seen.front() - 1);
  if (n - 1 - seen.back() > c.options.max_gap)
    too_long(seen.back() + 1, n - 1);
  std::vector<Pose> out(static_cast<std::size_t>(n));
  for (int k = 0; k < n; ++k) {
    if (track[static_cast<std::size_t>(k)])
      out[static_cast<std::size_t>(k)] = *track[static_cast<std::size_t>(k)];
  }
  for (int k = 0; k < seen.front(); ++k)
    out[static_cast<std::size_t>(k)] = out[static_cast<std::size_t>(seen.front())];
  for (int k = seen.back() + 1; k < n; ++k)
    out[static_cast<std::size_t>(k)] = out[static_cast<std::size_t>(seen.back())];
  c.report.interpolated += seen.front() + (n - 1 - seen.back());
  for (std::size_t i = 0; i + 1 < seen.size(); ++i) {
    const int a = seen[i], b = seen[i + 1];
    if (b - a - 1 > c.options.max_gap)
      too_long(a + 1, b - 1);
    for (int k = a + 1; k < b; ++k) {
      out[static_cast<std::size_t>(k)] =
          interpolate(out[static_cast<std::size_t>(a)], out[static_cast<std::size_t>(b)],
                      static_cast<double>(k - a) / (b - a));
    }
    c.report.interpolated += b - a - 1;
  }
  return out;
}

// --- 5. holding -----------------------------------------------------------------------------

// Without a gripper log: held[k] from the objects' motion alone. An object is held while it is
// off every support: from when the mean of 3 frames of its bottom's height above the surface
// under it exceeds `lifted` until it is within `set_down` again, provided it moves more than
// `lift` meanwhile (a tracker's bias alone does not lift it).
std::vector<int> holds_from_motion(Context& c, const std::vector<std::vector<Pose>>& poses,
                                   const std::vector<std::vector<char>>& observed,
                                   std::vector<std::string>& problems) {
  const int n = c.frames;
  const int count = static_cast<int>(c.movable.size());
  std::vector<int> held(static_cast<std::size_t>(n), -1);
  // The gap of every object at every frame, in the scene of that frame's poses.
  world::Scene s = c.in.objects.setting;
  s.bodies.clear();
  for (int m = 0; m < count; ++m) {
    world::Body b;
    b.name = c.object(m).object.name;
    b.kind = *world::body_kind_from_string(c.object(m).object.shape);
    b.extents = c.object(m).object.size;
    s.bodies.push_back(std::move(b));
  }
  std::vector<std::vector<double>> gap(static_cast<std::size_t>(count),
                                       std::vector<double>(static_cast<std::size_t>(n)));
  for (int k = 0; k < n; ++k) {
    for (int m = 0; m < count; ++m)
      s.bodies[static_cast<std::size_t>(m)].pose =
          poses[static_cast<std::size_t>(m)][static_cast<std::size_t>(k)];
    for (int m = 0; m < count; ++m)
      gap[static_cast<std::size_t>(m)][static_cast<std::size_t>(k)] = support_gap(s, m);
  }
  const auto mean_gap = [&](int m, int k) {
    double sum = 0;
    int used = 0;
    for (int t = std::max(0, k - 1); t <= std::min(n - 1, k + 1); ++t, ++used)
      sum += gap[static_cast<std::size_t>(m)][static_cast<std::size_t>(t)];
    return sum / used;
  };
  const auto pos = [&](int m, int k) {
    return poses[static_cast<std::size_t>(m)][static_cast<std::size_t>(k)].translation();
  };
  // A run still off the support at the last frame: the track may end right after the release,
  // with too few frames of rest for the mean. There the object's height is taken frame by frame
  // above the others where they came to rest (each averaged over the final frames it stays within
  // 2 cm of its last pose in, at most rest_window), so that only its own noise counts, against
  // `lifted`: the run ends at the first of the final frames in each of which it is seen that near
  // a support or not seen, the last of them seen. Where it is not seen after the release at all,
  // nothing says it was let go: it stays held to the end.
  const auto released_at_end = [&](int m, int first) {
    const auto& seen = observed[static_cast<std::size_t>(m)];
    int last_seen = n - 1;
    while (last_seen > first && !seen[static_cast<std::size_t>(last_seen)])
      --last_seen;
    world::Scene rest = s;
    for (int o = 0; o < count; ++o) {
      if (o == m)
        continue;
      const Eigen::Vector3d final_position = pos(o, n - 1);
      Eigen::Vector3d sum = Eigen::Vector3d::Zero();
      int used = 0;
      for (int t = n - 1; t >= std::max(0, n - 1 - c.options.rest_window) &&
                          (pos(o, t) - final_position).norm() <= 0.02;
           --t, ++used)
        sum += pos(o, t);
      rest.bodies[static_cast<std::size_t>(o)].pose =
          poses[static_cast<std::size_t>(o)][static_cast<std::size_t>(n - 1)];
      rest.bodies[static_cast<std::size_t>(o)].pose.translation() = sum / used;
    }
    const auto near_support = [&](int t) {
      rest.bodies[static_cast<std::size_t>(m)].pose =
          poses[static_cast<std::size_t>(m)][static_cast<std::size_t>(t)];
      return support_gap(rest, m) <= c.options.lifted;
    };
    for (int t = std::max(first, n - 4); t < n; ++t)
      fprintf(stderr, "m%d t%d seen%d gap%.4f\n", m, t, seen[t],
              (rest.bodies[m].pose = poses[m][t], support_gap(rest, m)));
    if (last_seen <= first || !near_support(last_seen))
      return n;
    int t = last_seen;
    while (t - 1 > first && (!seen[static_cast<std::size_t>(t - 1)] || near_support(t - 1)))
      --t;
    return t;
  };
  // Runs off the support, per object.
  struct Run {
    int object, first, end;  // [first, end)
  };
  std::vector<Run> runs;
  for (int m = 0; m < count; ++m) {
    for (int k = 0; k < n;) {
      if (mean_gap(m, k) <= c.options.lifted) {
        ++k;
        continue;
      }
      int end = k;
      while (end < n && mean_gap(m, end) > c.options.set_down)
        ++end;
      const bool open_at_end = end == n;
      if (open_at_end)
        end = released_at_end(m, k);
      double moved = 0;
      const Eigen::Vector3d before = pos(m, std::max(0, k - 1));
      for (int t = k; t < end; ++t)
        moved = std::max(moved, (pos(m, t) - before).norm());
      if (moved > c.options.lift)
        runs.push_back({m, k, end});
      k = open_at_end ? n : end;  // after a release at the end, at rest to the last frame
    }
  }
  std::sort(runs.begin(), runs.end(), [](const Run& a, const Run& b) { return a.first < b.first; });
  for (std::size_t i = 0; i < runs.size(); ++i) {
    const Run& r = runs[i];
    if (i > 0 && runs[i - 1].end > r.first) {
      problems.push_back(fmt::format(
          "frames {}-{}: {} and {} are both off their supports; which one the hand holds is "
          "ambiguous",
          c.im_id(r.first), c.im_id(std::min(r.end, runs[i - 1].end) - 1),
          c.object(runs[i - 1].object).object.name, c.object(r.object).object.name));
      continue;
    }
    for (int t = r.first; t < r.end; ++t)
      held[static_cast<std::size_t>(t)] = r.object;
    ++c.report.grasps;
  }
  return held;
}

// held[k]: the movable index the hand holds at frame k, or -1.
std::vector<int> holds(Context& c, const std::vector<std::vector<Pose>>& poses,
                       const std::vector<std::vector<char>>& observed,
                       std::vector<std::string>& problems) {
  const int n = c.frames;
  if (!c.in.gripper)
    return holds_from_motion(c, poses, observed, problems);
  std::vector<int> held(static_cast<std::size_t>(n), -1);
  const int count = static_cast<int>(c.movable.size());
  auto size = [&](int m) { return c.object(m).object.size; };
  auto pos = [&](int m, int k) {
    return poses[static_cast<std::size_t>(m)][static_cast<std::size_t>(k)].translation();
  };
  int k = 0;
  while (k < n) {
    const double w = c.width[static_cast<std::size_t>(k)];
    std::vector<int> qualified;
    int run_end = k + 1;  // the end of the longest candidate run
    for (int m = 0; m < count; ++m) {
      if (!gripper_closed_on(w, size(m)))
        continue;
      int r = k;
      while (r < n && gripper_closed_on(c.width[static_cast<std::size_t>(r)], size(m),
                                        c.options.gripper_margin))
        ++r;
      run_end = std::max(run_end, r);
      // It moves with the hand: away from where it was before the grasp (means of 3 frames,
      // so that tracking noise alone does not look like a lift).
      auto mean = [&](int from, int to) {  // [from, to)
        Eigen::Vector3d sum = Eigen::Vector3d::Zero();
        for (int t = from; t < to; ++t)
          sum += pos(m, t);
        return Eigen::Vector3d(sum / (to - from));
      };
      const Eigen::Vector3d before = k == 0 ? pos(m, 0) : mean(std::max(0, k - 3), k);
      double moved = 0;
      for (int t = k; t < r; ++t)
        moved = std::max(moved, (mean(t, std::min(t + 3, r)) - before).norm());
      // With the hand's pose: at the tool centre point in most of the frames it was seen in
      // (an interpolated pose of a frame it was not seen in says nothing).
      int near = 0, seen = 0;
      for (int t = k; t < r; ++t) {
        const auto i = static_cast<std::size_t>(t);
        if (!c.tcp[i] || !observed[static_cast<std::size_t>(m)][i])
          continue;
        ++seen;
        near += (pos(m, t) - c.tcp[i]->translation()).norm() < c.options.tcp_distance ? 1 : 0;
      }
      const bool at_hand = seen == 0 || 2 * near > seen;
      if (moved > c.options.lift && at_hand)
        qualified.push_back(m);
    }
    if (qualified.size() == 1) {
      const int m = qualified.front();
      int r = k;
      while (r < n && gripper_closed_on(c.width[static_cast<std::size_t>(r)], size(m),
                                        c.options.gripper_margin))
        ++r;
      for (int t = k; t < r; ++t)
        held[static_cast<std::size_t>(t)] = m;
      ++c.report.grasps;
      k = r;
      continue;
    }
    if (qualified.size() > 1) {
      std::vector<std::string> names;
      for (int m : qualified)
        names.push_back(c.object(m).object.name);
      problems.push_back(fmt::format(
          "frames {}-{}: the gripper closes and {} all move with it; which one it holds is "
          "ambiguous",
          c.im_id(k), c.im_id(run_end - 1), fmt::join(names, ", ")));
    }
    // Closed on nothing that moves (a touch, or an open hand): not a grasp.
    k = qualified.empty() && run_end > k + 1 ? run_end : k + 1;
  }
  return held;
}

// Once holding is known, a gap is filled again by what the object did: at rest it stayed where it
// was last seen in that rest (or where it is first seen again), in the hand it moved with the
// hand (with a joint log). A gap across a grasp is no longer a slow drift from the table to the
// lifted pose. Without an observation of its own piece, the interpolation stays.
void refill(const Context& c, int m, const Track& track, const std::vector<int>& held,
            std::vector<Pose>& poses) {
  const int n = c.frames;
  auto is_held = [&](int k) { return held[static_cast<std::size_t>(k)] == m; };
  // An observation a frame of the same piece can be filled from (in the hand: with its pose).
  auto usable = [&](int k) {
    const auto i = static_cast<std::size_t>(k);
    return track[i].has_value() && (!is_held(k) || c.tcp[i].has_value());
  };
  // The nearest usable observation before and after each frame, within its piece.
  std::vector<int> before(static_cast<std::size_t>(n), -1), after(static_cast<std::size_t>(n), -1);
  for (int k = 0, last = -1; k < n; ++k) {
    if (k > 0 && is_held(k) != is_held(k - 1))
      last = -1;
    if (usable(k))
      last = k;
    before[static_cast<std::size_t>(k)] = last;
  }
  for (int k = n - 1, next = -1; k >= 0; --k) {
    if (k + 1 < n && is_held(k) != is_held(k + 1))
      next = -1;
    if (usable(k))
      next = k;
    after[static_cast<std::size_t>(k)] = next;
  }
  for (int t = 0; t < n; ++t) {
    const auto it = static_cast<std::size_t>(t);
    if (track[it] || (is_held(t) && !c.tcp[it]))
      continue;
    const int b = before[it], a = after[it];
    int best = -1;
    if (b >= 0 && (a < 0 || t - b <= a - t))
      best = b;
    else if (a >= 0)
      best = a;
    if (best < 0 || std::abs(best - t) > c.options.max_gap + 1)
      continue;
    const auto io = static_cast<std::size_t>(best);
    poses[it] = is_held(t) ? *c.tcp[it] * c.tcp[io]->inverse() * *track[io] : *track[io];
  }
}

// --- 6. smoothing ---------------------------------------------------------------------------

// A held object does not move in the hand: with a joint log its pose is smoothed in the tool
// centre point frame, over the rest window, and carried along with the hand; without one, over
// the short window in the world. At rest, over the rest window in the world.
std::vector<Pose> smoothed(const Context& c, int m, const std::vector<Pose>& raw,
                           const std::vector<int>& held) {
  const int n = c.frames;
  auto in_hand = [&](int k) {
    return held[static_cast<std::size_t>(k)] == m && c.tcp[static_cast<std::size_t>(k)];
  };
  // The signal averaged: world poses, or poses in the tcp frame while in the hand; quaternions on
  // one hemisphere along the track, so that window sums average them.
  std::vector<Eigen::Vector4d> q(static_cast<std::size_t>(n));
  std::vector<Eigen::Vector3d> p(static_cast<std::size_t>(n));
  for (int k = 0; k < n; ++k) {
    const auto i = static_cast<std::size_t>(k);
    const Pose signal = in_hand(k) ? c.tcp[i]->inverse() * raw[i] : raw[i];
    Eigen::Vector4d v = Eigen::Quaterniond(signal.linear()).coeffs();
    if (k > 0 && v.dot(q[i - 1]) < 0)
      v = -v;
    q[i] = v;
    p[i] = signal.translation();
  }
  std::vector<Eigen::Vector4d> qs(static_cast<std::size_t>(n + 1), Eigen::Vector4d::Zero());
  std::vector<Eigen::Vector3d> ps(static_cast<std::size_t>(n + 1), Eigen::Vector3d::Zero());
  for (int k = 0; k < n; ++k) {
    const auto i = static_cast<std::size_t>(k);
    qs[i + 1] = qs[i] + q[i];
    ps[i + 1] = ps[i] + p[i];
  }
  // Pieces of frames in one state (at rest / held / held with the hand's pose known), between
  // the object's own grasps and releases.
  auto state = [&](int k) {
    return held[static_cast<std::size_t>(k)] != m ? 0 : (in_hand(k) ? 2 : 1);
  };
  std::vector<Pose> out(static_cast<std::size_t>(n));
  for (int a = 0; a < n;) {
    int b = a;
    while (b + 1 < n && state(b + 1) == state(a))
      ++b;
    const int h = state(a) == 1 ? c.options.smooth_window : c.options.rest_window;
    for (int t = a; t <= b; ++t) {
      const auto lo = static_cast<std::size_t>(std::max(a, t - h));
      const auto hi = static_cast<std::size_t>(std::min(b, t + h) + 1);
      const auto i = static_cast<std::size_t>(t);
      Pose pose = Pose::Identity();
      pose.translation() = (ps[hi] - ps[lo]) / static_cast<double>(hi - lo);
      const Eigen::Vector4d mean = qs[hi] - qs[lo];
      Eigen::Quaterniond r;
      r.coeffs() = mean.norm() > 1e-12 ? Eigen::Vector4d(mean.normalized()) : q[i];
      pose.linear() = r.toRotationMatrix();
      out[i] = state(a) == 2 ? *c.tcp[i] * pose : pose;
    }
    a = b + 1;
  }
  return out;
}

// Every frame's objects at rest set down on the surfaces under them (support.h): within `settle`
// of one, or from any height when the object is not seen once in that rest (a track that ends
// right after a release whose last frames lost its detection): it was let go where it was last
// seen in the hand, and a put-down ends with a straight descent.
void settle_at_rest(const Context& c, const std::vector<int>& held,
                    const std::vector<std::vector<char>>& observed,
                    std::vector<std::vector<Pose>>& poses) {
  const int n = c.frames;
  const std::size_t count = poses.size();
  std::vector<std::vector<double>> within(count, std::vector<double>(static_cast<std::size_t>(n)));
  for (std::size_t m = 0; m < count; ++m) {
    auto in_hand = [&](int k) { return held[static_cast<std::size_t>(k)] == static_cast<int>(m); };
    for (int a = 0; a < n;) {
      int b = a;
      while (b + 1 < n && in_hand(b + 1) == in_hand(a))
        ++b;
      bool seen = false;
      for (int t = a; t <= b; ++t)
        seen = seen || observed[m][static_cast<std::size_t>(t)] != 0;
      const double limit =
          in_hand(a) ? -1.0 : (seen ? c.options.settle : std::numeric_limits<double>::infinity());
      for (int t = a; t <= b; ++t)
        within[m][static_cast<std::size_t>(t)] = limit;
      a = b + 1;
    }
  }
  world::Scene s = c.in.objects.setting;
  s.bodies.clear();
  for (std::size_t m = 0; m < count; ++m) {
    world::Body b;
    b.kind = *world::body_kind_from_string(c.object(static_cast<int>(m)).object.shape);
    b.extents = c.object(static_cast<int>(m)).object.size;
    s.bodies.push_back(std::move(b));
  }
  std::vector<double> limits(count);
  for (int k = 0; k < n; ++k) {
    const auto i = static_cast<std::size_t>(k);
    s.robot.attached.reset();
    if (held[i] >= 0)
      s.robot.attached = world::Attachment{held[i], Pose::Identity()};
    for (std::size_t m = 0; m < count; ++m) {
      s.bodies[m].pose = poses[m][i];
      limits[m] = within[m][i];
    }
    settle(s, limits);
    for (std::size_t m = 0; m < count; ++m)
      poses[m][i] = s.bodies[m].pose;
  }
}

// --- 7. actions -----------------------------------------------------------------------------

void add_labelled_actions(const Context& c, Demonstration& d) {
  int previous_last = 0;
  const std::vector<ActionSegment>& actions = *c.in.actions;
  for (std::size_t i = 0; i < actions.size(); ++i) {
    const std::string w = fmt::format("{}: actions[{}]", c.in.actions_source, i);
    ActionSegment a = actions[i];
    if (a.first < c.first_id || a.last > c.im_id(c.frames - 1)) {
      fail(w, fmt::format("segment [{}, {}] is out of range (frames {} to {})", a.first, a.last,
                          c.first_id, c.im_id(c.frames - 1)));
    }
    a.first -= c.first_id;
    a.last -= c.first_id;
    check_action(a, d.objects, c.frames, previous_last, w);
    previous_last = a.last;
    d.actions.push_back(std::move(a));
  }
}

}  // namespace

TrackImportResult import_track(const tamp::Vocabulary& vocabulary, const TrackInputs& in,
                               const TrackImportOptions& options) {
  const world::Robot robot = world::Robot::panda();
  Context c(in, options, robot);
  if (in.poses.empty())
    fail(in.poses_source, "no frames");
  c.first_id = in.poses.front().id;
  for (std::size_t i = 0; i + 1 < in.poses.size(); ++i) {
    const int a = in.poses[i].id, b = in.poses[i + 1].id;
    if (b - a - 1 > options.max_gap) {
      fail(in.poses_source,
           fmt::format("frames {} to {} are missing ({} frames; at most {} are interpolated)",
                       a + 1, b - 1, b - a - 1, options.max_gap));
    }
  }
  c.frames = in.poses.back().id - c.first_id + 1;
  c.report.frames = c.frames;
  for (std::size_t i = 0; i < in.objects.objects.size(); ++i)
    if (!in.objects.objects[i].object.fixture)
      c.movable.push_back(static_cast<int>(i));

  gripper_per_frame(c);
  const Detections det = world_detections(c);
  std::vector<std::vector<Pose>> raw(c.movable.size());
  std::vector<std::vector<char>> observed(c.movable.size());
  std::vector<Track> tracks_of(c.movable.size());
  for (const auto& [obj_id, ids] : det.instances) {
    std::vector<Track> tracks = associate(c, obj_id, ids, det.by_frame.at(obj_id));
    for (std::size_t t = 0; t < ids.size(); ++t) {
      const auto m = static_cast<std::size_t>(ids[t]);
      raw[m] = fill_gaps(c, ids[t], tracks[t]);
      for (const auto& p : tracks[t])
        observed[m].push_back(p.has_value() ? 1 : 0);
      tracks_of[m] = std::move(tracks[t]);
    }
  }
  std::vector<std::string> hold_problems;
  const std::vector<int> held = holds(c, raw, observed, hold_problems);
  for (const auto& [obj_id, ids] : det.instances) {
    for (std::size_t t = 0; t < ids.size(); ++t)
      refill(c, ids[t], tracks_of[static_cast<std::size_t>(ids[t])], held,
             raw[static_cast<std::size_t>(ids[t])]);
  }

  Demonstration d;
  d.task = in.objects.task;
  d.setting = in.objects.setting;
  d.setting.bodies.clear();
  for (const TrackObject& o : in.objects.objects)
    if (!o.object.fixture)
      d.objects.push_back(o.object);
  for (const TrackObject& o : in.objects.objects)
    if (o.object.fixture)
      d.objects.push_back(o.object);
  d.hysteresis = options.hysteresis;
  std::vector<std::vector<Pose>> poses(c.movable.size());
  for (std::size_t m = 0; m < c.movable.size(); ++m)
    poses[m] = smoothed(c, static_cast<int>(m), raw[m], held);
  settle_at_rest(c, held, observed, poses);
  d.frames.resize(static_cast<std::size_t>(c.frames));
  for (int k = 0; k < c.frames; ++k) {
    const auto i = static_cast<std::size_t>(k);
    Frame& f = d.frames[i];
    f.time = c.im_id(k) / in.objects.fps;
    f.poses.reserve(c.movable.size());
    f.properties.reserve(c.movable.size());
    for (std::size_t m = 0; m < c.movable.size(); ++m) {
      f.poses.push_back(poses[m][i]);
      world::Properties props;
      for (const auto& [name, series] : c.object(static_cast<int>(m)).properties)
        props[name] = property_at(series, c.im_id(k));
      f.properties.push_back(std::move(props));
    }
    f.gripper = c.width[i];
    // Without a joint log the arm is unknown: the robot's home, which every reader accepts.
    f.joints = c.joints[i].value_or(c.robot.home());
    f.held = held[i];
  }
  if (in.actions) {
    c.report.labelled = true;
    add_labelled_actions(c, d);
  } else {
    const StateSequence states = logical_states(vocabulary, d, robot, segmentation_predicates());
    c.report.segmentation = segment_demonstration(vocabulary.signature(), d, states);
    for (std::string& p : hold_problems)
      c.report.segmentation.problems.insert(c.report.segmentation.problems.begin(), std::move(p));
    d.actions = c.report.segmentation.actions();
  }
  return {std::move(d), std::move(c.report)};
}

Pose camera_in_world(const TrackInputs& in, int id) {
  const auto it = in.cameras.find(id);
  if (it == in.cameras.end())
    fail(in.cameras_source, fmt::format("no camera for frame {}", id));
  if (it->second.world_to_camera)
    return it->second.world_to_camera->inverse();
  if (!in.objects.camera_in_base) {
    fail(in.cameras_source,
         fmt::format("frame {} has no cam_R_w2c / cam_t_w2c, and {} gives no camera_in_base", id,
                     in.objects_source));
  }
  return in.objects.setting.robot.base * *in.objects.camera_in_base;
}

std::vector<std::size_t> assign_instances(const std::vector<Pose>& start,
                                          const std::vector<Eigen::Vector3d>* hints) {
  const std::size_t m = start.size();
  std::vector<std::size_t> order(m);  // order[t] = detection of instance t
  std::iota(order.begin(), order.end(), 0);
  if (hints) {
    // The assignment of smallest total distance to the hinted positions (greedy beyond 7).
    auto cost = [&](const std::vector<std::size_t>& o) {
      double sum = 0;
      for (std::size_t t = 0; t < m; ++t)
        sum += (start[o[t]].translation() - (*hints)[t]).norm();
      return sum;
    };
    if (m <= 7) {
      std::vector<std::size_t> best = order;
      double best_cost = cost(order);
      while (std::next_permutation(order.begin(), order.end())) {
        if (const double x = cost(order); x < best_cost) {
          best_cost = x;
          best = order;
        }
      }
      return best;
    }
    std::vector<char> used(m, 0);
    for (std::size_t t = 0; t < m; ++t) {
      std::size_t pick = 0;
      double best = 1e18;
      for (std::size_t j = 0; j < m; ++j) {
        const double x = (start[j].translation() - (*hints)[t]).norm();
        if (!used[j] && x < best) {
          best = x;
          pick = j;
        }
      }
      used[pick] = 1;
      order[t] = pick;
    }
    return order;
  }
  // In the order of x, then y, then z.
  std::sort(order.begin(), order.end(), [&](std::size_t a, std::size_t b) {
    const Eigen::Vector3d pa = start[a].translation(), pb = start[b].translation();
    return std::tie(pa.x(), pa.y(), pa.z()) < std::tie(pb.x(), pb.y(), pb.z());
  });
  return order;
}

TrackInputs read_track_inputs(const std::string& poses, const std::string& camera,
                              const std::string& objects, const std::string& gripper,
                              const std::string& actions) {
  TrackInputs in;
  in.poses_source = poses;
  in.poses = bop::read_scene_gt_text(read_file(poses), poses);
  in.cameras_source = camera;
  in.cameras = bop::read_scene_camera(read_json_file(camera), camera);
  in.objects_source = objects;
  in.objects = load_track_objects(objects);
  if (!gripper.empty()) {
    in.gripper_source = gripper;
    in.gripper = load_gripper_csv(gripper);
  }
  if (!actions.empty()) {
    in.actions_source = actions;
    in.actions = track_actions_from_json(read_json_file(actions), actions);
  }
  return in;
}

Json to_json(const TrackImportReport& r) {
  Json warnings = Json::array();
  for (const TrackWarning& w : r.warnings)
    warnings.push_back({{"frame", w.frame}, {"message", w.message}});
  Json out = {{"frames", r.frames}, {"detections", r.detections}, {"interpolated", r.interpolated},
              {"grasps", r.grasps}, {"labelled", r.labelled},     {"warnings", warnings}};
  if (!r.labelled)
    out["segmentation"] = to_json(r.segmentation);
  return out;
}

}  // namespace di::demo
