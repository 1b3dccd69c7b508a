#include <gtest/gtest.h>

#include <algorithm>
#include <array>
#include <cstdio>
#include <filesystem>
#include <string>
#include <vector>

#include "core/files.h"
#include "core/json.h"
#include "tests/cli/cli_support.h"

namespace {

using namespace di::cli_test;

TEST(Cli, VersionAndHelpExitZero) {
  Outcome v = run("--version");
  EXPECT_EQ(v.status, 0);
  EXPECT_NE(v.out.find("domain-infer"), std::string::npos);
  for (const char* cmd :
       {"--help", "plan --help", "validate --help", "bench --help", "bench planner --help"}) {
    Outcome h = run(cmd);
    EXPECT_EQ(h.status, 0) << cmd;
    EXPECT_FALSE(h.out.empty()) << cmd;
  }
}

TEST(Cli, UsageErrorsExitTwo) {
  EXPECT_EQ(run("").status, 2);
  EXPECT_EQ(run("no-such-command").status, 2);
  EXPECT_EQ(run("plan").status, 2);
  EXPECT_EQ(run("plan " + data("blocksworld/domain.pddl") + " " + data("blocksworld/p5.pddl") +
                " --search dfs")
                .status,
            2);
}

TEST(Cli, PlanPrintsAPlanTheValidatorAccepts) {
  Outcome p =
      run("plan " + data("hanoi/domain.pddl") + " " + data("hanoi/p3.pddl") + " --search astar");
  ASSERT_EQ(p.status, 0) << p.err;
  std::string plan_file = temp_path("hanoi.plan");
  di::write_file_atomically(plan_file, p.out);
  Outcome v =
      run("validate " + data("hanoi/domain.pddl") + " " + data("hanoi/p3.pddl") + " " + plan_file);
  EXPECT_EQ(v.status, 0) << v.out << v.err;
  std::filesystem::remove(plan_file);
}

TEST(Cli, PlanJsonHasTheDocumentedFields) {
  Outcome p = run("plan " + data("blocksworld/domain.pddl") + " " + data("blocksworld/p5.pddl") +
                  " --json");
  ASSERT_EQ(p.status, 0) << p.err;
  di::Json j = di::parse_json(p.out, "stdout");
  EXPECT_EQ(j["solved"], true);
  EXPECT_EQ(j["length"], j["plan"].size());
  EXPECT_GT(j["length"].get<int>(), 0);
  EXPECT_GE(j["expanded"].get<int>(), 0);
  EXPECT_GE(j["time_s"].get<double>(), 0.0);
  EXPECT_EQ(j["plan"][0].get<std::string>().front(), '(');
}

TEST(Cli, UnsolvableExitsOneAndLimitExitsThree) {
  std::string problem = temp_path("self.pddl");
  di::write_file_atomically(problem, R"((define (problem self) (:domain blocksworld)
    (:objects a b - block) (:init (handempty) (ontable a) (ontable b) (clear a) (clear b))
    (:goal (on a a))))");
  Outcome u = run("plan " + data("blocksworld/domain.pddl") + " " + problem + " --json");
  EXPECT_EQ(u.status, 1) << u.err;
  EXPECT_EQ(di::parse_json(u.out, "stdout")["solved"], false);
  std::filesystem::remove(problem);

  Outcome big = run("plan " + data("hanoi/domain.pddl") + " " + data("hanoi/p3.pddl") +
                    " --search astar --max-expansions 2");
  EXPECT_EQ(big.status, 3) << big.err;
}

TEST(Cli, BadInputFilesExitTwoWithTheLocation) {
  std::string domain = temp_path("bad-domain.pddl");
  di::write_file_atomically(domain, "(define (domain d)\n  (:predicates (p ?x)\n");
  Outcome r = run("plan " + domain + " " + data("blocksworld/p5.pddl"));
  EXPECT_EQ(r.status, 2);
  EXPECT_NE(r.err.find(domain + ":"), std::string::npos) << r.err;
  std::filesystem::remove(domain);
  Outcome missing = run("plan /no/such/domain.pddl /no/such/problem.pddl");
  EXPECT_EQ(missing.status, 2);
  EXPECT_NE(missing.err.find("/no/such/domain.pddl"), std::string::npos);
}

TEST(CliSlow, MalformedInputsAllExitTwoWithoutCrashing) {
  std::filesystem::path dir = std::string(DI_SOURCE_DIR) + "/tests/data/pddl/malformed";
  if (!std::filesystem::is_directory(dir))
    GTEST_SKIP() << "no malformed corpus";
  int checked = 0;
  for (const auto& entry : std::filesystem::directory_iterator(dir)) {
    const std::string path = entry.path().string();
    if (entry.path().extension() != ".pddl")
      continue;
    // Each file is tried as a domain; and as a problem of the shipped blocksworld domain.
    Outcome as_domain = run("plan " + path + " " + data("blocksworld/p5.pddl"));
    Outcome as_problem = run("plan " + data("blocksworld/domain.pddl") + " " + path);
    EXPECT_TRUE(as_domain.status == 2 || as_problem.status == 2) << path;
    for (const Outcome* r : {&as_domain, &as_problem}) {
      EXPECT_LE(r->status, 3) << path << ": " << r->err;  // never a signal
      if (r->status == 2) {
        EXPECT_NE(r->err.find("error: "), std::string::npos) << path;
      }
    }
    ++checked;
  }
  EXPECT_GE(checked, 20);
}

TEST(Cli, BenchPlannerJsonListsCases) {
  Outcome b = run("bench planner --json --filter hanoi-3 --budget 0.01");
  ASSERT_EQ(b.status, 0) << b.err;
  di::Json j = di::parse_json(b.out, "stdout");
  ASSERT_EQ(j["cases"].size(), 1u);
  EXPECT_EQ(j["cases"][0]["name"], "hanoi-3");
  EXPECT_EQ(j["cases"][0]["solved"], true);
  EXPECT_EQ(j["cases"][0]["length"], 7);
  EXPECT_GT(j["cases"][0]["median_ms"].get<double>(), 0.0);
}

// The generators' ranges beyond the paper's, and why a task stops short of 20 objects.
TEST(Cli, TasksListsTheRangesAndTheLimits) {
  const Outcome r = run("tasks --json");
  ASSERT_EQ(r.status, 0) << r.err;
  const di::Json j = di::parse_json(r.out, "stdout");
  // The twelve, then the task files of data/tasks/ that are not the paper's (issue 21).
  ASSERT_GE(j["tasks"].size(), 17u);
  for (const di::Json& t : j["tasks"]) {
    EXPECT_EQ(t["paper_max_objects"], 9) << t.dump();
    EXPECT_EQ(t["limit_reason"].get<std::string>().empty(), t["max_objects"].get<int>() >= 20)
        << t.dump();
  }
  EXPECT_EQ(j["tasks"][0]["name"], "stacking");
  EXPECT_EQ(j["tasks"][0]["max_objects"], 17);
  const Outcome text = run("tasks");
  ASSERT_EQ(text.status, 0) << text.err;
  EXPECT_NE(text.out.find("painting         basic       2-20   2-9   paint every block"),
            std::string::npos)
      << text.out;
  EXPECT_NE(text.out.find("hanoi stops at 12 objects: the shortest plan has 2^n - 1 moves"),
            std::string::npos)
      << text.out;
}

TEST(Cli, GenerateWritesAProblemFile) {
  const std::string path = temp_path("sorting.json");
  const Outcome g = run("generate --task sorting --objects 4 --seed 5 -o " + path + " --json");
  ASSERT_EQ(g.status, 0) << g.err;
  const di::Json out = di::parse_json(g.out, "stdout");
  EXPECT_EQ(out["problem"], "sorting-n4-s5");
  EXPECT_EQ(out["objects"], 6);  // four blocks and two zones
  EXPECT_EQ(out["goal"], 4);
  const di::Json j = di::parse_json(di::read_file(path), path);
  EXPECT_EQ(j["format"], "domain-infer/tamp-problem@1");
  EXPECT_EQ(j["task"], "sorting");
  EXPECT_EQ(j["goal"].size(), 4u);
  std::filesystem::remove(path);
  EXPECT_EQ(run("generate --help").status, 0);
  expect_usage_error("generate --task juggling -o " + path, "unknown task 'juggling'");
  expect_usage_error("generate --task stacking --objects 18 -o " + path, "2 to 17 objects");
  EXPECT_EQ(run("generate --task stacking").status, 2);  // no -o
  EXPECT_FALSE(std::filesystem::exists(path));
}

// A saved problem solves exactly as the generated one (with the same seed for the skills).
TEST(Cli, SolveProblemFileMatchesSolveTask) {
  for (const std::string task : {"stacking", "hanoi"}) {
    const std::string path = temp_path(task + "-problem.json");
    ASSERT_EQ(run("generate --task " + task + " --objects 3 --seed 2 -o " + path).status, 0);
    const Outcome a = run("solve --task " + task + " --objects 3 --seed 2 --json");
    const Outcome b = run("solve --problem " + path + " --seed 2 --json");
    ASSERT_EQ(a.status, 0) << a.err;
    ASSERT_EQ(b.status, 0) << b.err;
    const di::Json ja = di::parse_json(a.out, "stdout");
    const di::Json jb = di::parse_json(b.out, "stdout");
    EXPECT_EQ(jb["solved"], true) << task;
    EXPECT_EQ(jb["problem"], task + "-n3-s2");
    for (const char* key : {"solved", "problem", "plan", "motion_queries", "planner_calls"})
      EXPECT_EQ(ja[key], jb[key]) << task << ": " << key;
    EXPECT_GT(jb["plan"].size(), 0u);
    std::filesystem::remove(path);
  }
}

// solve checks its flags before it reads a file: a bad combination is reported as such, not as the
// missing file it names.
TEST(Cli, SolveChecksFlagsBeforeReadingAnyFile) {
  const std::string problem = temp_path("no-such-problem.json");
  const std::string plan = temp_path("no-such-plan.txt");
  const std::string domain = temp_path("no-such-domain.pddl");
  for (const std::string& args :
       {"solve --problem " + problem + " --plan " + plan + " --replans 2",
        "solve --task stacking --domain " + domain + " --plan " + plan + " --replans 1",
        "solve --problem " + problem + " --task stacking --domain " + domain}) {
    const Outcome r = run(args);
    EXPECT_EQ(r.status, 2) << args << ": " << r.err;
    EXPECT_TRUE(r.err.find("--replans applies to planning") != std::string::npos ||
                r.err.find("not both") != std::string::npos)
        << args << ": " << r.err;
    for (const std::string& missing : {problem, plan, domain})
      EXPECT_EQ(r.err.find(missing), std::string::npos) << args << ": " << r.err;
  }
}

TEST(Cli, SolveTakesTheTaskOrAProblemFileNotBoth) {
  const std::string path = temp_path("both.json");
  ASSERT_EQ(run("generate --task stacking --objects 2 -o " + path).status, 0);
  expect_usage_error("solve --problem " + path + " --task stacking", "not both");
  expect_usage_error("solve --problem " + path + " --objects 2", "not both");
  expect_usage_error("solve", "give the problem");
  expect_usage_error("solve --objects 3 --seed 1", "give the problem");
  expect_usage_error("solve --problem /no/such/problem.json", "/no/such/problem.json");
  // A problem of no task has no oracle domain.
  di::Json j = di::parse_json(di::read_file(path), path);
  j.erase("task");
  di::write_file_atomically(path, j.dump());
  expect_usage_error("solve --problem " + path, "names no task");
  const Outcome own =
      run("solve --problem " + path + " --domain " + shipped("domains/stacking.pddl") + " --json");
  EXPECT_EQ(own.status, 0) << own.err;
  j["task"] = "juggling";
  di::write_file_atomically(path, j.dump());
  // A task is a label (issue 21): only the oracle domain needs it resolved.
  expect_usage_error("solve --problem " + path, "unknown task 'juggling'");
  di::write_file_atomically(path, "{\"format\": ");
  expect_usage_error("solve --problem " + path, path + ":1:12: invalid JSON");
  std::filesystem::remove(path);
}

// With no --scores, infer predicts them from the demonstration with the shipped estimators.
std::string infer_args(const std::string& validation, const std::string& output) {
  return "infer --demo " + shipped("demos/stacking-n3-s0.json") + " " + validation + " -o " +
         output + " --json";
}

TEST(Cli, InferWithTheShippedModelSolvesStackingFromTheShippedDemonstration) {
  const std::string out = temp_path("inferred-model.pddl");
  const Outcome r = run(infer_args("--task stacking --validation 3", out));
  ASSERT_EQ(r.status, 0) << r.err;
  const di::Json j = di::parse_json(r.out, "stdout");
  EXPECT_EQ(j["solved"], true);
  EXPECT_EQ(j["scores_source"]["kind"], "model");
  EXPECT_NE(j["scores_source"]["path"].get<std::string>().find("data/models/relevance.pt"),
            std::string::npos);
  // The predicted scores put exactly the stacking oracle's elements above 0.5.
  std::vector<std::string> top;
  for (const auto& [name, u] : j["scores"]["predicates"].items())
    if (u.get<double>() > 0.5)
      top.push_back(name);
  for (const auto& [name, u] : j["scores"]["actions"].items())
    if (u.get<double>() > 0.5)
      top.push_back(name);
  std::sort(top.begin(), top.end());
  EXPECT_EQ(top, (std::vector<std::string>{"clear", "hand-empty", "holding", "on", "on-table",
                                           "pick", "stack"}));
  EXPECT_NE(di::read_file(out).find("(:action stack"), std::string::npos);
  std::filesystem::remove(out);
  expect_usage_error("infer --demo " + shipped("demos/stacking-n3-s0.json") +
                         " --task stacking --scores x.json --model y.pt -o " + out,
                     "not both");
}

// Labeling's goal predicate and action occur in no training task, so the estimators score them near
// 0; infer still finds the labeling domain, and says which elements Q_v's goals made it take.
TEST(Cli, InferTakesWhatTheGoalsNeedEvenWhenTheEstimatorsMissIt) {
  const std::string demo = temp_path("labeling-demo.json");
  const std::string out = temp_path("labeling.pddl");
  ASSERT_EQ(run("record --task labeling --objects 3 --seed 0 -o " + demo).status, 0);
  const Outcome r =
      run("infer --demo " + demo + " --task labeling --validation 3 -o " + out + " --json");
  ASSERT_EQ(r.status, 0) << r.err;
  const di::Json j = di::parse_json(r.out, "stdout");
  EXPECT_EQ(j["solved"], true);
  EXPECT_LT(j["scores"]["predicates"]["labeled"].get<double>(), 0.5);
  EXPECT_LT(j["scores"]["actions"]["label"].get<double>(), 0.5);
  EXPECT_EQ(j["goal_support"], (di::Json{"predicate labeled", "action label"}));
  EXPECT_NE(di::read_file(out).find("(:action label"), std::string::npos);
  std::filesystem::remove(demo);
  std::filesystem::remove(out);
}

TEST(Cli, PredictWritesScoresFromDemonstrationsOrAProblem) {
  const std::string scores = temp_path("scores.json");
  const Outcome d = run("predict --demo " + shipped("demos/hanoi-n3-s0.json") + " -o " + scores);
  ASSERT_EQ(d.status, 0) << d.err;
  EXPECT_NE(d.out.find("omega_top {on, clear, smaller | move}"), std::string::npos) << d.out;
  const di::Json j = di::read_json_file(scores);
  EXPECT_EQ(j["format"], "domain-infer/scores@1");
  EXPECT_GT(j["actions"]["move"].get<double>(), 0.5);
  const std::string problem = temp_path("predict-problem.json");
  ASSERT_EQ(run("generate --task painting --objects 5 --seed 11 -o " + problem).status, 0);
  const Outcome p = run("predict --problem " + problem + " --json");
  ASSERT_EQ(p.status, 0) << p.err;
  const di::Json jp = di::parse_json(p.out, "stdout");
  EXPECT_GT(jp["predicates"]["painted"].get<double>(), 0.5);
  EXPECT_LT(jp["actions"]["pick"].get<double>(), 0.5);
  expect_usage_error("predict", "either --demo");
  expect_usage_error(
      "predict --problem " + problem + " --demo " + shipped("demos/hanoi-n3-s0.json"),
      "either --demo");
  std::filesystem::remove(scores);
  std::filesystem::remove(problem);
}

// A truncated model file, a file that is no model, and a dataset with a bad field are exit 2 with
// the file named; never a crash.
TEST(Cli, BadModelAndDatasetFilesAreUsageErrors) {
  const std::string truncated = temp_path("truncated.pt");
  const std::string model = di::read_file(shipped("models/relevance.pt"));
  di::write_file_atomically(truncated, model.substr(0, model.size() / 2));
  const std::string problem = temp_path("bad-model-problem.json");
  ASSERT_EQ(run("generate --task painting --objects 2 -o " + problem).status, 0);
  expect_usage_error("predict --problem " + problem + " --model " + truncated, truncated);
  const std::string text = temp_path("text.pt");
  di::write_file_atomically(text, "hello");
  expect_usage_error("predict --problem " + problem + " --model " + text, "not a readable model");
  expect_usage_error("infer --demo " + shipped("demos/stacking-n3-s0.json") +
                         " --task stacking --model " + truncated,
                     truncated);
  const std::string dataset = temp_path("bad-dataset.json");
  di::write_file_atomically(dataset, R"({"format": "domain-infer/dataset@1", "vocabulary": 3})");
  expect_usage_error("train --dataset " + dataset + " -o " + temp_path("never.pt"), dataset);
  for (const std::string& p : {truncated, problem, text, dataset})
    std::filesystem::remove(p);
}

// dataset -> train -> predict with the trained model, on a small set.
TEST(Cli, DatasetTrainPredict) {
  const std::string dataset = temp_path("dataset.json");
  const std::string model = temp_path("model.pt");
  const Outcome d = run("dataset --tasks painting sorting --per-task 3 --objects 2-3 --seed 5 -o " +
                        dataset + " --json");
  ASSERT_EQ(d.status, 0) << d.err;
  EXPECT_EQ(di::parse_json(d.out, "stdout")["problems"], 6);
  const Outcome t = run("train --dataset " + dataset + " --epochs 3 --hidden 4 --heads 1 -o " +
                        model + " --json");
  ASSERT_EQ(t.status, 0) << t.err;
  EXPECT_EQ(di::parse_json(t.out, "stdout")["epochs"], 3);
  EXPECT_NE(t.err.find("epoch    1"), std::string::npos) << t.err;
  const Outcome p = run("predict --demo " + shipped("demos/stacking-n3-s0.json") + " --model " +
                        model + " --json");
  ASSERT_EQ(p.status, 0) << p.err;
  EXPECT_EQ(di::parse_json(p.out, "stdout")["format"], "domain-infer/scores@1");
  expect_usage_error("dataset --tasks cook-and-plate -o " + dataset, "basic tasks only");
  expect_usage_error("dataset --objects 2-x -o " + dataset, "--objects");
  std::filesystem::remove(dataset);
  std::filesystem::remove(model);
}

// The validation problems the generator makes, given as files, give the same search.
TEST(Cli, InferWithValidationFilesMatchesTheGenerator) {
  std::string files;
  std::vector<std::string> paths;
  for (int seed = 1000; seed < 1003; ++seed) {
    paths.push_back(temp_path("validation-" + std::to_string(seed) + ".json"));
    ASSERT_EQ(run("generate --task stacking --objects 3 --seed " + std::to_string(seed) + " -o " +
                  paths.back())
                  .status,
              0);
    files += " --validation-file " + paths.back();
  }
  const std::string from_files = temp_path("inferred-files.pddl");
  const std::string generated = temp_path("inferred-generated.pddl");
  const Outcome a = run(infer_args(files, from_files));
  const Outcome b = run(infer_args("--task stacking --validation 3", generated));
  ASSERT_EQ(a.status, 0) << a.err;
  ASSERT_EQ(b.status, 0) << b.err;
  const di::Json ja = di::parse_json(a.out, "stdout");
  const di::Json jb = di::parse_json(b.out, "stdout");
  EXPECT_EQ(ja["solved"], true);
  for (const char* key : {"solved", "predicates", "actions", "size", "tests", "motion_queries"})
    EXPECT_EQ(ja[key], jb[key]) << key;
  const std::string domain = di::read_file(from_files);
  EXPECT_NE(domain.find("(define (domain"), std::string::npos);
  EXPECT_NE(domain.find("(:action stack"), std::string::npos) << domain;
  EXPECT_EQ(domain, di::read_file(generated));
  for (const std::string& p : paths)
    std::filesystem::remove(p);
  std::filesystem::remove(from_files);
  std::filesystem::remove(generated);
}

TEST(Cli, InferWithMemoizeFindsTheSameDomainPosingFewerQueries) {
  const std::string plain_out = temp_path("inferred-plain.pddl");
  const std::string memo_out = temp_path("inferred-memo.pddl");
  const Outcome plain = run(infer_args("--task stacking --validation 3", plain_out));
  const Outcome memo = run(infer_args("--task stacking --validation 3 --memoize", memo_out));
  ASSERT_EQ(plain.status, 0) << plain.err;
  ASSERT_EQ(memo.status, 0) << memo.err;
  const di::Json jp = di::parse_json(plain.out, "stdout");
  const di::Json jm = di::parse_json(memo.out, "stdout");
  for (const char* key : {"solved", "predicates", "actions", "size", "tests"})
    EXPECT_EQ(jm[key], jp[key]) << key;
  EXPECT_EQ(jp["memoized_motion_queries"], 0);
  EXPECT_GT(jm["memoized_motion_queries"].get<long long>(), 0);
  EXPECT_EQ(jm["motion_queries"].get<long long>() + jm["memoized_motion_queries"].get<long long>(),
            jp["motion_queries"].get<long long>());
  EXPECT_EQ(di::read_file(memo_out), di::read_file(plain_out));
  std::filesystem::remove(plain_out);
  std::filesystem::remove(memo_out);
}

// The stacking domain found leaves out `clear`: stack's ?x2 is free, and infer says what bound it.
TEST(Cli, InferReportsFreeParameters) {
  const std::string out = temp_path("inferred-free.pddl");
  const Outcome o = run(infer_args("--task stacking --validation 3", out));
  ASSERT_EQ(o.status, 0) << o.err;
  const di::Json j = di::parse_json(o.out, "stdout");
  ASSERT_TRUE(j["free_parameters"].is_array());
  for (const auto& f : j["free_parameters"]) {
    EXPECT_TRUE(f["action"].is_string());
    EXPECT_EQ(f["parameter"].get<std::string>().rfind("?x", 0), 0u);
    EXPECT_TRUE(f["bound_in_demonstrations"].is_array());
  }
  const Outcome text =
      run("infer --demo " + shipped("demos/stacking-n3-s0.json") + " --task stacking -o " + out);
  ASSERT_EQ(text.status, 0) << text.err;
  EXPECT_EQ(text.out.find("free parameter: ") != std::string::npos, !j["free_parameters"].empty())
      << text.out;
  expect_usage_error(infer_args("--task stacking --tie-breakings 0", out),
                     "--tie-breakings: expected an integer from 1 to 100");
  std::filesystem::remove(out);
}

TEST(Cli, BenchGeneralisationReportsItsScoreSource) {
  const Outcome o = run("bench generalisation --json --task painting --demo-seeds 0 --fresh 1");
  ASSERT_EQ(o.status, 0) << o.err;
  const di::Json j = di::parse_json(o.out, "stdout");
  EXPECT_EQ(j["scores_source"], "model");
  ASSERT_EQ(j["tasks"].size(), 1u);
  EXPECT_EQ(j["tasks"][0]["task"], "painting");
  EXPECT_EQ(j["tasks"][0]["fresh"][0]["objects"], 9);
  EXPECT_EQ(j["tasks"][0]["fresh"][0]["tried"], 1);
}

TEST(Cli, InferTakesTheTaskOrValidationFilesNotBoth) {
  const std::string path = temp_path("validation.json");
  const std::string out = temp_path("never.pddl");
  ASSERT_EQ(run("generate --task stacking --objects 2 -o " + path).status, 0);
  const std::string file = "--validation-file " + path;
  expect_usage_error(infer_args(file + " --task stacking", out), "not both");
  expect_usage_error(infer_args(file + " --validation 2", out), "not both");
  expect_usage_error(infer_args(file + " --validation-objects 3", out), "not both");
  expect_usage_error(infer_args(file + " --validation-seed 7", out), "not both");
  expect_usage_error(infer_args("", out), "give the validation problems");
  expect_usage_error(infer_args("--validation 2", out), "give the validation problems");
  expect_usage_error(infer_args("--validation-file /no/such/file.json", out), "/no/such/file.json");
  EXPECT_FALSE(std::filesystem::exists(out));
  std::filesystem::remove(path);
}

// Issue 23: a two-block stacking demonstration. Algorithm 1 alone (--refine none) runs out of
// elements; the refinement drops the coincidental (on-table ?x2) of stack and says where each
// precondition atom came from.
TEST(Infer, RefinesACoincidentalPreconditionAndReportsWhereEachAtomCameFrom) {
  const std::string demo = temp_path("stacking-n2.json");
  ASSERT_EQ(run("record --task stacking --objects 2 --seed 20000 -o " + demo).status, 0);
  const std::string base = "infer --demo " + demo + " --task stacking --validation 2";
  const Outcome plain = run(base + " --refine none --json");
  EXPECT_EQ(plain.status, 1) << plain.err;
  const di::Json p = di::parse_json(plain.out, "stdout");
  EXPECT_FALSE(p["solved"].get<bool>());
  EXPECT_FALSE(p["refinement"]["ran"].get<bool>());
  EXPECT_NE(p["failure"].get<std::string>().find("priority list ran out"), std::string::npos);

  const Outcome refined = run(base + " --json");
  ASSERT_EQ(refined.status, 0) << refined.err;
  const di::Json j = di::parse_json(refined.out, "stdout");
  EXPECT_TRUE(j["solved"].get<bool>());
  ASSERT_EQ(j["refinement"]["dropped"].size(), 1u);
  EXPECT_EQ(j["refinement"]["dropped"][0]["action"], "stack");
  EXPECT_EQ(j["refinement"]["dropped"][0]["atom"], "(on-table ?x2)");
  bool refine_test = false;
  for (const di::Json& t : j["trace"])
    refine_test = refine_test || t["stage"] == "refine";
  EXPECT_TRUE(refine_test);
  ASSERT_FALSE(j["preconditions"].empty());
  for (const di::Json& pre : j["preconditions"]) {
    EXPECT_FALSE(pre["steps"].empty()) << pre.dump();
    EXPECT_EQ(pre["steps"][0]["demonstration"], 1);
  }

  const Outcome text = run(base);
  EXPECT_EQ(text.status, 0) << text.err;
  EXPECT_NE(text.out.find(";   preconditions"), std::string::npos) << text.out;
  EXPECT_NE(text.out.find("from demonstration 1 step"), std::string::npos) << text.out;

  expect_usage_error(base + " --refine none --prior x.json", "--refine none");
  expect_usage_error(base + " --refine sometimes", "--refine");
  expect_usage_error(base + " --prior /nonexistent/prior.json", "/nonexistent/prior.json");
  std::filesystem::remove(demo);
}

TEST(Prior, CountsTheTrainingSetIntoAPriorFile) {
  const std::string dataset = temp_path("prior-dataset.json");
  const std::string prior = temp_path("prior.json");
  ASSERT_EQ(
      run("dataset --tasks unstacking --per-task 2 --objects 2 --seed 40 -o " + dataset).status, 0);
  const Outcome r = run("prior --dataset " + dataset + " -o " + prior + " --json");
  ASSERT_EQ(r.status, 0) << r.err;
  const di::Json j = di::parse_json(r.out, "stdout");
  EXPECT_EQ(j["problems"], 2);
  EXPECT_GT(j["observations"].get<int>(), 0);
  EXPECT_EQ(di::read_json_file(prior)["format"], "domain-infer/precondition-prior@1");
  expect_usage_error("prior --dataset " + dataset + " -o " + prior + " --strength 0", "--strength");
  expect_usage_error("prior --dataset " + dataset + " -o " + dataset, "-o");
  std::filesystem::remove(dataset);
  std::filesystem::remove(prior);
}

}  // namespace
