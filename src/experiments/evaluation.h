// The paper's evaluation (Section V-D and VI) behind `domain-infer evaluate` (issue 14), as a list
// of cells: each cell is one domain search or one test problem solved by one method, identified by
// what it is (never by when it runs) and seeded by that identity alone, so that its row is the same
// whichever thread or process runs it, and a run can be resumed cell by cell.
//
// Experiments:
//   fig4   each basic task × object count (2–9) × problem: ours (the domain Algorithm 1 inferred
//          from one demonstration, then a strict TAMP solve) and BC-logical, -continuous, -hybrid.
//   fig5   the domain search of each of the twelve tasks by ours, Contraction, blind hill-climbing
//          and RIB (over `rib_seeds` seeds); motion-planner queries counted with memoized ones (the
//          paper's count) and posed only.
//   fig6   success on fresh problems of the domain Algorithm 1 finds with |Q_v| = 1 … 5.
//   table1 the composed tasks at 3–9 objects, ours from one demonstration each.
//   With `physics`, fig4 and table1 also solve each of ours' test problems in the physical world
//   (method "ours-physics": the same domain, the same problem, every step run in MuJoCo and the
//   goal read off the settled scene; tamp/physical_check.h), beside the kinematic solve.
//   scale  ours and the best BC baseline at 10, 12, 15 and 20 objects (within each task's range).
//   demos  (issue 23) one demonstration of every size of `min_objects`–`max_objects` (within each
//          task's paper range), `demos_per_size` seeds each, on every task: the domain found, then
//          `demos_fresh` fresh problems at the paper's largest size and at the task's own largest.
//
// Every `ours` search runs Algorithm 1 with the precondition refinement unless `refine` is off
// (inference/refinement.h); its search row lists the atoms it dropped ("dropped_preconditions").
//
// Cells of two kinds: a "search" cell (experiment "search") runs one domain search; a "solve"
// cell solves one test problem, and an `ours` solve depends on the search whose domain it uses.
// Seeds, all disjoint from the training (< 100), validation (1000+), bench (5000+, 7000+) and
// estimator-bench (1000000+) seeds of the rest of domain-infer when `seed` is its default:
//   test problem i of every count: seed + i (i < problems_per_count ≤ 500);
//   the demonstration of every search: seed + 500 (3 objects, recorded by the oracle); fig5's
//   further ones seed + 501, seed + 502;
//   Q_v: seeds seed + 600, seed + 601, … (infer's default size, 3 objects);
//   demos: the demonstration of size n and repetition k seed + 700 + 10 n + k (k < 10, n < 30),
//   its fresh problems seed + 1000 + (10 n + k) · demos_fresh + i (i < demos_fresh ≤ 10).
#pragma once

#include <cstdint>
#include <memory>
#include <string>
#include <vector>

#include "core/json.h"
#include "experiments/results_file.h"

namespace di::experiments {

// In the report's order.
const std::vector<std::string>& experiment_names();  // fig4, fig5, fig6, table1, scale, demos
// Every file evaluate may write into its --out folder: results.json, results.csv, report.html and
// one <experiment>.svg per experiment.
std::vector<std::string> evaluation_output_files();

struct EvaluationOptions {
  std::vector<std::string> experiments;  // empty: all of experiment_names()
  // Empty: each experiment's own tasks; else only these (task references, tasks.h: tasks that are
  // not the paper's, task files, take the Table I protocol).
  std::vector<std::string> tasks;
  int problems_per_count = 10;  // 1–500
  int min_objects = 2;          // fig4 and fig6 (table1 from 3 at least)
  int max_objects = 9;
  std::vector<int> scale_objects{10, 12, 15, 20};
  std::vector<int> validation_sizes{1, 2, 3, 4, 5};  // fig6
  int validation = 3;                                // |Q_v| of fig4, fig5, table1 and scale
  // Demonstrations of fig5's searches (the others infer from one). From one demonstration the
  // full P ∪ A of several tasks keeps a coincidental precondition and solves nothing, so
  // Contraction and RIB, which start from it or reach it, could not be compared at all.
  int fig5_demonstrations = 3;
  int rib_seeds = 5;
  double time_limit = 30;  // per test problem (and per validation problem of a search)
  std::uint64_t seed = 30000;
  std::string scale_bc = "logical";  // the BC baseline of `scale`
  int demos_per_size = 5;            // demos: seeds per demonstration size, 1–10
  int demos_fresh = 2;               // demos: fresh problems per run and size, 0–10
  bool refine = true;                // the precondition refinement of `ours`
  bool physics = false;              // fig4 and table1: ours' problems solved physically too
  std::string model_path;            // empty: the shipped relevance estimators
  std::string policy_dir;            // empty: data/models/bc
  std::string prior_path;            // empty: the shipped precondition prior

  // Throws InputError for an unknown experiment, task or BC kind, or a value out of range.
  void check() const;
  // What a resumed run must share with the run that made the file (not the experiments: a
  // resumed run may add some).
  Json protocol_json() const;
};

// The protocol a resumed run goes on with: `previous` (read from `file`), which must be
// `current`'s, except that a resumed run may add task files (protocol "task_files": name ->
// digest of the definition); a task file defined differently from the run that made the rows is
// refused. Throws InputError saying which.
Json resumed_protocol(const Json& previous, const Json& current, const std::string& file);

struct EvaluationCell {
  std::string key;         // unique: "fig4/stacking/ours/n5/i3", "search/stacking/rib/q3/d3/s2"
  std::string experiment;  // "search" for a search cell
  std::string task;
  std::string method;
  int objects = 0;              // of the test problem; of the demonstration for a search
  int validation = 0;           // |Q_v| of the search (of the domain, for an `ours` solve)
  int demonstrations = 0;       // a search's (seeds demo_seed, demo_seed + 1, …)
  std::uint64_t demo_seed = 0;  // a search's first demonstration seed
  std::uint64_t seed = 0;       // the problem's generator seed; the method's seed for a search
  int depends_on = -1;          // the search cell whose domain an `ours` solve uses
  bool is_search() const { return experiment == "search"; }
};

class Evaluation {
 public:
  explicit Evaluation(EvaluationOptions options);  // checks them
  ~Evaluation();
  Evaluation(const Evaluation&) = delete;
  Evaluation& operator=(const Evaluation&) = delete;

  const EvaluationOptions& options() const { return options_; }
  // Every cell of the requested experiments, in a fixed order: searches first (Algorithm 1's,
  // which the solves wait for, then the baselines'), then the solves by experiment.
  const std::vector<EvaluationCell>& cells() const { return cells_; }
  // Every cell of all five experiments with these options: the order rows are written in.
  const std::vector<EvaluationCell>& all_cells() const { return all_cells_; }

  // Runs one cell and returns its results@1 row. `dependency` is the row of cells()[c].depends_on
  // (null when it has none). Thread-safe; the row depends on the cell alone, but for time_s.
  Json run(std::size_t c, const Json* dependency) const;

  // A row of a results file being resumed, checked before any work: its cell is one of
  // all_cells(), the row's identity (experiment, kind, task, method, objects, seed, validation,
  // demonstrations) is that cell's, and a search row's domain, which solves will use, is PDDL of
  // the vocabulary. Throws InputError naming `where` ("results.json: rows[12]") otherwise.
  void check_resumed_row(const Json& row, const std::string& where) const;

 private:
  struct Resources;
  EvaluationOptions options_;
  std::vector<EvaluationCell> cells_;
  std::vector<EvaluationCell> all_cells_;
  std::unique_ptr<Resources> resources_;
};

}  // namespace di::experiments
