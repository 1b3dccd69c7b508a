// domain-infer bc train / bc solve end to end: a policy file is written, run closed-loop with the
// solve JSON shape, and bad policy files or flag combinations exit 2.
#include <gtest/gtest.h>

#include <filesystem>
#include <string>

#include "core/files.h"
#include "core/json.h"
#include "tests/cli/cli_support.h"

namespace {

using namespace di::cli_test;

// Trained once for the file (a few seconds): stacking, logical features, 30 epochs.
const std::string& stacking_policy() {
  static const std::string path = [] {
    std::string p = temp_path("stacking-logical.pt");
    Outcome t = run("bc train --task stacking --features logical --epochs 30 -q --json -o " + p);
    EXPECT_EQ(t.status, 0) << t.err;
    di::Json j = di::parse_json(t.out, "stdout");
    EXPECT_EQ(j["task"], "stacking");
    EXPECT_EQ(j["features"], "logical");
    EXPECT_GT(j["train_problems"].get<int>(), 0);
    return p;
  }();
  return path;
}

TEST(BcCli, SolveRunsThePolicyAndPrintsTheSolveJsonShape) {
  Outcome s =
      run("bc solve --task stacking --objects 3 --seed 2 --json --policy " + stacking_policy());
  ASSERT_TRUE(s.status == 0 || s.status == 1) << s.err;
  di::Json j = di::parse_json(s.out, "stdout");
  for (const char* key : {"solved", "problem", "plan", "motion_queries", "planner_calls", "replans",
                          "time_s", "limit_hit", "reason"})
    EXPECT_TRUE(j.contains(key)) << key;
  EXPECT_EQ(j["solved"], s.status == 0);
  EXPECT_EQ(j["features"], "logical");
  EXPECT_GE(j["step_budget"].get<int>(), 3);
  EXPECT_LE(j["decisions"].get<int>(), j["step_budget"].get<int>());
  EXPECT_TRUE(j["stop"] == "goal" || j["stop"] == "step budget") << j["stop"];
}

TEST(BcCli, ATinyStepBudgetStopsTheRunWithExitOne) {
  Outcome s = run("bc solve --task stacking --objects 5 --step-budget 1 --json --policy " +
                  stacking_policy());
  EXPECT_EQ(s.status, 1) << s.err;
  di::Json j = di::parse_json(s.out, "stdout");
  EXPECT_EQ(j["stop"], "step budget");
  EXPECT_EQ(j["decisions"], 1);
}

TEST(BcCliSlow, BadPoliciesAndFlagsExitTwo) {
  // Another task's policy.
  Outcome other = run("bc solve --task sorting --objects 3 --policy " + stacking_policy());
  EXPECT_EQ(other.status, 2);
  EXPECT_NE(other.err.find("a policy of task 'stacking'"), std::string::npos) << other.err;
  // A truncated file and a file that is none.
  const std::string bytes = di::read_file(stacking_policy());
  const std::string half = temp_path("half.pt");
  di::write_file_atomically(half, bytes.substr(0, bytes.size() / 2));
  EXPECT_EQ(run("bc solve --task stacking --policy " + half).status, 2);
  EXPECT_EQ(run("bc solve --task stacking --policy " + data("hanoi/p3.pddl")).status, 2);
  std::filesystem::remove(half);
  // Flags.
  EXPECT_EQ(run("bc train --task stacking --features visual -o " + temp_path("x.pt")).status, 2);
  EXPECT_EQ(run("bc train --task no-such-task -o " + temp_path("x.pt")).status, 2);
  EXPECT_EQ(run("bc solve --policy " + stacking_policy()).status, 2);
  EXPECT_EQ(run("bc solve --task stacking --tries 0 --policy " + stacking_policy()).status, 2);
  EXPECT_EQ(run("bc").status, 2);
}

}  // namespace
