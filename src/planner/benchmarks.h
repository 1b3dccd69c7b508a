// Planner benchmark instances: generated blocksworld, Tower of Hanoi, gripper and logistics
// problems over the domains shipped in data/pddl, plus the IPC instances of a directory when one is
// given. `domain-infer bench planner` times them; tests use the generators for problems of growing
// size.
#pragma once

#include <cstdint>
#include <optional>
#include <string>
#include <vector>

namespace di::planner {

// Text of data/pddl/<name>/domain.pddl of the data directory (core/data_dir.h).
std::string shipped_domain(const std::string& name);

// Random initial and goal towers of `blocks` blocks.
std::string blocksworld_problem(int blocks, std::uint64_t seed);
// All discs from the first peg to the last of three; the optimum is 2^discs - 1 moves.
std::string hanoi_problem(int discs);
// All balls from room a to room b with two grippers; the optimum is known in closed form.
std::string gripper_problem(int balls);
int gripper_optimal_length(int balls);
// Cities with a truck and two locations (one an airport) each, one airplane, random packages.
std::string logistics_problem(int cities, int packages, std::uint64_t seed);

struct BenchmarkCase {
  std::string name;
  std::string domain_text;
  std::string problem_text;
  std::string source;  // where it came from: "generated" or the file path
};

// The generated suite (blocksworld 5..40, hanoi 3..10, gripper, logistics) and, when ipc_dir names
// an existing directory, every <domain>/ with a domain.pddl and problem files in it.
std::vector<BenchmarkCase> planner_benchmark_cases(const std::optional<std::string>& ipc_dir);

}  // namespace di::planner

namespace di::planner {

struct BenchmarkResult {
  std::string name;
  bool solved = false;
  bool valid = false;  // the plan passed the validator
  std::string status;
  int length = 0;
  std::int64_t expanded = 0;
  int repetitions = 0;
  double median_ms = 0;  // parse + ground + search, in process
  double min_ms = 0;
};

// Times each case: parse domain and problem, ground, search; repeated until `budget_s` seconds
// or `max_repetitions` runs (at least `min_repetitions`), reporting the median.
BenchmarkResult run_benchmark_case(const BenchmarkCase& c, double time_limit_s, double budget_s,
                                   int min_repetitions, int max_repetitions);

// How closely a time limit holds: stress cases whose grounding or search outlasts the limits tried
// (blocksworld with 200 and 400 blocks, with both searches).
std::vector<BenchmarkCase> limit_benchmark_cases();

struct LimitResult {
  std::string name;
  std::string search;
  double limit_s = 0;
  double elapsed_s = 0;  // wall time of planner::solve (grounding, search, clean-up)
  double grounding_s = 0;
  double search_s = 0;
  std::string status;
  // The target: the call returns within 10 % + 50 ms of the limit.
  double allowed_s() const { return limit_s * 1.1 + 0.05; }
  bool kept() const { return elapsed_s <= allowed_s(); }
  double overshoot_s() const { return elapsed_s - limit_s; }
};

// One planner::solve of the (already parsed) case with `search` and time limit `limit_s`.
LimitResult run_limit_case(const BenchmarkCase& c, const std::string& search, double limit_s);

}  // namespace di::planner
