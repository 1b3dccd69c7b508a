// An evaluation session in process: the folder it writes, --resume, a stop and what it keeps, the
// default threads under MPI and the progress line. tests/cli/evaluate_cli_test.cpp runs the same
// through the command, with mpirun and the report in a browser.
#include "experiments/evaluation_session.h"

#include <gtest/gtest.h>
#include <stdlib.h>

#include <algorithm>
#include <atomic>
#include <filesystem>
#include <thread>

#include "core/error.h"
#include "core/files.h"
#include "experiments/results_file.h"

namespace di::experiments {
namespace {

namespace fs = std::filesystem;

// Fig. 4 on one task at two objects, one problem: a few cells (the search, then its solves).
EvaluationOptions tiny_evaluation() {
  EvaluationOptions o;
  o.experiments = {"fig4"};
  o.tasks = {"painting"};
  o.min_objects = 2;
  o.max_objects = 2;
  o.problems_per_count = 1;
  return o;
}

fs::path fresh_folder(const std::string& name) {
  const fs::path dir = fs::temp_directory_path() / ("di-session-" + name);
  fs::remove_all(dir);
  return dir;
}

TEST(EvaluationSession, WritesEveryFileAndResumesWithoutRunningACellAgain) {
  const Evaluation evaluation(tiny_evaluation());
  SessionOptions options;
  options.out = fresh_folder("resume");
  options.threads = 1;
  options.command = "test";
  std::size_t last_finished = 0, last_total = 0;
  options.on_progress = [&](const SessionProgress& p) {
    last_finished = p.finished;
    last_total = p.total;
  };
  const SessionResult first = run_evaluation_session(evaluation, options, nullptr);
  ASSERT_TRUE(first.completed);
  EXPECT_EQ(first.cells, evaluation.cells().size());
  EXPECT_EQ(first.cells_run, first.cells);
  EXPECT_EQ(first.cells_resumed, 0u);
  EXPECT_EQ(first.rows, first.cells);
  EXPECT_EQ(last_finished, first.cells);
  EXPECT_EQ(last_total, first.cells);
  for (const std::string& file : first.files)
    EXPECT_TRUE(fs::is_regular_file(options.out / file)) << file;
  EXPECT_NE(std::find(first.files.begin(), first.files.end(), "report.html"), first.files.end());
  const std::string results = (options.out / "results.json").string();
  const ResultsFile made = read_results(results);
  ASSERT_EQ(made.rows.size(), first.cells);
  ASSERT_EQ(made.runs.size(), 1u);
  EXPECT_EQ(made.runs[0]["cells_run"], first.cells);
  EXPECT_EQ(made.runs[0]["command"], "test");
  // The rows are in the cells' order.
  for (std::size_t c = 0; c < made.rows.size(); ++c)
    EXPECT_EQ(made.rows[c]["cell"], evaluation.cells()[c].key);

  // Without resume the file is not touched.
  const std::string text = read_file(results);
  try {
    run_evaluation_session(evaluation, options, nullptr);
    ADD_FAILURE() << "a second session without resume ran";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("--resume"), std::string::npos) << e.what();
  }
  EXPECT_EQ(read_file(results), text);

  options.resume = true;
  const SessionResult second = run_evaluation_session(evaluation, options, nullptr);
  EXPECT_TRUE(second.completed);
  EXPECT_EQ(second.cells_run, 0u);
  EXPECT_EQ(second.cells_resumed, first.cells);
  const ResultsFile resumed = read_results(results);
  EXPECT_EQ(resumed.rows, made.rows);
  ASSERT_EQ(resumed.runs.size(), 2u);
  EXPECT_EQ(resumed.runs[1]["cells_resumed"], first.cells);
  fs::remove_all(options.out);
}

TEST(EvaluationSession, AStopKeepsTheRowsSoFarAndResumeRunsTheRest) {
  const Evaluation evaluation(tiny_evaluation());
  SessionOptions options;
  options.out = fresh_folder("stop");
  options.threads = 1;
  options.stop_requested = [] { return true; };
  const SessionResult stopped = run_evaluation_session(evaluation, options, nullptr);
  EXPECT_FALSE(stopped.completed);
  EXPECT_LT(stopped.rows, stopped.cells);
  const ResultsFile kept = read_results((options.out / "results.json").string());
  EXPECT_EQ(kept.rows.size(), stopped.rows);
  ASSERT_EQ(kept.runs.size(), 1u);
  EXPECT_EQ(kept.runs[0]["interrupted"], true);

  options.stop_requested = nullptr;
  options.resume = true;
  const SessionResult rest = run_evaluation_session(evaluation, options, nullptr);
  EXPECT_TRUE(rest.completed);
  EXPECT_EQ(rest.cells_resumed, stopped.rows);
  EXPECT_EQ(rest.cells_run + rest.cells_resumed, rest.cells);
  EXPECT_EQ(rest.rows, rest.cells);
  fs::remove_all(options.out);
}

TEST(EvaluationSession, ThreadsDefaultToTheCoresSharedAmongTheRanksOfThisMachine) {
  const int cores = std::max(1, static_cast<int>(std::thread::hardware_concurrency()));
  ::unsetenv("OMPI_COMM_WORLD_LOCAL_SIZE");
  EXPECT_EQ(default_evaluation_threads(), cores);
  ::setenv("OMPI_COMM_WORLD_LOCAL_SIZE", "2", 1);
  EXPECT_EQ(default_evaluation_threads(), std::max(1, cores / 2));
  ::setenv("OMPI_COMM_WORLD_LOCAL_SIZE", "1000", 1);
  EXPECT_EQ(default_evaluation_threads(), 1);
  ::unsetenv("OMPI_COMM_WORLD_LOCAL_SIZE");
}

TEST(EvaluationSession, TheProgressLineCountsCellsAndEstimatesTheRest) {
  SessionProgress p;
  p.finished = 3;
  p.total = 10;
  p.cells_per_s = 0.5;
  EXPECT_EQ(p.line(), "evaluate: 3/10 cells (30 %), 0.50 cells/s, ETA ?");
  p.eta_s = 14;
  EXPECT_EQ(p.line(), "evaluate: 3/10 cells (30 %), 0.50 cells/s, ETA 14 s");
  p.eta_s = 725;
  EXPECT_EQ(p.line(), "evaluate: 3/10 cells (30 %), 0.50 cells/s, ETA 12 min 5 s");
}

}  // namespace
}  // namespace di::experiments
