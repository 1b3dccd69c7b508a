#include <gtest/gtest.h>
#include <sys/wait.h>

#include <array>
#include <cstdio>
#include <filesystem>
#include <string>

#include "core/files.h"
#include "core/json.h"

namespace {

struct Outcome {
  int status = -1;
  std::string out;  // stdout
  std::string err;  // stderr
};

std::string temp_path(const std::string& name) {
  return (std::filesystem::temp_directory_path() /
          ("di-cli-" + std::to_string(::getpid()) + "-" + name))
      .string();
}

// Runs domain-infer with `args` (shell words), capturing stdout, stderr and the exit status.
Outcome run(const std::string& args) {
  std::string err_file = temp_path("stderr");
  std::string cmd = std::string(DI_BINARY_DIR) + "/domain-infer " + args + " 2>" + err_file;
  Outcome r;
  FILE* pipe = ::popen(cmd.c_str(), "r");
  if (pipe == nullptr)
    return r;
  std::array<char, 4096> buf{};
  std::size_t n;
  while ((n = std::fread(buf.data(), 1, buf.size(), pipe)) > 0)
    r.out.append(buf.data(), n);
  int raw = ::pclose(pipe);
  r.status = WIFEXITED(raw) ? WEXITSTATUS(raw) : 128 + WTERMSIG(raw);
  r.err = di::read_file(err_file);
  std::filesystem::remove(err_file);
  return r;
}

std::string data(const std::string& rel) {
  return std::string(DI_SOURCE_DIR) + "/data/pddl/" + rel;
}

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

TEST(Cli, MalformedInputsAllExitTwoWithoutCrashing) {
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

}  // namespace
