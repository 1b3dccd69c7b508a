// End to end: infer --traces (the trace mode of infer) and bench amlgym, on the AMLGym sample in
// tests/data/amlgym.
#include <gtest/gtest.h>

#include <string>

#include "core/files.h"
#include "core/json.h"
#include "pddl/parser.h"
#include "tests/cli/cli_support.h"

namespace di::cli_test {
namespace {

std::string sample(const std::string& rest) {
  return std::string(DI_SOURCE_DIR) + "/tests/data/amlgym/" + rest;
}

std::string trace_args(const std::string& domain, const std::vector<int>& indices) {
  std::string traces = " --traces", problems = " --trace-problems";
  for (const int k : indices) {
    const std::string stem = std::to_string(k) + "_" + domain;
    traces += " " + sample("trajectories/learning/" + domain + "/" + stem + "_traj");
    problems += " " + sample("problems/learning/" + domain + "/" + stem + "_prob.pddl");
  }
  return "infer" + traces + problems + " --signature " + sample("domains/" + domain + ".pddl");
}

TEST(InferTraces, WritesADomainThatItsProblemsParseAgainst) {
  const std::string out = temp_path("learned-blocksworld.pddl");
  const Outcome r = run(trace_args("blocksworld", {0, 1, 2}) + " -o " + out);
  ASSERT_EQ(r.status, 0) << r.err << r.out;
  EXPECT_NE(r.out.find("; learned from 3 traces (28 actions)"), std::string::npos) << r.out;
  const pddl::Domain learned = pddl::load_domain(out);
  EXPECT_EQ(learned.name, "blocksworld");
  EXPECT_EQ(learned.actions.size(), 4u);
  EXPECT_NO_THROW(
      pddl::load_problem(sample("problems/solving/blocksworld/0_blocksworld_prob.pddl"), learned));
  // A plan of the learned domain is a plan of the reference.
  const Outcome plan =
      run("plan " + out + " " + sample("problems/solving/blocksworld/1_blocksworld_prob.pddl"));
  ASSERT_EQ(plan.status, 0) << plan.err;
  const std::string plan_file = temp_path("learned-blocksworld.plan");
  di::write_file_atomically(plan_file, plan.out);
  const Outcome valid =
      run("validate " + sample("domains/blocksworld.pddl") + " " +
          sample("problems/solving/blocksworld/1_blocksworld_prob.pddl") + " " + plan_file);
  EXPECT_EQ(valid.status, 0) << valid.out << valid.err;
  std::filesystem::remove(out);
  std::filesystem::remove(plan_file);
}

TEST(InferTraces, JsonWithoutOutputCarriesTheDomain) {
  const Outcome r = run(trace_args("satellite", {0, 5, 8}) + " --json");
  ASSERT_EQ(r.status, 0) << r.err;
  const Json j = di::parse_json(r.out, "stdout");
  EXPECT_EQ(j["traces"], 3);
  EXPECT_EQ(j["instances"]["switch_off"], 2);
  EXPECT_TRUE(j["unbuilt_actions"].empty());
  EXPECT_FALSE(j["negative_preconditions"].get<bool>());
  const std::string domain = j["domain"].get<std::string>();
  // switch_on deletes calibrated, seen once outside its precondition (trace 8).
  EXPECT_NE(domain.find("(not (calibrated ?x1))"), std::string::npos) << domain;
}

TEST(InferTraces, BadInputIsAUsageErrorWithItsLocation) {
  const std::string one_trace =
      " --traces " + sample("trajectories/learning/blocksworld/0_blocksworld_traj");
  expect_usage_error("infer" + one_trace + " --signature " + sample("domains/blocksworld.pddl"),
                     "1 traces but 0 problems");
  expect_usage_error("infer" + one_trace + " --trace-problems " +
                         sample("problems/learning/blocksworld/0_blocksworld_prob.pddl"),
                     "--traces needs --signature");
  expect_usage_error(trace_args("blocksworld", {0}) + " --demo x.json", "--demo, --task");
  expect_usage_error(trace_args("blocksworld", {0}) + " --method contraction",
                     "need --validation-problem");
  expect_usage_error("infer --task stacking", "give the demonstrations");
  // A trace of another domain: the first atom's predicate is unknown, at its line and column.
  const std::string wrong = temp_path("wrong-trace");
  di::write_file_atomically(wrong, "(:trajectory\n  (:state (at_robby r1 rooma)))\n");
  const Outcome r = run("infer --traces " + wrong + " --trace-problems " +
                        sample("problems/learning/blocksworld/0_blocksworld_prob.pddl") +
                        " --signature " + sample("domains/blocksworld.pddl") + " --json");
  EXPECT_EQ(r.status, 2);
  const Json j = di::parse_json(r.out, "stdout");
  EXPECT_EQ(j["file"], wrong);
  EXPECT_EQ(j["line"], 2);
  EXPECT_EQ(j["column"], 12);
  EXPECT_NE(j["error"].get<std::string>().find("unknown predicate 'at_robby'"), std::string::npos);
  std::filesystem::remove(wrong);
}

// Algorithm 1's baselines over the traces' model, Q_v executed in the reference domain.
TEST(InferTraces, ContractionWithTheSymbolicTester) {
  const std::string out = temp_path("contracted.pddl");
  const Outcome r =
      run(trace_args("blocksworld", {0, 1, 2}) + " --method contraction --validation-problem " +
          sample("problems/solving/blocksworld/0_blocksworld_prob.pddl") + " --reference " +
          sample("domains/blocksworld.pddl") + " -o " + out + " --json");
  ASSERT_EQ(r.status, 0) << r.err << r.out;
  const Json j = di::parse_json(r.out, "stdout");
  EXPECT_TRUE(j["solved"].get<bool>());
  EXPECT_EQ(j["output"], out);
  EXPECT_NO_THROW(pddl::load_domain(out));
  expect_usage_error(trace_args("blocksworld", {0}) + " --validation-problem " +
                         sample("problems/solving/blocksworld/0_blocksworld_prob.pddl"),
                     "needs --reference");
  expect_usage_error(trace_args("blocksworld", {0}) + " --validation-problem " +
                         sample("problems/solving/blocksworld/0_blocksworld_prob.pddl") +
                         " --reference " + sample("domains/blocksworld.pddl"),
                     "needs relevance scores");
  std::filesystem::remove(out);
}

TEST(BenchAmlgym, TableAndJsonOnTheSample) {
  const Outcome table = run("bench amlgym --dir " + sample("") + " --domain blocksworld");
  ASSERT_EQ(table.status, 0) << table.err;
  EXPECT_NE(table.out.find("blocksworld  learning"), std::string::npos) << table.out;
  const Outcome json =
      run("bench amlgym --dir " + sample("") + " --split learning --no-solving --json");
  ASSERT_EQ(json.status, 0) << json.err;
  const Json j = di::parse_json(json.out, "stdout");
  EXPECT_EQ(j["format"], "domain-infer/amlgym-results@1");
  ASSERT_EQ(j["rows"].size(), 2u);
  EXPECT_TRUE(j["rows"][1]["effects_exact"].get<bool>());
  EXPECT_TRUE(j["rows"][1]["problem_solving"].is_null());
  expect_usage_error("bench amlgym --dir " + sample("domains"), "not an AMLGym benchmark folder");
  expect_usage_error("bench amlgym --dir " + sample("") + " --domain gripper",
                     "no domain 'gripper'");
}

}  // namespace
}  // namespace di::cli_test
