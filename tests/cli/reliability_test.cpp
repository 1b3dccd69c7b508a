// End-to-end checks of issue 22's classes (hardening, round two): outputs that never replace an
// input (see also io_plan_cli_test.cpp), one name rule, bounded work, limits that hold in every
// command, integrity of what is read back, and one JSON error shape.
#include <gtest/gtest.h>
#include <sys/stat.h>
#include <unistd.h>

#include <chrono>
#include <csignal>
#include <filesystem>
#include <string>
#include <thread>

#include "core/files.h"
#include "core/io_plan.h"
#include "core/json.h"
#include "tests/cli/cli_support.h"

namespace {

using namespace di::cli_test;
namespace fs = std::filesystem;

di::Json json_of(const Outcome& r) {
  return di::parse_json(r.out, "stdout");
}

// A copy of a generated 2-block stacking problem, as JSON, for editing.
di::Json stacking_problem(const Scratch& dir) {
  const std::string path = dir / "base.json";
  EXPECT_EQ(run("generate --task stacking --objects 2 -o " + path).status, 0);
  return di::read_json_file(path);
}

// 6. One error shape: file, line, column, field, message, for every loader.
TEST(Reliability, EveryErrorHasOneJsonShapeWithTheFieldApart) {
  const Scratch dir("r2-shape");
  di::Json problem = stacking_problem(dir);
  problem["objects"][0]["type"] = 7;
  di::write_json_file(dir / "p.json", problem);
  const Outcome r = run("solve --problem " + (dir / "p.json") + " --json");
  EXPECT_EQ(r.status, 2) << r.err;
  const di::Json e = json_of(r);
  EXPECT_EQ(e["file"], dir / "p.json");
  EXPECT_EQ(e["field"], "objects[0].type");
  EXPECT_EQ(e["message"], "expected a string, got 7");
  for (const char* key : {"error", "file", "line", "column", "field", "message", "exit"})
    EXPECT_TRUE(e.contains(key)) << key;
  // A syntax error: its line and column, no library tag.
  di::write_file_atomically(dir / "bad.json", "{\n  \"format\": \"x\",\n  \"a\": 1e999\n}\n");
  const Outcome big = run("solve --problem " + (dir / "bad.json") + " --json");
  EXPECT_EQ(big.status, 2);
  const di::Json b = json_of(big);
  EXPECT_EQ(b["line"], 3);
  EXPECT_EQ(b["message"].get<std::string>().find("json.exception"), std::string::npos) << big.out;
  // A bad URDF: our message only, none of urdfdom's own prints.
  di::write_file_atomically(dir / "empty.urdf", "");
  const Outcome urdf = run("render " + shipped("scenes/tabletop.json") + " --robot " +
                           (dir / "empty.urdf") + " -o " + (dir / "x.png"));
  EXPECT_EQ(urdf.status, 2);
  EXPECT_EQ(urdf.err.find("Error document empty"), std::string::npos) << urdf.err;
  EXPECT_NE(urdf.err.find("not a valid URDF"), std::string::npos) << urdf.err;
}

// 5. Duplicate keys are refused with their location, in every loader (they go through one parser).
TEST(Reliability, DuplicateJsonKeysAreRefusedWhereTheyAre) {
  const Scratch dir("r2-dup");
  std::string text = stacking_problem(dir).dump(1);
  // The second "name" of the problem's root object.
  text.insert(1, "\n\"name\": \"again\",");
  di::write_file_atomically(dir / "p.json", text);
  const Outcome r = run("solve --problem " + (dir / "p.json") + " --json");
  EXPECT_EQ(r.status, 2) << r.err;
  EXPECT_NE(json_of(r)["message"].get<std::string>().find("duplicate key \"name\""),
            std::string::npos)
      << r.out;
  EXPECT_GT(json_of(r)["line"].get<int>(), 1);
}

// 2. One name rule: names that would not survive PDDL, or that PDDL cannot tell apart, are refused
// by the loaders; what import-track would write is read back first.
TEST(Reliability, NamesThatPddlCannotCarryAreRefusedByEveryLoader) {
  const Scratch dir("r2-names");
  const di::Json base = stacking_problem(dir);
  for (const std::string bad : {"b;0", "?x", "-b", ":init", "b 0", "b(0", "b\t0"}) {
    di::Json p = base;
    const std::string old = p["objects"][0]["name"];
    p["objects"][0]["name"] = bad;
    for (auto& b : p["scene"]["bodies"])
      if (b["name"] == old)
        b["name"] = bad;
    di::write_json_file(dir / "p.json", p);
    const Outcome r = run("solve --problem " + (dir / "p.json") + " --json");
    EXPECT_EQ(r.status, 2) << bad << ": " << r.err;
    EXPECT_NE(r.err.find("not a PDDL name"), std::string::npos) << bad << ": " << r.err;
  }
  // "B0" beside "b0": one object to PDDL.
  di::Json p = base;
  p["scene"]["bodies"][1]["name"] = "B0";
  p["objects"][1]["name"] = "B0";
  di::write_json_file(dir / "case.json", p);
  const Outcome r = run("solve --problem " + (dir / "case.json"));
  EXPECT_EQ(r.status, 2) << r.err;
  EXPECT_NE(r.err.find("PDDL does not tell names apart by case"), std::string::npos) << r.err;
  // The same rule in demonstrations.
  di::Json demo = di::read_json_file(shipped("demos/stacking-n3-s0.json"));
  const std::string first = demo["objects"][0]["name"];
  demo["objects"][0]["name"] = "b 0";
  di::write_json_file(dir / "d.json", demo);
  const Outcome d = run("abstract " + (dir / "d.json"));
  EXPECT_EQ(d.status, 2) << d.err;
  EXPECT_NE(d.err.find("not a PDDL name"), std::string::npos) << d.err;
}

// 3. Bounded work: a size cap on every input, estimates before large allocations, and running
// out of memory reported as a memory limit (exit 3 with the JSON error), never an abort.
TEST(Reliability, LargeInputsAndAllocationsAreLimitsNotCrashes) {
  const Scratch dir("r2-bounded");
  // The size cap, lowered by the global flag.
  di::write_file_atomically(dir / "big.json", std::string(3 << 20, ' ') + "{}");
  const Outcome capped = run("--max-input-mb 2 solve --problem " + (dir / "big.json") + " --json");
  EXPECT_EQ(capped.status, 3) << capped.err;
  EXPECT_NE(json_of(capped)["message"].get<std::string>().find("--max-input-mb"), std::string::npos)
      << capped.out;
  // A problem of 20 MB under a 300 MB address space: refused before parsing. (AddressSanitizer
  // cannot start under an address-space limit: its shadow memory alone is larger.)
#ifndef __SANITIZE_ADDRESS__
  di::Json problem = stacking_problem(dir);
  problem["padding"] = std::string(20 << 20, 'x');
  di::write_json_file(dir / "huge.json", problem);
  const std::string limited = "bash -c 'ulimit -v 300000; " + std::string(DI_BINARY_DIR) +
                              "/domain-infer solve --problem " + (dir / "huge.json") +
                              " --json' > " + (dir / "out.txt") + " 2> " + (dir / "err.txt");
  const int raw = std::system(limited.c_str());
  ASSERT_TRUE(WIFEXITED(raw)) << di::read_file(dir / "err.txt");
  EXPECT_EQ(WEXITSTATUS(raw), 3) << di::read_file(dir / "err.txt");
  const di::Json e = di::parse_json(di::read_file(dir / "out.txt"), "out");
  EXPECT_NE(e["message"].get<std::string>().find("memory limit"), std::string::npos) << e.dump();
#endif
  // Flags in range whose work would not fit: refused with the figure, before the work.
  const Outcome track = run("export-track " + shipped("demos/stacking-n3-s0.json") +
                            " --pad 3600 --fps 1000 -o " + (dir / "track") + " --json");
  EXPECT_EQ(track.status, 3) << track.err;
  EXPECT_NE(json_of(track)["message"].get<std::string>().find("frames"), std::string::npos);
  EXPECT_FALSE(fs::exists(dir / "track"));
  // A URDF nested 60,000 deep: refused at once, no stack overflow.
  std::string deep = "<robot name=\"r\">";
  for (int i = 0; i < 60000; ++i)
    deep += "<a>";
  di::write_file_atomically(dir / "deep.urdf", deep);
  const Outcome urdf = run("render " + shipped("scenes/tabletop.json") + " --robot " +
                           (dir / "deep.urdf") + " -o " + (dir / "x.png"));
  EXPECT_EQ(urdf.status, 2) << urdf.err;
  EXPECT_NE(urdf.err.find("nested more than"), std::string::npos) << urdf.err;
}

TEST(Reliability, TrainingRefusesNetworksThatWouldNotFitAndDataThatWouldOverflow) {
  const Scratch dir("r2-training");
  ASSERT_EQ(run("dataset --tasks stacking --per-task 4 --objects 2 -o " + (dir / "ds.json")).status,
            0);
  const Outcome huge = run("train --dataset " + (dir / "ds.json") +
                           " --hidden 1024 --heads 32 --layers 8 -o " + (dir / "m.pt") + " --json");
  EXPECT_EQ(huge.status, 3) << huge.err;
  EXPECT_NE(json_of(huge)["message"].get<std::string>().find("memory limit"), std::string::npos)
      << huge.out;
  EXPECT_FALSE(fs::exists(dir / "m.pt"));
  // A position of 1e200 in a dataset: refused by the loader, for train and bc train alike.
  di::Json ds = di::read_json_file(dir / "ds.json");
  ds["problems"][0]["steps"][0]["objects"][0]["position"][0] = 1e200;
  di::write_json_file(dir / "bad.json", ds);
  for (const std::string& cmd : {"train --dataset " + (dir / "bad.json") + " -o " + (dir / "m.pt"),
                                 "bc train --task stacking --features continuous --dataset " +
                                     (dir / "bad.json") + " -o " + (dir / "p.pt")}) {
    const Outcome r = run(cmd + " --json");
    EXPECT_EQ(r.status, 2) << cmd << ": " << r.err;
    EXPECT_NE(json_of(r)["field"].get<std::string>().find("position[0]"), std::string::npos)
        << r.out;
  }
}

// 5. A model file damaged where it still parses is refused by its content hash.
TEST(Reliability, ADamagedModelFileIsRefusedByItsContentHash) {
  const Scratch dir("r2-hash");
  std::string bytes = di::read_file(shipped("models/relevance.pt"));
  ASSERT_GT(bytes.size(), 4096u);
  // Flip 64 bytes in the middle of the archive, inside the parameters' data.
  const std::size_t middle = bytes.size() / 2;
  for (std::size_t i = middle; i < middle + 64; ++i)
    bytes[i] = static_cast<char>(bytes[i] ^ 0x01);
  di::write_file_atomically(dir / "m.pt", bytes);
  const Outcome r = run("predict --demo " + shipped("demos/stacking-n3-s0.json") + " --model " +
                        (dir / "m.pt") + " --json");
  EXPECT_EQ(r.status, 2) << r.out << r.err;
  const std::string message = json_of(r)["message"];
  EXPECT_TRUE(message.find("content hash") != std::string::npos ||
              message.find("not a readable model file") != std::string::npos)
      << message;
}

// 4. Limits: exit 3 in every command, with the best domain only under --failure-output; a
// search stopped by its time limit does not replace -o.
TEST(Reliability, EveryLimitIsExitThree) {
  const Scratch dir("r2-limits");
  const Outcome ds = run("dataset --tasks hanoi --per-task 1 --objects 9 --time-limit 0.001 -o " +
                         (dir / "ds.json") + " --json");
  EXPECT_EQ(ds.status, 3) << ds.err;
  EXPECT_FALSE(fs::exists(dir / "ds.json"));
  // Contraction's one test (the full P ∪ A) stopped by the problems' limit: unknown, not negative.
  const Outcome contraction =
      run("infer --demo " + shipped("demos/hanoi-n3-s0.json") +
          " --task hanoi --method contraction --problem-time-limit 0.005 --json");
  EXPECT_EQ(contraction.status, 3) << contraction.out << contraction.err;
  const std::string demo = shipped("demos/stacking-n3-s0.json");
  di::write_file_atomically(dir / "out.pddl", "precious");
  const Outcome timed =
      run("infer --demo " + demo + " --task hanoi --allow-other-task " + "--time-limit 0.5 -o " +
          (dir / "out.pddl") + " --failure-output " + (dir / "best.pddl") + " --json");
  EXPECT_EQ(timed.status, 3) << timed.out << timed.err;
  EXPECT_EQ(di::read_file(dir / "out.pddl"), "precious");
}

// 4. SIGINT and SIGTERM: the command stops at its next limit check and says so (exit 3, and the
// JSON error with --json), instead of dying silently.
TEST(Reliability, AnInterruptedCommandStopsAndSaysSo) {
  const Scratch dir("r2-signal");
  const std::string cmd = std::string(DI_BINARY_DIR) + "/domain-infer infer --demo " +
                          shipped("demos/hanoi-n3-s0.json") +
                          " --task hanoi --validation-objects 12 --json > " + (dir / "out.txt") +
                          " 2> " + (dir / "err.txt");
  for (const int signal : {SIGINT, SIGTERM}) {
    const pid_t child = ::fork();
    ASSERT_GE(child, 0);
    if (child == 0) {
      ::execl("/bin/sh", "sh", "-c", ("exec " + cmd).c_str(), nullptr);
      std::_Exit(127);
    }
    // Validating on 12 discs (4,095 moves) runs far longer than this wait, on any machine; a
    // signal while the estimators still load is an interruption as well.
    std::this_thread::sleep_for(std::chrono::milliseconds(1500));
    ASSERT_EQ(::kill(child, signal), 0);
    int status = 0;
    ASSERT_EQ(::waitpid(child, &status, 0), child);
    ASSERT_TRUE(WIFEXITED(status)) << "killed by signal " << WTERMSIG(status);
    EXPECT_EQ(WEXITSTATUS(status), 3) << di::read_file(dir / "err.txt");
    const std::string out = di::read_file(dir / "out.txt");
    EXPECT_NE(out.find("interrupted"), std::string::npos) << out;
  }
}

// 5. evaluate: one writer per --out, and resumed rows checked before any work.
TEST(Reliability, EvaluateLocksItsFolderAndChecksResumedRows) {
  const Scratch dir("r2-evaluate");
  const std::string small =
      "evaluate --experiments table1 --tasks labeling --objects 3-3 --problems-per-count 1 "
      "--threads 1 --out " +
      (dir / "out");
  ASSERT_EQ(run(small).status, 0);
  di::Json results = di::read_json_file(dir / "out/results.json");
  di::Json row = results["rows"][0];
  row["cell"] = "fig4/juggling/ours/n3/i0";
  results["rows"].push_back(row);
  di::write_json_file(dir / "out/results.json", results);
  const std::string before = di::read_file(dir / "out/results.json");
  const Outcome resumed = run(small + " --resume");
  EXPECT_EQ(resumed.status, 2) << resumed.err;
  EXPECT_NE(resumed.err.find("is not a cell of this protocol"), std::string::npos) << resumed.err;
  EXPECT_EQ(di::read_file(dir / "out/results.json"), before);
  // While another process writes into the folder, a second evaluate is refused at once.
  {
    const di::FolderLock held(dir / "out", "--out");
    const Outcome second = run(small + " --resume");
    EXPECT_EQ(second.status, 2) << second.err;
    EXPECT_NE(second.err.find("another process"), std::string::npos) << second.err;
  }
  // An existing file as --out, and a folder under one: usage errors, not internal ones.
  di::write_file_atomically(dir / "file", "x");
  EXPECT_EQ(run("evaluate --out " + (dir / "file")).status, 2);
  EXPECT_EQ(run("evaluate --out " + (dir / "file") + "/sub").status, 2);
}

TEST(Reliability, RenderTakesJsonAndStandardOutputIsNamedAsSuch) {
  const Scratch dir("r2-render");
  const Outcome r =
      run("render " + shipped("scenes/tabletop.json") + " -o " + (dir / "s.png") + " --json");
  ASSERT_EQ(r.status, 0) << r.err;
  EXPECT_EQ(json_of(r)["output"], dir / "s.png");
  // -o /dev/stdout when standard output is a pipe (as run() makes it): refused with the hint.
  const Outcome pipe = run("generate --task stacking -o /dev/stdout");
  EXPECT_EQ(pipe.status, 2) << pipe.err;
  EXPECT_NE(pipe.err.find("give - instead"), std::string::npos) << pipe.err;
}

}  // namespace
