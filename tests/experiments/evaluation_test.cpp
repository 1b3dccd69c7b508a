// The evaluation's pieces in process: its cells, the cell runner (local and over an in-process
// channel that stands in for MPI), results@1 files, CSV, figures and the report.
#include "experiments/evaluation.h"

#include <fmt/format.h>
#include <gtest/gtest.h>
#include <rapidcheck/gtest.h>

#include <atomic>
#include <chrono>
#include <deque>
#include <filesystem>
#include <map>
#include <mutex>
#include <set>
#include <thread>

#include "core/error.h"
#include "core/files.h"
#include "experiments/cell_runner.h"
#include "experiments/evaluation_report.h"
#include "experiments/plot.h"
#include "tasks/tasks.h"
#include "tests/support/csv.h"
#include "tests/support/json_mutations.h"

namespace di::experiments {
namespace {

EvaluationOptions small_options() {
  EvaluationOptions o;
  o.tasks = {"stacking", "cook-and-plate"};
  o.min_objects = 3;
  o.max_objects = 4;
  o.problems_per_count = 2;
  o.validation_sizes = {1, 2};
  o.rib_seeds = 2;
  return o;
}

TEST(EvaluationCells, KeysAreUniqueAndEveryOursSolveWaitsForAnEarlierSearchOfItsTask) {
  const Evaluation e(small_options());
  std::set<std::string> keys;
  std::set<std::string> experiments;
  for (std::size_t c = 0; c < e.cells().size(); ++c) {
    const EvaluationCell& cell = e.cells()[c];
    EXPECT_TRUE(keys.insert(cell.key).second) << cell.key;
    experiments.insert(cell.experiment);
    if (cell.method == "ours" && !cell.is_search()) {
      ASSERT_GE(cell.depends_on, 0) << cell.key;
      ASSERT_LT(static_cast<std::size_t>(cell.depends_on), c) << cell.key;
      const EvaluationCell& search = e.cells()[static_cast<std::size_t>(cell.depends_on)];
      EXPECT_TRUE(search.is_search());
      EXPECT_EQ(search.task, cell.task);
      EXPECT_EQ(search.validation, cell.validation);
      EXPECT_EQ(search.demonstrations, 1);
    } else {
      EXPECT_EQ(cell.depends_on, -1) << cell.key;
    }
  }
  EXPECT_TRUE(experiments.count("search"));
  EXPECT_TRUE(experiments.count("fig4"));
  EXPECT_TRUE(experiments.count("fig6"));
  EXPECT_TRUE(experiments.count("table1"));
  // Every cell of a run is one of all_cells(), the order rows are written in.
  std::set<std::string> all;
  for (const EvaluationCell& c : e.all_cells())
    all.insert(c.key);
  for (const std::string& k : keys)
    EXPECT_TRUE(all.count(k)) << k;
}

TEST(EvaluationCells, CoverTheProtocolOfEachExperiment) {
  const Evaluation e(small_options());
  int fig4 = 0, fig6 = 0, table1 = 0, fig5 = 0;
  for (const EvaluationCell& c : e.cells()) {
    if (c.experiment == "fig4") {
      EXPECT_EQ(c.task, "stacking");  // basic tasks only
      ++fig4;
    }
    fig6 += c.experiment == "fig6";
    if (c.experiment == "table1") {
      EXPECT_EQ(c.task, "cook-and-plate");  // composed tasks only
      ++table1;
    }
    if (c.is_search() && c.demonstrations == 3)
      ++fig5;
  }
  EXPECT_EQ(fig4, 4 * 2 * 2);            // 4 methods x 2 counts x 2 problems
  EXPECT_EQ(fig6, 2 * 2 * 2);            // 2 sizes of Q_v x 2 counts x 2 problems
  EXPECT_EQ(table1, 2 * 2);              // 2 counts x 2 problems
  EXPECT_EQ(fig5, 2 * (1 + 1 + 1 + 2));  // ours, contraction, hill-climbing, 2 RIB seeds
}

// demos: one search per task, demonstration size (within the task's paper range) and seed, each
// with fresh problems at the paper's largest size and at the task's own; the demonstrations'
// seeds are distinct.
TEST(EvaluationCells, DemosSearchEverySizeAndSeedAndSolveAtNineAndAtTheLargestSize) {
  EvaluationOptions o = small_options();
  o.experiments = {"demos"};
  o.demos_per_size = 3;
  o.demos_fresh = 2;
  const Evaluation e(o);
  std::map<std::string, int> searches, solves;
  std::set<std::pair<std::string, std::uint64_t>> demo_seeds;
  for (const EvaluationCell& c : e.cells()) {
    if (c.is_search()) {
      ++searches[c.task];
      EXPECT_EQ(c.method, "ours");
      EXPECT_EQ(c.demonstrations, 1);
      EXPECT_GE(c.objects, 3);
      EXPECT_LE(c.objects, 4);
      EXPECT_TRUE(demo_seeds.insert({c.task, c.demo_seed}).second) << c.key;
      continue;
    }
    ++solves[c.task];
    EXPECT_EQ(c.experiment, "demos");
    const tasks::TaskInfo& info = tasks::find_task(c.task);
    EXPECT_TRUE(c.objects == info.paper_max_objects || c.objects == info.max_objects) << c.key;
    const EvaluationCell& search = e.cells().at(static_cast<std::size_t>(c.depends_on));
    EXPECT_TRUE(search.is_search());
    EXPECT_EQ(search.task, c.task);
  }
  EXPECT_EQ(searches["stacking"], 2 * 3);  // sizes 3 and 4, three seeds each
  EXPECT_EQ(searches["cook-and-plate"], 2 * 3);
  EXPECT_EQ(solves["stacking"], 2 * 3 * 2 * 2);  // two sizes of fresh problems, two each
  o.demos_per_size = 11;
  EXPECT_THROW(Evaluation{o}, InputError);
}

TEST(EvaluationCells, TestSeedsAreDisjointFromTheDemonstrationsAndValidationProblems) {
  EvaluationOptions o = small_options();
  o.problems_per_count = 500;  // the largest allowed
  const Evaluation e(o);
  const Json seeds = o.protocol_json()["seeds"];
  const std::uint64_t last_test = seeds["test_problems"][1];
  EXPECT_LT(last_test, seeds["demonstrations"][0].get<std::uint64_t>());
  EXPECT_LT(seeds["demonstrations"][1].get<std::uint64_t>(),
            seeds["validation"][0].get<std::uint64_t>());
  EXPECT_LT(seeds["validation"].back().get<std::uint64_t>(),
            seeds["demos_demonstrations"][0].get<std::uint64_t>());
  EXPECT_LT(seeds["demos_demonstrations"][1].get<std::uint64_t>(),
            seeds["demos_fresh"][0].get<std::uint64_t>());
  for (const EvaluationCell& c : e.cells()) {
    if (c.is_search() && c.demo_seed != seeds["demonstrations"][0].get<std::uint64_t>()) {
      // a search of demos
      EXPECT_GE(c.demo_seed, seeds["demos_demonstrations"][0].get<std::uint64_t>());
      EXPECT_LE(c.demo_seed, seeds["demos_demonstrations"][1].get<std::uint64_t>());
    } else if (c.experiment == "demos") {
      EXPECT_GE(c.seed, seeds["demos_fresh"][0].get<std::uint64_t>()) << c.key;
      EXPECT_LE(c.seed, seeds["demos_fresh"][1].get<std::uint64_t>()) << c.key;
    } else if (!c.is_search()) {
      EXPECT_GE(c.seed, o.seed);
      EXPECT_LE(c.seed, last_test);
    }
  }
  o.problems_per_count = 501;
  EXPECT_THROW(Evaluation{o}, InputError);
}

TEST(EvaluationCells, ScaleStaysWithinEachTasksGenerator) {
  EvaluationOptions o;
  o.experiments = {"scale"};
  o.scale_objects = {5, 9, 10, 12, 15, 20, 40};
  const Evaluation e(o);
  ASSERT_FALSE(e.cells().empty());
  for (const EvaluationCell& c : e.cells()) {
    if (c.is_search())
      continue;
    const tasks::TaskInfo& info = tasks::find_task(c.task);
    EXPECT_LE(c.objects, info.max_objects) << c.key;
    EXPECT_TRUE(c.method == "ours" || c.method == "bc-logical") << c.key;
  }
}

TEST(EvaluationCells, BadOptionsAreRefusedByName) {
  EvaluationOptions o;
  o.experiments = {"fig7"};
  try {
    Evaluation e(o);
    FAIL();
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("fig7"), std::string::npos);
  }
  o = EvaluationOptions{};
  o.tasks = {"juggling"};
  EXPECT_THROW(Evaluation{o}, InputError);
  o = EvaluationOptions{};
  o.scale_bc = "telepathic";
  EXPECT_THROW(Evaluation{o}, InputError);
  o = EvaluationOptions{};
  o.min_objects = 5;
  o.max_objects = 4;
  EXPECT_THROW(Evaluation{o}, InputError);
}

TEST(EvaluationRun, ABcSolveIsTheSameRowTwiceAndHasEveryColumn) {
  EvaluationOptions o = small_options();
  o.experiments = {"fig4"};
  const Evaluation e(o);
  std::size_t bc = e.cells().size();
  for (std::size_t c = 0; c < e.cells().size(); ++c)
    if (e.cells()[c].method == "bc-logical") {
      bc = c;
      break;
    }
  ASSERT_LT(bc, e.cells().size());
  const Json a = e.run(bc, nullptr), b = e.run(bc, nullptr);
  for (const std::string& column : result_columns())
    EXPECT_TRUE(a.contains(column)) << column;
  EXPECT_EQ(comparable_row(a), comparable_row(b));
  EXPECT_EQ(a["cell"], e.cells()[bc].key);
  EXPECT_EQ(a["kind"], "solve");
}

TEST(EvaluationRun, AnOursSolveWithoutADomainFailsWithTheSearchsReason) {
  EvaluationOptions o = small_options();
  o.experiments = {"fig4"};
  const Evaluation e(o);
  for (std::size_t c = 0; c < e.cells().size(); ++c) {
    const EvaluationCell& cell = e.cells()[c];
    if (cell.method != "ours" || cell.is_search())
      continue;
    Json failed = e.run(static_cast<std::size_t>(cell.depends_on), nullptr);
    failed["success"] = false;
    failed["reason"] = "max tests";
    const Json row = e.run(c, &failed);
    EXPECT_FALSE(row["success"].get<bool>());
    EXPECT_NE(row["reason"].get<std::string>().find("max tests"), std::string::npos);
    EXPECT_EQ(row["motion_queries"], 0);
    return;
  }
  FAIL() << "no ours solve";
}

TEST(EvaluationCells, PhysicsSolvesOursProblemsOfFig4AndTable1AgainWithTheSameDomain) {
  EvaluationOptions o = small_options();
  o.experiments = {"fig4", "table1", "fig6"};
  const Evaluation kinematic(o);
  for (const EvaluationCell& c : kinematic.cells())
    EXPECT_NE(c.method, "ours-physics") << c.key;
  EXPECT_FALSE(o.protocol_json().contains("physics"));  // older results files resume as before
  o.physics = true;
  const Evaluation physical(o);
  EXPECT_EQ(physical.options().protocol_json()["physics"], true);
  std::map<std::string, const EvaluationCell*> ours;  // experiment/task/n/i -> the kinematic solve
  for (const EvaluationCell& c : physical.cells())
    if (c.method == "ours" && !c.is_search())
      ours[fmt::format("{}/{}/{}/{}", c.experiment, c.task, c.objects, c.seed)] = &c;
  int twins = 0;
  for (const EvaluationCell& c : physical.cells()) {
    if (c.method != "ours-physics")
      continue;
    ++twins;
    EXPECT_TRUE(c.experiment == "fig4" || c.experiment == "table1") << c.key;
    const auto it = ours.find(fmt::format("{}/{}/{}/{}", c.experiment, c.task, c.objects, c.seed));
    ASSERT_NE(it, ours.end()) << c.key;
    EXPECT_EQ(c.depends_on, it->second->depends_on) << c.key;  // the same search's domain
  }
  // fig4's stacking and table1's cook-and-plate at 3 and 4 objects, two problems each.
  EXPECT_EQ(twins, 8);
  EXPECT_EQ(physical.cells().size(), kinematic.cells().size() + 8);
}

TEST(EvaluationRun, APhysicsSolveWithTheOracleDomainSucceeds) {
  EvaluationOptions o = small_options();
  o.experiments = {"fig4"};
  o.tasks = {"stacking"};
  o.physics = true;
  const Evaluation e(o);
  for (std::size_t c = 0; c < e.cells().size(); ++c) {
    const EvaluationCell& cell = e.cells()[c];
    if (cell.method != "ours-physics")
      continue;
    // The search's row stands in for Algorithm 1's: the oracle domain, which it finds.
    Json search = {{"cell", "search"},
                   {"success", true},
                   {"reason", ""},
                   {"domain_set", "oracle"},
                   {"domain", read_file(DI_SOURCE_DIR "/data/domains/stacking.pddl")}};
    const Json row = e.run(c, &search);
    EXPECT_TRUE(row["success"].get<bool>()) << row.dump();
    EXPECT_EQ(row["method"], "ours-physics");
    EXPECT_GT(row["motion_queries"].get<int>(), 0);
    return;
  }
  FAIL() << "no ours-physics solve";
}

// The MPI job's stand-in: ranks as threads of this process, exchanging messages through queues.
class LoopbackHub {
 public:
  explicit LoopbackHub(int size) : inboxes_(static_cast<std::size_t>(size)) {}
  void push(int to, Channel::Message m) {
    const std::lock_guard lock(mutex_);
    inboxes_[static_cast<std::size_t>(to)].push_back(std::move(m));
  }
  std::optional<Channel::Message> pop(int rank) {
    const std::lock_guard lock(mutex_);
    auto& inbox = inboxes_[static_cast<std::size_t>(rank)];
    if (inbox.empty())
      return std::nullopt;
    Channel::Message m = std::move(inbox.front());
    inbox.pop_front();
    return m;
  }
  int size() const { return static_cast<int>(inboxes_.size()); }

 private:
  std::mutex mutex_;
  std::vector<std::deque<Channel::Message>> inboxes_;
};

class LoopbackChannel : public Channel {
 public:
  LoopbackChannel(LoopbackHub& hub, int rank) : hub_(hub), rank_(rank) {}
  int rank() const override { return rank_; }
  int size() const override { return hub_.size(); }
  void send(int to, int tag, const std::string& payload) override {
    hub_.push(to, {rank_, tag, payload});
  }
  std::optional<Message> poll() override { return hub_.pop(rank_); }

 private:
  LoopbackHub& hub_;
  int rank_;
};

// 40 cells; cell c ≥ 5 depends on cell c % 5. A row records its cell, a value of the cell alone
// and its dependency's value; a cell that gets the wrong dependency records that.
constexpr std::size_t kCells = 40;
std::vector<int> dependencies() {
  std::vector<int> d(kCells, -1);
  for (std::size_t c = 5; c < kCells; ++c)
    d[c] = static_cast<int>(c % 5);
  return d;
}

Json fake_row(std::size_t c, const Json* dependency) {
  std::this_thread::sleep_for(std::chrono::microseconds(200 * ((c * 7) % 5)));
  Json row = {{"cell", c}, {"value", c * c + 1}, {"dependency", nullptr}};
  if (dependency)
    row["dependency"] = (*dependency)["value"];
  return row;
}

std::map<std::size_t, Json> run_local(int threads, const std::map<std::size_t, Json>& done = {},
                                      std::atomic<int>* calls = nullptr) {
  std::map<std::size_t, Json> rows = done;
  CellRunnerOptions o;
  o.threads = threads;
  o.on_row = [&](std::size_t c, const Json& row) {
    EXPECT_FALSE(rows.count(c)) << "cell " << c << " given twice";
    rows[c] = row;
  };
  EXPECT_TRUE(run_cells(
      dependencies(), done,
      [&](std::size_t c, const Json* d) {
        if (calls)
          ++*calls;
        return fake_row(c, d);
      },
      nullptr, o));
  return rows;
}

std::map<std::size_t, Json> run_distributed(int ranks, int threads) {
  LoopbackHub hub(ranks);
  std::vector<std::thread> others;
  for (int r = 1; r < ranks; ++r)
    others.emplace_back([&hub, r, threads] {
      LoopbackChannel channel(hub, r);
      CellRunnerOptions o;
      o.threads = threads;
      run_cells(dependencies(), {}, fake_row, &channel, o);
    });
  LoopbackChannel channel(hub, 0);
  std::map<std::size_t, Json> rows;
  CellRunnerOptions o;
  o.threads = threads;
  o.on_row = [&](std::size_t c, const Json& row) { rows[c] = row; };
  EXPECT_TRUE(run_cells(dependencies(), {}, fake_row, &channel, o));
  for (std::thread& t : others)
    t.join();
  return rows;
}

TEST(CellRunner, RowsAreTheSameForAnyNumberOfThreadsAndRanks) {
  const std::map<std::size_t, Json> one = run_local(1);
  ASSERT_EQ(one.size(), kCells);
  for (std::size_t c = 5; c < kCells; ++c)
    EXPECT_EQ(one.at(c)["dependency"], (c % 5) * (c % 5) + 1) << c;
  EXPECT_EQ(run_local(2), one);
  EXPECT_EQ(run_local(4), one);
  EXPECT_EQ(run_distributed(2, 1), one);
  EXPECT_EQ(run_distributed(3, 2), one);
}

TEST(CellRunner, CellsAlreadyDoneAreNotRunAgainAndStillFeedTheirDependents) {
  std::map<std::size_t, Json> done;
  for (std::size_t c = 0; c < 10; ++c)
    done[c] = fake_row(c, c >= 5 ? &done.at(c % 5) : nullptr);
  std::atomic<int> calls = 0;
  const auto rows = run_local(2, done, &calls);
  EXPECT_EQ(calls.load(), static_cast<int>(kCells) - 10);
  EXPECT_EQ(rows, run_local(1));
}

TEST(CellRunner, AStopReturnsFalseWithTheRowsSoFar) {
  std::size_t seen = 0;
  CellRunnerOptions o;
  o.threads = 2;
  o.on_row = [&](std::size_t, const Json&) { ++seen; };
  o.stop_requested = [&] { return seen >= 5; };
  EXPECT_FALSE(run_cells(dependencies(), {}, fake_row, nullptr, o));
  EXPECT_GE(seen, 5u);
  EXPECT_LT(seen, kCells);
}

TEST(CellRunner, ACellsExceptionReachesTheCaller) {
  CellRunnerOptions o;
  o.threads = 2;
  const auto failing = [](std::size_t c, const Json* d) {
    if (c == 7)
      throw InputError("cell seven is broken");
    return fake_row(c, d);
  };
  EXPECT_THROW(run_cells(dependencies(), {}, failing, nullptr, o), InputError);
  // From another rank: rank 0 throws with the message, the rank that failed rethrows its own.
  LoopbackHub hub(2);
  std::atomic<bool> remote_threw = false;
  std::thread other([&] {
    LoopbackChannel channel(hub, 1);
    CellRunnerOptions r;
    r.threads = 1;
    try {
      run_cells(dependencies(), {}, failing, &channel, r);
    } catch (const InputError&) {
      remote_threw = true;
    }
  });
  LoopbackChannel channel(hub, 0);
  CellRunnerOptions r0;
  r0.threads = 1;
  try {
    run_cells(dependencies(), {}, failing, &channel, r0);
    ADD_FAILURE() << "no exception";
  } catch (const std::exception& e) {
    EXPECT_NE(std::string(e.what()).find("cell seven is broken"), std::string::npos);
  }
  other.join();
  (void)remote_threw.load();  // either rank may have drawn cell 7: both report it
}

Json sample_row(const std::string& cell, const std::string& experiment, const std::string& task,
                const std::string& method, int objects, bool success) {
  return {
      {"cell", cell},
      {"experiment", experiment},
      {"kind", experiment == "search" ? "search" : "solve"},
      {"task", task},
      {"method", method},
      {"objects", objects},
      {"seed", 30000},
      {"validation", 3},
      {"demonstrations", experiment == "search" ? 3 : 0},
      {"success", success},
      {"reason", success ? "" : "step 2 (stack b1, b0) failed: \"no IK\"\nthen stopped"},
      {"motion_queries", 12},
      {"posed_motion_queries", 7},
      {"planner_calls", 2},
      {"tests", 0},
      {"domain_set", "{on, holding | pick, stack}"},
      {"domain", experiment == "search" ? "(define (domain d)\n  (:requirements :strips))" : ""},
      {"dropped_preconditions",
       experiment == "search" ? Json::array({"stack (on-table ?x2)", "unstack (on-table ?x2)"})
                              : Json::array()},
      {"time_s", 0.25}};
}

TEST(ResultsFiles, CsvHasTheRowsOfTheJsonFieldForField) {
  std::vector<Json> rows = {sample_row("a", "fig4", "stacking", "ours", 3, true),
                            sample_row("b, with comma", "fig4", "stacking", "bc-logical", 4, false),
                            sample_row("s", "search", "stacking", "rib", 3, true)};
  const auto csv = test_support::parse_csv(rows_to_csv(rows));
  ASSERT_EQ(csv.size(), rows.size() + 1);
  EXPECT_EQ(csv[0], result_columns());
  for (std::size_t r = 0; r < rows.size(); ++r)
    for (std::size_t k = 0; k < result_columns().size(); ++k) {
      const Json& v = rows[r][result_columns()[k]];
      // Numbers and lists as JSON.
      const std::string expected = v.is_string()    ? v.get<std::string>()
                                   : v.is_boolean() ? (v.get<bool>() ? "true" : "false")
                                                    : v.dump();
      EXPECT_EQ(csv[r + 1][k], expected) << result_columns()[k];
    }
  // A row of a file written before the column existed has it empty.
  Json old = rows[0];
  old.erase("dropped_preconditions");
  const auto old_csv = test_support::parse_csv(rows_to_csv({old}));
  const auto column = static_cast<std::size_t>(
      std::find(result_columns().begin(), result_columns().end(), "dropped_preconditions") -
      result_columns().begin());
  EXPECT_EQ(old_csv.at(1).at(column), "");
}

TEST(ResultsFiles, RoundTripAndCorruptFilesAreRefusedByName) {
  const std::string path = (std::filesystem::temp_directory_path() /
                            ("di-results-" + std::to_string(::getpid()) + ".json"))
                               .string();
  ResultsFile file;
  file.protocol = {{"seed", 1}};
  file.rows = {sample_row("a", "fig4", "stacking", "ours", 3, true)};
  file.runs = {{{"wall_s", 2.0}}};
  write_json_file(path, results_json(file));
  const ResultsFile back = read_results(path);
  EXPECT_EQ(back.rows, file.rows);
  EXPECT_EQ(back.protocol, file.protocol);
  EXPECT_EQ(back.runs, file.runs);

  const auto refused = [&](const std::string& text, const std::string& fragment) {
    write_file_atomically(path, text);
    try {
      (void)read_results(path);
      ADD_FAILURE() << "accepted: " << text;
    } catch (const InputError& e) {
      const std::string what = e.what();
      EXPECT_NE(what.find(path), std::string::npos) << what;
      EXPECT_NE(what.find(fragment), std::string::npos) << what;
    }
  };
  refused("{\"format\": \"domain-infer/results@1\", \"rows\": [", "");
  refused("{\"format\": \"domain-infer/scene@1\", \"protocol\": {}, \"rows\": []}", "format");
  Json bad = results_json(file);
  bad["rows"][0].erase("success");
  refused(bad.dump(), "success");
  bad = results_json(file);
  bad["rows"][0]["method"] = "guessing";
  refused(bad.dump(), "guessing");
  bad = results_json(file);
  bad["rows"].push_back(bad["rows"][0]);
  refused(bad.dump(), "twice");
  std::filesystem::remove(path);
}

TEST(ResultsFiles, EveryMutationOfAFileLoadsOrIsAnInputError) {
  ResultsFile file;
  file.protocol = {{"seed", 1}};
  file.rows = {sample_row("a", "fig4", "stacking", "ours", 3, true),
               sample_row("s", "search", "stacking", "rib", 3, false)};
  file.runs = {{{"wall_s", 2.0}}};
  const int refused = di::testing::expect_only_input_errors(
      results_json(file),
      [](const Json& v, const std::string& s) { return results_from_json(v, s); });
  EXPECT_GT(refused, 200);
}

TEST(EvaluationFigures, EachExperimentWithRowsHasAFigureAndTheReportShowsThemAll) {
  std::vector<Json> rows;
  for (int n = 3; n <= 4; ++n) {
    for (const char* m : {"ours", "bc-logical", "bc-continuous", "bc-hybrid", "ours-physics"})
      rows.push_back(sample_row(fmt::format("fig4/{}/{}", m, n), "fig4", "stacking", m, n, true));
    rows.push_back(
        sample_row(fmt::format("t/{}", n), "table1", "cook-and-plate", "ours", 8, n == 3));
    rows.push_back(
        sample_row(fmt::format("tp/{}", n), "table1", "cook-and-plate", "ours-physics", 8, false));
    rows.push_back(
        sample_row(fmt::format("scale/{}", n), "scale", "stacking", "ours", 10 + n, true));
    Json f6 = sample_row(fmt::format("fig6/{}", n), "fig6", "stacking", "ours", 3, true);
    f6["validation"] = n - 2;
    rows.push_back(f6);
  }
  for (const char* m : {"ours", "contraction", "hill-climbing", "rib"})
    rows.push_back(sample_row(fmt::format("s/{}", m), "search", "stacking", m, 3, true));
  const std::vector<EvaluationFigure> figures = evaluation_figures(rows);
  std::vector<std::string> names;
  for (const EvaluationFigure& f : figures) {
    names.push_back(f.experiment);
    EXPECT_EQ(f.svg.rfind("<?xml", 0), 0u) << f.file;
    EXPECT_NE(f.svg.find("</svg>"), std::string::npos) << f.file;
    EXPECT_GT(f.svg.size(), 2000u) << f.file;  // drawn, not an empty page
  }
  EXPECT_EQ(names, (std::vector<std::string>{"fig4", "fig5", "fig6", "table1", "scale"}));

  ResultsFile file;
  file.protocol = {{"rib_seeds", 1}};
  file.rows = rows;
  const std::string html = evaluation_report_html(file, figures, {"0.1", "here", "gcc", "cmd"});
  std::size_t images = 0;
  for (std::size_t at = html.find("<img"); at != std::string::npos; at = html.find("<img", at + 1))
    ++images;
  EXPECT_EQ(images, figures.size());
  // Table I's cook-and-plate at 8 objects: ours 50 % (1 of 2), the paper 40 %.
  EXPECT_NE(html.find("cook-and-plate at 8 objects: 50 % against the paper's 40 % (+10 points)"),
            std::string::npos);
  EXPECT_NE(html.find("data-figures-loaded"), std::string::npos);
  // The physical rows beside the kinematic ones: fig4's line and Table I's row of ours-physics.
  EXPECT_NE(html.find("<td>stacking</td><td>ours-physics</td><td>100</td>"), std::string::npos);
  EXPECT_NE(html.find("<td></td><td>ours-physics</td><td>0</td>"), std::string::npos);
}

// The demos experiment's section: per task, the domains found from one demonstration of each
// size, how many were refined, the fresh problems at 9 and at the task's largest size, and the
// refined runs' queries over the unrefined ones'; and the domains found per demonstration size.
TEST(EvaluationReport, TheDemosSectionTabulatesEachTaskAndEachDemonstrationSize) {
  std::vector<Json> rows;
  const auto search = [&](int n, int k, bool found, bool refined, int queries) {
    Json r = sample_row(fmt::format("search/stacking/ours/q3/n{}/r{}", n, k), "search", "stacking",
                        "ours", n, found);
    if (!refined)
      r["dropped_preconditions"] = Json::array();
    r["motion_queries"] = queries;
    rows.push_back(std::move(r));
  };
  search(2, 0, true, true, 30);
  search(3, 0, true, false, 20);
  search(3, 1, false, false, 50);
  const auto solve = [&](int n, int k, int objects, int i, bool solved) {
    rows.push_back(sample_row(fmt::format("demos/stacking/ours/d{}/r{}/n{}/i{}", n, k, objects, i),
                              "demos", "stacking", "ours", objects, solved));
  };
  solve(2, 0, 9, 0, true);
  solve(3, 0, 9, 0, true);
  solve(2, 0, 17, 0, true);
  solve(3, 0, 17, 0, false);
  ResultsFile file;
  file.protocol = {{"demos_per_size", 2}, {"refine", "prior"}};
  file.rows = rows;
  const std::string html =
      evaluation_report_html(file, evaluation_figures(rows), {"0.1", "here", "gcc", "cmd"});
  const std::size_t at = html.find("<h2>Demos — one demonstration of every size</h2>");
  ASSERT_NE(at, std::string::npos);
  const std::string section = html.substr(at, html.find("<h2>", at + 4) - at);
  EXPECT_NE(section.find("2 seeds per size"), std::string::npos) << section;
  EXPECT_NE(section.find("refine = prior"), std::string::npos) << section;
  // stacking: 2 of 3 found, 1 refined, 2/2 at 9, 1/2 at 17, (30 + 20 + 50) / 3 queries, 30 / 20.
  for (const char* cell :
       {"<td>2/3</td>", "<td>1</td>", "<td>2/2 (100 %)</td>", "<td>1/2 (50 %) at 17</td>",
        "<td>1/2 (50 %)</td>", "<td>33</td>", "<td>1.50</td>"})
    EXPECT_NE(section.find(cell), std::string::npos) << cell << "\n" << section;
  // Per demonstration size: 1/1 at 2 objects, 1/2 at 3.
  EXPECT_NE(section.find("<td>1/1</td><td>1/2</td>"), std::string::npos) << section;
}

RC_GTEST_PROP(WilsonInterval, HoldsTheObservedRateWithinZeroAndOne, ()) {
  const int n = *rc::gen::inRange(1, 2000);
  const int k = *rc::gen::inRange(0, n + 1);
  const auto [lo, hi] = wilson_interval(k, n);
  const double p = static_cast<double>(k) / n;
  RC_ASSERT(0.0 <= lo);
  RC_ASSERT(lo <= p + 1e-12);
  RC_ASSERT(p <= hi + 1e-12);
  RC_ASSERT(hi <= 1.0);
  RC_ASSERT(hi - lo > 0.0);
}

}  // namespace
}  // namespace di::experiments
