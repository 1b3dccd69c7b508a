// The pose-track benchmark behind `domain-infer bench tracks`: for each basic task and seed,
// record a demonstration, export it as a tracker would see it (pose noise, dropped detections,
// no labels), import it, and check that the automatic segmentation recovers the demonstrated
// action sequence and that `infer` finds the same domain from the imported track as from the
// clean recording. A sweep over the noise says where each task first breaks, and a long track
// times the importer.
#pragma once

#include <cstdint>
#include <functional>
#include <optional>
#include <string>
#include <vector>

#include "core/json.h"
#include "demo/logical.h"
#include "inference/scores.h"
#include "inference/search.h"

namespace di::experiments {

// Relevance scores for a task's search; the default (empty) is scores_around the oracle domain
// (0.85 / 0.15, σ = 0.1, seeded). The bench compares the domain inferred from a track with the one
// inferred from its clean recording, so both searches get the same scores, whoever made them.
using ScoresFor = std::function<inference::Scores(const std::string& task, std::uint64_t seed)>;

struct TrackBenchOptions {
  std::vector<std::string> tasks;  // empty: the basic tasks
  int seeds = 3;                   // demonstrations 0, 1, ... per task
  int objects = 3;
  double noise_mm = 5.0;
  double noise_deg = 2.0;
  double drop = 0.05;
  double pad_s = 1.0;  // still video before and after the demonstration
  double fps = 30.0;   // the track's frame rate (recordings have 10 frames per second)
  // A gripper log with the track; without one (a human demonstration), holding is decided from
  // the objects' motion alone.
  bool gripper = true;
  bool infer = true;   // compare the inferred domains
  int validation = 3;  // |Q_v|: 3, 4, 5 objects
  ScoresFor scores;
  // The sweep: position noise 0, step, ..., max (mm), rotation noise noise_deg / noise_mm per mm.
  bool sweep = true;
  double sweep_max_mm = 20.0;
  double sweep_step_mm = 2.0;
  // The timing: an import of a track of `timing_frames` frames with `timing_objects` objects.
  bool timing = true;
  int timing_frames = 10000;
  int timing_objects = 10;
  inference::Budget budget{.max_tests = 400, .max_motion_queries = -1, .time_s = 300};
};

struct TrackCase {
  std::string task;
  std::uint64_t seed = 0;
  int frames = 0;
  int actions = 0;
  bool segmentation_exact = false;   // explained, and the demonstrated sequence of actions
  std::string segmentation_problem;  // the first problem or difference, if any
  bool trajectory_equal = false;     // the logical trajectory over all of P equals the clean one
  bool oracle_trajectory_equal = false;    // the same over the oracle domain's predicates
  bool inferred = false;                   // infer was run
  bool same_domain = false;                // the domain from the track is the clean recording's
  std::string clean_domain, track_domain;  // domain sets, as to_string(signature, set)
  double import_ms = 0;
};

struct SweepPoint {
  double noise_mm = 0;
  double noise_deg = 0;
  int passed = 0;  // seeds whose segmentation is exact and oracle trajectory equal
  int tried = 0;
};

struct TaskSweep {
  std::string task;
  std::vector<SweepPoint> points;
  std::optional<double> breaks_at_mm;  // the first noise level where a seed fails
};

struct TrackTiming {
  int frames = 0;
  int objects = 0;
  int detections = 0;
  std::size_t bytes = 0;  // of the BOP and gripper files
  double parse_ms = 0;    // reading the JSON and CSV texts
  double import_ms = 0;   // association, gaps, holds, smoothing, segmentation
  double cpu_ms = 0;      // processor time of both (less sensitive to a loaded machine)
  int actions = 0;
  bool segmentation_ok = false;
};

struct TrackBenchResult {
  std::vector<TrackCase> cases;
  int segmentation_exact = 0;
  int same_domain = 0;
  int both = 0;  // exact segmentation and the same domain
  std::vector<TaskSweep> sweeps;
  std::optional<TrackTiming> timing;
};

TrackBenchResult run_track_benchmark(const TrackBenchOptions& options);
Json to_json(const TrackBenchResult& result);

}  // namespace di::experiments
