// The behaviour-cloning benchmark behind `domain-infer bench bc` (issue 13): each basic task's
// shipped policies (data/models/bc/<task>-<features>.pt) run closed-loop on fresh problems of every
// object count, 10 per count by default, with generator seeds from 7000 (the policies were trained
// on the estimators' training problems, generator seeds below 100). The step budget of a problem is
// 3 × the length of its oracle task plan; each problem has its own time limit.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "core/json.h"

namespace di::experiments {

struct BcBenchmarkOptions {
  std::vector<std::string> tasks;     // empty: the nine basic tasks
  std::vector<std::string> features;  // empty: logical, continuous, hybrid
  int min_objects = 2;
  int max_objects = 9;  // each task's own range bounds it too
  int problems = 10;    // per object count
  std::uint64_t seed = 7000;
  int tries_per_step = 3;
  double time_limit = 30;
  std::string policy_dir;  // empty: data/models/bc
  int threads = 0;         // 0: all cores; the rows do not depend on it
};

struct BcBenchmarkRow {
  std::string task;
  std::string features;
  int objects = 0;
  int problems = 0;
  int solved = 0;
  std::int64_t motion_queries = 0;  // over the problems
  double time_s = 0;                // over the problems
};

// The path of a shipped policy.
std::string bc_policy_path(const std::string& dir, const std::string& task,
                           const std::string& features);

std::vector<BcBenchmarkRow> run_bc_benchmark(const BcBenchmarkOptions& options);
// {"rows":[{"task", "features", "objects", "problems", "solved", "motion_queries", "time_s"}]}
Json to_json(const std::vector<BcBenchmarkRow>& rows);

}  // namespace di::experiments
