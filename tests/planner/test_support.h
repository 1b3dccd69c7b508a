// Helpers shared by the planner tests: parse texts, solve, validate.
#pragma once

#include <gtest/gtest.h>

#include <filesystem>
#include <string>

#include "core/data_dir.h"
#include "core/files.h"
#include "pddl/parser.h"
#include "pddl/validator.h"
#include "planner/benchmarks.h"
#include "planner/planner.h"

namespace di::planner::testing {

struct Instance {
  pddl::Domain domain;
  pddl::Problem problem;
};

inline Instance parse(const std::string& domain_text, const std::string& problem_text) {
  Instance i;
  i.domain = pddl::parse_domain(domain_text, "domain");
  i.problem = pddl::parse_problem(problem_text, i.domain, "problem");
  return i;
}

inline Options search_options(SearchKind kind,
                              AdmissibleHeuristic h = AdmissibleHeuristic::kLmCut) {
  Options o;
  o.search = kind;
  o.admissible = h;
  o.limits.time_s = 60;
  return o;
}

// Solves and checks the plan with the validator; returns the result.
inline Result solve_and_validate(const Instance& i, const Options& options) {
  Result r = solve(i.domain, i.problem, options);
  if (r.solved()) {
    auto v = pddl::validate(i.domain, i.problem, r.plan);
    EXPECT_TRUE(v.valid) << v.describe(i.domain, i.problem, r.plan);
  }
  return r;
}

// Real IPC instances: the sample in the repository (tests/data/ipc: four domains, three problems
// each), always there, and the developers' whole set (../shared/benchmarks/ipc), absent for users.
inline std::string ipc_sample_dir() {
  return std::string(DI_SOURCE_DIR) + "/tests/data/ipc";
}

inline std::string shared_ipc_dir() {
  return std::string(DI_SHARED_DIR) + "/benchmarks/ipc";
}

inline bool have_shared_ipc() {
  return std::filesystem::is_directory(shared_ipc_dir());
}

}  // namespace di::planner::testing
