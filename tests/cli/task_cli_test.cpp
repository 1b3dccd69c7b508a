// A new task without new code, end to end: a task defined only by a task file in this test's
// temporary folder (with its reference domain beside it), not one of the twelve, goes through
// generate, record, infer (validation problems from --task FILE, and from import-problem on an
// exported track) and solve at 9 objects; record --problem with a domain and with a plan; and the
// task file's errors come out as input errors naming the field.
#include <gtest/gtest.h>

#include <cstdlib>
#include <filesystem>
#include <string>

#include "cli_support.h"
#include "core/files.h"
#include "core/json.h"

namespace {

namespace fs = std::filesystem;

using di::cli_test::Outcome;
using di::cli_test::run;

fs::path work_dir() {
  static const fs::path dir = di::cli_test::test_folder("task-cli");
  return dir;
}

std::string in_dir(const std::string& name) {
  return (work_dir() / name).string();
}

// Paint every block and put it into the one zone: a composition the twelve do not have.
constexpr const char* kTask = R"({
  "format": "domain-infer/task@1",
  "name": "paint-and-zone",
  "description": "paint every block and put it into the zone",
  "objects": {"min": 2, "max": 9},
  "reference_domain": "paint-and-zone.pddl",
  "fixtures": [{"name": "zone", "kind": "zone", "type": "zone", "position": [0.22, 0.46],
                "size": [0.3, 0.3, 0.0]}],
  "kinds": [{"name": "block", "type": "block", "prefix": "b", "shape": "box",
             "side": [0.04, 0.046], "properties": {"mass": [0.1, 0.5]},
             "count": "objects", "arrangement": {"scattered": {}}}],
  "goal": [{"each": "block", "atom": ["painted", "?"]},
           {"each": "block", "atom": ["in", "?", "zone"]}]
})";

constexpr const char* kDomain = R"((define (domain paint-and-zone)
  (:requirements :strips :typing :negative-preconditions)
  (:types item place - object block food disc pen - item zone sink stove bin plate peg - place)
  (:predicates (on-table ?x - item) (holding ?x - item) (hand-empty) (in ?x - item ?p - place)
               (painted ?x - item))
  (:action pick :parameters (?x - item) :precondition (and (hand-empty) (on-table ?x))
    :effect (and (holding ?x) (not (hand-empty)) (not (on-table ?x))))
  (:action put-in :parameters (?x - item ?p - zone) :precondition (holding ?x)
    :effect (and (in ?x ?p) (hand-empty) (not (holding ?x))))
  (:action paint :parameters (?x - item) :precondition (and (hand-empty) (not (painted ?x)))
    :effect (painted ?x)))
)";

class TaskCli : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    di::write_file_atomically(in_dir("paint-and-zone.json"), kTask);
    di::write_file_atomically(in_dir("paint-and-zone.pddl"), kDomain);
  }
  static void TearDownTestSuite() { fs::remove_all(work_dir()); }
  static std::string task() { return in_dir("paint-and-zone.json"); }
};

TEST_F(TaskCli, ANewTaskFromAFileGoesFromGenerateToSolveAtNineObjects) {
  // generate: the problem carries the task's name as its label.
  Outcome r = run("generate --task " + task() + " --objects 4 --seed 3 -o " + in_dir("p4.json"));
  ASSERT_EQ(r.status, 0) << r.err;
  const di::Json p4 = di::read_json_file(in_dir("p4.json"));
  EXPECT_EQ(p4["task"], "paint-and-zone");
  EXPECT_EQ(p4["goal"].size(), 8u);

  // record: the reference domain beside the file solves it.
  r = run("record --task " + task() + " --objects 3 --seed 0 --json -o " + in_dir("demo.json"));
  ASSERT_EQ(r.status, 0) << r.err;
  EXPECT_EQ(di::parse_json(r.out, "record")["task"], "paint-and-zone");

  // infer with Q_v from the task file's generator.
  r = run("infer --demo " + in_dir("demo.json") + " --task " + task() + " --memoize --json -o " +
          in_dir("generated-qv.pddl"));
  ASSERT_EQ(r.status, 0) << r.out << r.err;
  EXPECT_TRUE(di::parse_json(r.out, "infer")["solved"].get<bool>());

  // Q_v from perceived scenes: two demonstrations exported as tracks, each turned back into a
  // problem from its first and last frame.
  for (const std::string seed : {"1", "2"}) {
    r = run("record --task " + task() + " --objects 3 --seed 10" + seed + " -o " +
            in_dir("v" + seed + ".json"));
    ASSERT_EQ(r.status, 0) << r.err;
    r = run("export-track " + in_dir("v" + seed + ".json") + " --noise-mm 1 --noise-deg 0.5 " +
            "--seed " + seed + " --json -o " + in_dir("track" + seed));
    ASSERT_EQ(r.status, 0) << r.err;
    const int frames = di::parse_json(r.out, "export-track")["frames"].get<int>();
    const std::string t = in_dir("track" + seed) + "/";
    r = run("import-problem --poses " + t + "scene_gt.json --camera " + t +
            "scene_camera.json --objects " + t + "objects.json --initial-frame 0 --goal-frame " +
            std::to_string(frames - 1) + " --goal-predicates painted,in --json -o " +
            in_dir("q" + seed + ".json"));
    ASSERT_EQ(r.status, 0) << r.err;
    const di::Json q = di::read_json_file(in_dir("q" + seed + ".json"));
    EXPECT_EQ(q["task"], "paint-and-zone");
    // The perceived goal is the task's: every block painted and in the zone.
    EXPECT_EQ(q["goal"].size(), 6u) << q["goal"].dump();
    for (const auto& atom : q["goal"]) {
      const std::string a = atom.get<std::string>();
      EXPECT_TRUE(a.rfind("(painted ", 0) == 0 || a.find(" zone)") != std::string::npos) << a;
    }
  }
  r = run("infer --demo " + in_dir("demo.json") + " --validation-file " + in_dir("q1.json") +
          " --validation-file " + in_dir("q2.json") + " --memoize --json -o " +
          in_dir("perceived-qv.pddl"));
  ASSERT_EQ(r.status, 0) << r.out << r.err;

  // solve at 9 objects with both inferred domains.
  for (const char* domain : {"generated-qv.pddl", "perceived-qv.pddl"}) {
    r = run("solve --task " + task() + " --objects 9 --seed 7 --json --domain " + in_dir(domain));
    ASSERT_EQ(r.status, 0) << domain << ": " << r.out << r.err;
    EXPECT_TRUE(di::parse_json(r.out, "solve")["solved"].get<bool>()) << domain;
  }
}

TEST_F(TaskCli, RecordTakesAProblemFileWithADomainOrAPlan) {
  ASSERT_EQ(
      run("generate --task " + task() + " --objects 2 --seed 4 -o " + in_dir("p2.json")).status, 0);
  // With the reference domain given as a file: the problem's label alone would not find it.
  Outcome r = run("record --problem " + in_dir("p2.json") + " --domain " +
                  in_dir("paint-and-zone.pddl") + " -o " + in_dir("from-domain.json"));
  ASSERT_EQ(r.status, 0) << r.err;
  EXPECT_EQ(di::read_json_file(in_dir("from-domain.json"))["actions"].size(), 6u);
  // A plan executed step by step by the skills, with no domain at all (teleoperation's stand-in).
  di::write_file_atomically(in_dir("p2.plan"),
                            "(paint b0)\n(pick b0)\n(put-in b0 zone)\n(paint b1)\n(pick b1)\n"
                            "(put-in b1 zone)\n");
  r = run("record --problem " + in_dir("p2.json") + " --plan " + in_dir("p2.plan") + " -o " +
          in_dir("from-plan.json"));
  ASSERT_EQ(r.status, 0) << r.err;
  const di::Json d = di::read_json_file(in_dir("from-plan.json"));
  EXPECT_EQ(d["actions"].size(), 6u);
  EXPECT_EQ(d["task"], "paint-and-zone");
  // A plan the world refuses records nothing (exit 1), as a failed solve does.
  di::write_file_atomically(in_dir("bad.plan"), "(put-in b0 zone)\n");
  r = run("record --problem " + in_dir("p2.json") + " --plan " + in_dir("bad.plan") + " -o " +
          in_dir("bad.json"));
  EXPECT_EQ(r.status, 1) << r.err;
  EXPECT_FALSE(fs::exists(in_dir("bad.json")));
  // A problem of an unknown task without a domain or a plan: what to give.
  r = run("record --problem " + in_dir("p2.json") + " -o " + in_dir("none.json"));
  EXPECT_EQ(r.status, 2);
  EXPECT_NE(r.err.find("task 'paint-and-zone' has no reference domain to solve it with: give "
                       "--domain D, or --plan P"),
            std::string::npos)
      << r.err;
  // The output is checked before any work.
  r = run("record --problem " + in_dir("p2.json") + " --plan " + in_dir("p2.plan") + " -o " +
          in_dir("p2.plan"));
  EXPECT_EQ(r.status, 2);
  EXPECT_NE(r.err.find("refusing to overwrite an input"), std::string::npos) << r.err;
  r = run("record --task " + task() + " --problem " + in_dir("p2.json") + " -o " +
          in_dir("x.json"));
  EXPECT_EQ(r.status, 2);
}

TEST_F(TaskCli, TasksListsTheShippedTaskFilesAndBadTaskFilesAreInputErrors) {
  Outcome r = run("tasks --json");
  ASSERT_EQ(r.status, 0) << r.err;
  const di::Json list = di::parse_json(r.out, "tasks")["tasks"];
  int paper = 0, files = 0;
  for (const auto& t : list) {
    paper += t["paper"].get<bool>();
    files += !t["paper"].get<bool>();
  }
  EXPECT_EQ(paper, 12);
  EXPECT_GE(files, 4);
  r = run("tasks");
  EXPECT_NE(r.out.find("wash-then-bin"), std::string::npos) << r.out;

  di::Json bad = di::parse_json(kTask, "task");
  bad["kinds"][0]["type"] = "sink";
  di::write_file_atomically(in_dir("bad.json"), bad.dump());
  r = run("generate --task " + in_dir("bad.json") + " -o " + in_dir("x.json"));
  EXPECT_EQ(r.status, 2);
  EXPECT_NE(r.err.find(in_dir("bad.json") + ": kinds[0].type: 'sink' is not a kind of item"),
            std::string::npos)
      << r.err;
  di::write_file_atomically(in_dir("broken.json"), "{\"format\": ");
  r = run("solve --task " + in_dir("broken.json") + " --json");
  EXPECT_EQ(r.status, 2) << r.err;
  r = run("generate --task juggling -o " + in_dir("x.json"));
  EXPECT_EQ(r.status, 2);
  EXPECT_NE(r.err.find("task files: "), std::string::npos) << r.err;
  EXPECT_FALSE(fs::exists(in_dir("x.json")));
}

}  // namespace
