// End-to-end checks of issue 11's classes of defects: outputs that never destroy data, limits that
// are kept and reported as limits, one validator for every value flag, loaders that name the file
// and the field, consistent --json output (errors included), and PDDL any planner can use.
#include <gtest/gtest.h>
#include <sys/stat.h>

#include <filesystem>
#include <sstream>
#include <string>
#include <vector>

#include "core/files.h"
#include "core/json.h"
#include "planner/benchmarks.h"
#include "tests/cli/cli_support.h"

namespace {

using namespace di::cli_test;
namespace fs = std::filesystem;

// A scratch directory of its own per test.
std::string infer_with(const std::string& demo, const std::string& rest) {
  return "infer --demo " + demo + " " + rest;  // scores: the shipped estimators
}

// 1. Outputs are written through symlinks, keep their mode, and never replace what is no file.
TEST(Hardening, OutputsThatAreNoRegularFilesAreRefusedAndSymlinksWrittenThrough) {
  const Scratch dir("outputs");
  fs::create_symlink("/dev/null", dir / "null");
  ASSERT_EQ(::mkfifo((dir / "fifo").c_str(), 0600), 0);
  fs::create_directory(dir / "sub");
  for (const std::string name : {"null", "fifo", "sub"}) {
    for (const std::string& args :
         {"generate --task stacking -o " + (dir / name),
          "generate --task stacking --pddl " + (dir / name),
          "record --task stacking --objects 2 -o " + (dir / name),
          "render " + shipped("scenes/tabletop.json") + " -o " + (dir / name)}) {
      expect_usage_error(args, "not a regular file: refusing to replace it");
    }
  }
  EXPECT_TRUE(fs::is_symlink(dir / "null"));
  EXPECT_TRUE(fs::is_fifo(dir / "fifo"));
  // Through a symlink to a regular file: the target is replaced, the link stays, the mode is kept.
  di::write_file_atomically(dir / "target.json", "old");
  ::chmod((dir / "target.json").c_str(), 0640);
  fs::create_symlink("target.json", dir / "link.json");
  ASSERT_EQ(run("generate --task stacking -o " + (dir / "link.json")).status, 0);
  EXPECT_TRUE(fs::is_symlink(dir / "link.json"));
  EXPECT_NE(di::read_file(dir / "target.json").find("tamp-problem@1"), std::string::npos);
  struct stat st {};
  ASSERT_EQ(::stat((dir / "target.json").c_str(), &st), 0);
  EXPECT_EQ(st.st_mode & 07777, 0640u);
  // "-" is standard output.
  const Outcome out = run("generate --task stacking --objects 2 -o -");
  ASSERT_EQ(out.status, 0) << out.err;
  EXPECT_EQ(di::parse_json(out.out, "stdout")["format"], "domain-infer/tamp-problem@1");
  const Outcome pddl = run("generate --task stacking --objects 2 --pddl -");
  ASSERT_EQ(pddl.status, 0) << pddl.err;
  EXPECT_EQ(pddl.out.rfind("(define (problem stacking-n2-s0)", 0), 0u) << pddl.out;
  expect_usage_error("generate --task stacking -o - --json", "--json prints to standard output");
  expect_usage_error("generate --task stacking -o - --pddl -", "only one output");
}

// 2. An input given as an output is refused by device and inode, also through links, before any
// work.
TEST(Hardening, AnInputGivenAsTheOutputIsRefusedBeforeAnyWork) {
  const Scratch dir("same");
  const std::string scene = dir / "s.json";
  fs::copy_file(shipped("scenes/tabletop.json"), scene);
  const std::string before = di::read_file(scene);
  fs::create_symlink("s.json", dir / "link.json");
  fs::create_hard_link(scene, dir / "hard.json");
  for (const std::string out : {"s.json", "link.json", "hard.json"})
    expect_usage_error("render " + scene + " -o " + (dir / out), "refusing to overwrite an input");
  EXPECT_EQ(di::read_file(scene), before);
  const std::string demo = dir / "d.json";
  fs::copy_file(shipped("demos/stacking-n3-s0.json"), demo);
  expect_usage_error(infer_with(demo, "--task stacking -o " + demo), "is also the input --demo");
  const std::string problem = dir / "p.json";
  ASSERT_EQ(run("generate --task stacking --objects 2 -o " + problem).status, 0);
  expect_usage_error("solve --problem " + problem + " --render " + problem, "is also the input");
  expect_usage_error("generate --task stacking -o " + (dir / "x") + " --pddl " + (dir / "x"),
                     "name the same file");
  EXPECT_EQ(di::read_file(demo), di::read_file(shipped("demos/stacking-n3-s0.json")));
}

// 3. A failed run leaves -o alone; --failure-output is where a failed search's domain goes.
TEST(Hardening, AFailedInferenceLeavesTheOutputAlone) {
  const Scratch dir("failed");
  const std::string out = dir / "domain.pddl";
  di::write_file_atomically(out, "precious");
  const std::string demo = shipped("demos/stacking-n3-s0.json");
  // No test allowed: the search stops before its first (with the shipped estimators one test
  // would solve stacking).
  const Outcome r = run(infer_with(demo, "--task stacking --max-tests 0 -o " + out +
                                             " --failure-output " + (dir / "failed.pddl")));
  EXPECT_EQ(r.status, 3) << r.err;
  EXPECT_NE(r.out.find("--max-tests 0"), std::string::npos) << r.out;
  EXPECT_EQ(di::read_file(out), "precious");
  EXPECT_NE(di::read_file(dir / "failed.pddl").find("(define (domain"), std::string::npos);
  // Without -o a solved domain is printed (after the summary, as PDDL comments: a domain file).
  const Outcome printed = run(infer_with(demo, "--task stacking --validation 1"));
  ASSERT_EQ(printed.status, 0) << printed.err;
  EXPECT_EQ(printed.out.rfind("; scores from the model", 0), 0u) << printed.out;
  EXPECT_NE(printed.out.find("\n; ours: solved"), std::string::npos) << printed.out;
  EXPECT_NE(printed.out.find("(define (domain"), std::string::npos) << printed.out;
  const Outcome json = run(infer_with(demo, "--task stacking --validation 1 --json"));
  ASSERT_EQ(json.status, 0) << json.err;
  const di::Json j = di::parse_json(json.out, "stdout");
  EXPECT_EQ(j["output"], nullptr);
  EXPECT_NE(j["domain"].get<std::string>().find("(define (domain"), std::string::npos);
}

// 4 and 5. A limit is kept and reported as a limit: exit 3, naming the flag.
TEST(Hardening, LimitsExitThreeAndSayWhichLimit) {
  const Scratch dir("limits");
  const std::string demo = shipped("demos/stacking-n3-s0.json");
  const Outcome r = run(infer_with(demo, "--task stacking --problem-time-limit 0.0005"));
  EXPECT_EQ(r.status, 3) << r.out << r.err;
  EXPECT_NE(r.out.find("--problem-time-limit 0.0005"), std::string::npos) << r.out;
  const Outcome j = run(infer_with(demo, "--task stacking --problem-time-limit 0.0005 --json"));
  EXPECT_EQ(j.status, 3);
  const di::Json out = di::parse_json(j.out, "stdout");
  EXPECT_GT(out["limited_tests"].get<int>(), 0);
  EXPECT_NE(out["limit"].get<std::string>().find("--problem-time-limit"), std::string::npos);
  // The planner's limits, each named; a 200-block problem outlasts them.
  di::write_file_atomically(dir / "p.pddl", di::planner::blocksworld_problem(200, 1));
  const std::string plan = "plan " + data("blocksworld/domain.pddl") + " " + (dir / "p.pddl");
  const Outcome time = run(plan + " --time-limit 0.3");
  EXPECT_EQ(time.status, 3) << time.err;
  EXPECT_NE(time.out.find("; no plan: time limit (--time-limit 0.3 s)"), std::string::npos)
      << time.out;
  const Outcome memory = run(plan + " --memory-limit 8 --json");
  EXPECT_EQ(memory.status, 3) << memory.err;
  EXPECT_EQ(di::parse_json(memory.out, "stdout")["limit"], "memory limit");
  const Outcome expansions = run(plan + " --max-expansions 0");
  EXPECT_EQ(expansions.status, 3) << expansions.err;
  EXPECT_NE(expansions.out.find("(--max-expansions 0)"), std::string::npos) << expansions.out;
}

// 7 and 8. One validator for every value flag of every subcommand: the same message for the same
// kind of flag, out-of-range integers refused (never wrapped), and every default in --help.
TEST(HardeningSlow, OneValidatorForEveryValueFlag) {
  const std::string plan =
      "plan " + data("blocksworld/domain.pddl") + " " + data("blocksworld/p5.pddl");
  const std::string demo = shipped("demos/stacking-n3-s0.json");
  const std::vector<std::string> with_time_limit = {
      plan, "solve --task stacking", "record --task stacking -o " + temp_path("never.json"),
      infer_with(demo, "--task stacking"), "bench planner --filter none"};
  for (const std::string& cmd : with_time_limit) {
    for (const std::string bad : {"0", "-1", "nan", "inf", "1e400", "abc", "2000000"}) {
      // infer's (optional) limit also takes "none".
      const Outcome r = run(cmd + " --time-limit " + bad);
      EXPECT_EQ(r.status, 2) << cmd << ": " << r.err;
      EXPECT_NE(
          r.err.find("error: --time-limit: expected seconds, a number > 0 and at most 1000000"),
          std::string::npos)
          << cmd << ": " << r.err;
      EXPECT_NE(r.err.find("got '" + bad + "'"), std::string::npos) << cmd << ": " << r.err;
    }
  }
  EXPECT_FALSE(fs::exists(temp_path("never.json")));
  for (const std::string& cmd : {std::string("generate --task stacking -o ") + temp_path("x"),
                                 std::string("solve --task stacking"),
                                 std::string("record --task stacking -o ") + temp_path("x"),
                                 infer_with(demo, "--task stacking")}) {
    for (const std::string bad : {"-1", "18446744073709551616", "1.5", "0x10", " 1"}) {
      expect_usage_error(
          cmd + " --seed '" + bad + "'",
          "--seed: expected an integer from 0 to 18446744073709551615, got '" + bad + "'");
    }
  }
  expect_usage_error(infer_with(demo, "--task stacking --validation-objects 0"),
                     "--validation-objects: expected an integer from 1 to 1000, got '0'");
  expect_usage_error(infer_with(demo, "--task stacking --validation-objects 1"),
                     "--validation-objects 1: task 'stacking' takes 2 to 17 objects");
  expect_usage_error(infer_with(demo, "--task stacking --validation-seed -1"),
                     "--validation-seed: expected an integer from 0");
  expect_usage_error(infer_with(demo, "--task stacking --max-tests -1"),
                     "--max-tests: expected an integer from 0 to 9223372036854775807, or 'none'");
  expect_usage_error(plan + " --memory-limit 0", "--memory-limit: expected megabytes");
  expect_usage_error("render " + shipped("scenes/tabletop.json") + " --width 5",
                     "--width: expected an integer from 100 to 4000, got '5'");
  expect_usage_error(plan + " --search dfs", "--search: expected one of gbfs-ff, astar, got 'dfs'");
  // Our flags' names, not CLI11's "At Most 1 required but received 2".
  expect_usage_error("generate --task stacking --seed 1 --seed 2 -o x",
                     "--seed was given 2 times; give it once");
  expect_usage_error(plan + " --heuristic hmax", "give --search astar too");
  EXPECT_EQ(run(plan + " --heuristic hmax --search astar").status, 0);

  // Every value flag shows its default (or is required) in --help: in CLI11's help an option
  // line is "  [-x,]--name TYPE[=default] [REQUIRED]   description".
  for (const std::string cmd :
       {"plan", "validate", "render", "infer", "solve", "record", "generate", "abstract", "tasks",
        "vocabulary", "bench planner", "bench tasks", "bench inference", "bench motion"}) {
    const Outcome help = run(cmd + " --help");
    ASSERT_EQ(help.status, 0) << cmd;
    std::istringstream lines(help.out);
    int checked = 0;
    for (std::string line; std::getline(lines, line);) {
      std::istringstream words(line);
      std::string name, type, next;
      words >> name >> type >> next;
      if (name.find("--") == std::string::npos || line.rfind("  -", 0) != 0 ||
          name == "-h,--help" || type.empty() || line.find(name + " " + type) == std::string::npos)
        continue;  // not an option line, or a flag without a value
      const bool free_text = type.rfind("TEXT", 0) == 0 || type.rfind("FILE", 0) == 0 ||
                             type.rfind("PATH", 0) == 0 || type.rfind("DIR", 0) == 0;
      if (free_text && type.find('=') == std::string::npos)
        continue;  // free text with no default (a file to read or write, a task name)
      ++checked;
      EXPECT_TRUE(type.find('=') != std::string::npos || next == "REQUIRED")
          << cmd << ": no default shown: " << line;
    }
    if (cmd == "plan" || cmd == "infer" || cmd == "solve") {
      EXPECT_GE(checked, 3) << cmd << "\n" << help.out;
    }
  }
}

// 8, continued: the learning and pose-track subcommands check their value flags with the same
// validator (exit 2 and the FlagSet's message, before any file is read or written).
TEST(HardeningSlow, LearningAndTrackSubcommandsUseTheOneValidator) {
  const std::string never = temp_path("never-written");
  const std::string dataset = "dataset -o " + never;
  const std::string train = "train --dataset missing.json -o " + never;
  const std::string import_track =
      "import-track --poses p.json --camera c.json --objects o.json -o " + never;
  const std::string export_track = "export-track missing.json -o " + never;
  const std::string seed_range = "expected an integer from 0 to 18446744073709551615, got '-1'";
  for (const std::string& cmd : {dataset, train, export_track})
    expect_usage_error(cmd + " --seed -1", "--seed: " + seed_range);
  expect_usage_error(dataset + " --per-task 0",
                     "--per-task: expected an integer from 1 to 100000, got '0'");
  expect_usage_error(dataset + " --threads 4294967297",
                     "--threads: expected an integer from 0 to 1024, got '4294967297'");
  expect_usage_error(dataset + " --time-limit 0",
                     "--time-limit: expected seconds, a number > 0 and at most 1000000, got '0'");
  expect_usage_error(train + " --epochs 0",
                     "--epochs: expected an integer from 1 to 100000, got '0'");
  expect_usage_error(train + " --layers 9", "--layers: expected an integer from 1 to 8, got '9'");
  expect_usage_error(train + " --dropout 1",
                     "--dropout: expected a number from 0 to 0.99, got '1'");
  expect_usage_error(train + " --learning-rate nan",
                     "--learning-rate: expected a number from 1e-09 to 9.99, got 'nan'");
  expect_usage_error(train + " --held-out 0",
                     "--held-out: expected a number from 0.01 to 0.99, got '0'");
  expect_usage_error(import_track + " --max-gap -1",
                     "--max-gap: expected an integer from 0 to 100000, got '-1'");
  expect_usage_error(import_track + " --gate 0", "--gate: expected a number from 1e-06 to 10");
  expect_usage_error(export_track + " --drop 1",
                     "--drop: expected a number from 0 to 0.999, got '1'");
  expect_usage_error(export_track + " --noise-mm -1",
                     "--noise-mm: expected a number from 0 to 1000, got '-1'");
  expect_usage_error(export_track + " --fps 1e400", "--fps: expected a number from 0 to 1000");
  expect_usage_error("bench tracks --seeds 0",
                     "--seeds: expected an integer from 1 to 1000, got '0'");
  expect_usage_error("bench tracks --objects 2.5",
                     "--objects: expected an integer from 1 to 1000, got '2.5'");
  expect_usage_error("bench tracks --timing-objects 11",
                     "--timing-objects: expected an integer from 4 to 10, got '11'");
  expect_usage_error("bench tracks --sweep-step 0", "--sweep-step: expected a number from 0.001");
  EXPECT_FALSE(fs::exists(never));

  // Their --help shows every value flag's default, as the other subcommands' do.
  for (const std::string cmd :
       {"dataset", "train", "import-track", "export-track", "bench tracks"}) {
    const Outcome help = run(cmd + " --help");
    ASSERT_EQ(help.status, 0) << cmd;
    for (const std::string flag : {"--seed", "--epochs", "--max-gap", "--drop", "--per-task"}) {
      const std::size_t at = help.out.find(flag + " ");
      if (at == std::string::npos)
        continue;
      const std::string line = help.out.substr(at, help.out.find('\n', at) - at);
      EXPECT_NE(line.find('='), std::string::npos) << cmd << ": no default shown: " << line;
    }
  }
}

// 6 and 7. Loaders name the file and the field, for every kind of bad value.
TEST(Hardening, LoadersNameTheFileAndTheField) {
  const Scratch dir("loaders");
  di::Json d = di::read_json_file(shipped("demos/stacking-n3-s0.json"));
  d["objects"][0]["fixture"] = "yes";
  di::write_json_file(dir / "fixture.json", d);
  expect_usage_error("abstract " + (dir / "fixture.json"),
                     dir / "fixture.json" + ": objects[0].fixture: expected true or false");
  d = di::read_json_file(shipped("demos/stacking-n3-s0.json"));
  d["actions"][0]["last"] = 4294967324u;
  di::write_json_file(dir / "last.json", d);
  expect_usage_error("abstract " + (dir / "last.json"),
                     ": actions[0].last: expected an integer from 0 to 28, got 4294967324");
}

// 9. A demonstration's task is checked: unknown is bad input; another task than Q_v's is an error
// unless the user says it is intended.
TEST(Hardening, ADemonstrationsTaskIsChecked) {
  const Scratch dir("tasks");
  di::Json d = di::read_json_file(shipped("demos/stacking-n3-s0.json"));
  d["task"] = "juggling";
  di::write_json_file(dir / "juggling.json", d);
  // A task name is a label (issue 21): a demonstration of a task nobody knows loads, but it is
  // not taken for another task's validation problems without --allow-other-task.
  EXPECT_EQ(run("abstract " + (dir / "juggling.json")).status, 0);
  expect_usage_error(infer_with(dir / "juggling.json", "--task stacking"),
                     "task: a demonstration of 'juggling', but the validation problems are of "
                     "'stacking' (give --allow-other-task");
  const std::string hanoi = shipped("demos/hanoi-n3-s0.json");
  expect_usage_error(infer_with(hanoi, "--task stacking"), "give --allow-other-task");
  const Outcome intended =
      run(infer_with(hanoi, "--task stacking --allow-other-task --max-tests 1"));
  EXPECT_NE(intended.status, 2) << intended.err;
}

// 10. A start configuration outside the joint limits is refused at load, naming the joint.
TEST(Hardening, AStartOutsideTheJointLimitsIsRefusedAtLoad) {
  const Scratch dir("joints");
  ASSERT_EQ(run("generate --task stacking --objects 2 -o " + (dir / "p.json")).status, 0);
  di::Json p = di::read_json_file(dir / "p.json");
  p["scene"]["robot"]["joints"][3] = 0.5;
  di::write_json_file(dir / "p.json", p);
  expect_usage_error("solve --problem " + (dir / "p.json"),
                     "scene.robot: joint 4 (panda_joint4) is 0.5 rad, outside the limits of panda "
                     "[-3.0718, -0.0698]");
  di::Json s = di::read_json_file(shipped("scenes/tabletop.json"));
  s["robot"]["joints"][0] = 4.0;
  di::write_json_file(dir / "s.json", s);
  expect_usage_error("render " + (dir / "s.json") + " -o " + (dir / "s.png"),
                     "robot: joint 1 (panda_joint1) is 4 rad");
}

// 11. A domain error has its location; with --json every error is one JSON object.
TEST(Hardening, DomainErrorsHaveTheirLocationAndJsonErrorsAreObjects) {
  const std::string domain = data("blocksworld/domain.pddl");
  expect_usage_error("solve --task stacking --domain " + domain,
                     domain + ":5:44: predicate 'ontable' is not in the vocabulary");
  const Outcome j = run("solve --task stacking --domain " + domain + " --json");
  EXPECT_EQ(j.status, 2);
  const di::Json e = di::parse_json(j.out, "stdout");
  EXPECT_EQ(e["error"], "predicate 'ontable' is not in the vocabulary");
  EXPECT_EQ(e["file"], domain);
  EXPECT_EQ(e["line"], 5);
  EXPECT_EQ(e["column"], 44);
  EXPECT_EQ(e["exit"], 2);
  // Usage errors too, and the keys in the documented order.
  const Outcome usage = run("plan --json --no-such-flag");
  EXPECT_EQ(usage.status, 2);
  EXPECT_EQ(usage.out.rfind("{\"error\":", 0), 0u) << usage.out;
  const di::Json u = di::parse_json(usage.out, "stdout");
  EXPECT_EQ(u["file"], nullptr);
  EXPECT_EQ(u["exit"], 2);
  std::size_t previous = 0;
  for (const std::string key : {"\"error\"", "\"file\"", "\"line\"", "\"column\"", "\"exit\""}) {
    const std::size_t at = usage.out.find(key);
    ASSERT_NE(at, std::string::npos) << key << " in " << usage.out;
    EXPECT_GE(at, previous) << key << " out of order in " << usage.out;
    previous = at;
  }
  const Outcome parse = run("plan " + domain + " /no/such/problem.pddl --json");
  EXPECT_EQ(di::parse_json(parse.out, "stdout")["file"], "/no/such/problem.pddl");
}

// 12. A write error on standard output is an error.
TEST(Hardening, WriteErrorsOnStandardOutputAreErrors) {
  if (!fs::exists("/dev/full"))
    GTEST_SKIP() << "no /dev/full";
  const Outcome r = run("plan " + data("blocksworld/domain.pddl") + " " +
                        data("blocksworld/p5.pddl") + " > /dev/full");
  EXPECT_NE(r.status, 0);
  EXPECT_NE(r.err.find("error: writing standard output failed"), std::string::npos) << r.err;
  const Outcome g = run("generate --task stacking -o - > /dev/full");
  EXPECT_NE(g.status, 0);
  EXPECT_NE(g.err.find("standard output: write failed"), std::string::npos) << g.err;
}

// One name for the same thing in every --json output; solve --render says where it wrote.
TEST(Hardening, SolvedIsTheOneNameAndRenderSaysWhereItWrote) {
  const Scratch dir("names");
  const Outcome p = run("plan " + data("blocksworld/domain.pddl") + " " +
                        data("blocksworld/p5.pddl") + " --json");
  EXPECT_EQ(di::parse_json(p.out, "stdout")["solved"], true);
  const Outcome s = run("solve --task stacking --objects 2 --json --render " + (dir / "s.png"));
  ASSERT_EQ(s.status, 0) << s.err;
  const di::Json js = di::parse_json(s.out, "stdout");
  EXPECT_EQ(js["solved"], true);
  EXPECT_FALSE(js.contains("success"));
  EXPECT_EQ(js["render"], dir / "s.png");
  const Outcome h = run("solve --task stacking --objects 2 --render " + (dir / "h.png"));
  EXPECT_NE(h.out.find("written to " + (dir / "h.png")), std::string::npos) << h.out;
  EXPECT_TRUE(fs::exists(dir / "h.png"));
  // -v adds progress on stderr.
  const Outcome v = run(
      infer_with(shipped("demos/stacking-n3-s0.json"), "--task stacking --validation 1 --json -v"));
  ASSERT_EQ(v.status, 0) << v.err;
  EXPECT_NE(v.err.find("infer: initial"), std::string::npos) << v.err;
}

// Inferred domains as ordinary PDDL: generate --pddl writes the symbolic problem, any planner's
// plan for it (ours here) validates, and solve --plan executes it with the skills.
TEST(Hardening, GeneratePddlPlanValidateAndSolvePlan) {
  const Scratch dir("pddl");
  for (const std::string task : {"stacking", "hanoi", "cooking"}) {
    const std::string domain = shipped("domains/" + task + ".pddl");
    const std::string problem = dir / (task + ".pddl");
    const std::string json = dir / (task + ".json");
    ASSERT_EQ(run("generate --task " + task + " --objects 3 --seed 4 -o " + json + " --pddl " +
                  problem + " --domain " + domain)
                  .status,
              0);
    const Outcome planned = run("plan " + domain + " " + problem);
    ASSERT_EQ(planned.status, 0) << task << ": " << planned.err;
    di::write_file_atomically(dir / (task + ".plan"), planned.out);
    EXPECT_EQ(run("validate " + domain + " " + problem + " " + (dir / (task + ".plan"))).status, 0)
        << task;
    const Outcome solved = run("solve --problem " + json + " --seed 4 --domain " + domain +
                               " --plan " + (dir / (task + ".plan")) + " --json");
    ASSERT_EQ(solved.status, 0) << task << ": " << solved.out << solved.err;
    EXPECT_EQ(di::parse_json(solved.out, "stdout")["planner_calls"], 0);
  }
  // The first refused step is reported.
  di::write_file_atomically(dir / "bad.plan", "(stack b1 b0)\n");
  const Outcome refused = run("solve --problem " + (dir / "stacking.json") + " --domain " +
                              shipped("domains/stacking.pddl") + " --plan " + (dir / "bad.plan"));
  EXPECT_EQ(refused.status, 1) << refused.err;
  EXPECT_NE(refused.out.find("reason: step 1 (stack b1 b0) failed"), std::string::npos)
      << refused.out;
  expect_usage_error("generate --task stacking --domain " + shipped("domains/stacking.pddl") +
                         " -o " + (dir / "x.json"),
                     "give --pddl too");
  expect_usage_error("generate --task washing --pddl " + (dir / "w.pddl") + " --domain " +
                         shipped("domains/stacking.pddl"),
                     "cannot express the goal");
}

}  // namespace
