#include "experiments/bc_benchmark.h"

#include <fmt/format.h>
#include <tbb/global_control.h>
#include <tbb/parallel_for.h>

#include <algorithm>
#include <memory>
#include <optional>

#include "core/data_dir.h"
#include "core/error.h"
#include "learning/bc_policy.h"
#include "tamp/vocabulary.h"
#include "tasks/tasks.h"

namespace di::experiments {

std::string bc_policy_path(const std::string& dir, const std::string& task,
                           const std::string& features) {
  return fmt::format("{}/{}-{}.pt", dir.empty() ? data_path("models/bc") : dir, task, features);
}

namespace {

struct Cell {
  std::size_t policy = 0;  // into the loaded policies
  int objects = 0;
  int index = 0;  // problem index within the count
};

struct CellResult {
  bool solved = false;
  std::int64_t motion_queries = 0;
  double time_s = 0;
};

}  // namespace

std::vector<BcBenchmarkRow> run_bc_benchmark(const BcBenchmarkOptions& options) {
  const tamp::Vocabulary& vocabulary = tamp::Vocabulary::standard();
  std::vector<std::string> task_names = options.tasks;
  if (task_names.empty()) {
    for (const auto& t : tasks::task_list())
      if (t.kind == "basic")
        task_names.push_back(t.name);
  }
  std::vector<std::string> kinds = options.features;
  if (kinds.empty())
    kinds = {"logical", "continuous", "hybrid"};

  struct Loaded {
    std::string task, features;
    int min_objects = 0, max_objects = 0;
    std::unique_ptr<learning::BcPolicy> policy;
  };
  std::vector<Loaded> policies;
  for (const std::string& task : task_names) {
    const tasks::TaskInfo& info = tasks::find_task(task);
    for (const std::string& kind : kinds) {
      learning::parse_policy_features(kind);
      Loaded l{task, kind, std::max(options.min_objects, info.min_objects),
               std::min(options.max_objects, info.paper_max_objects), nullptr};
      l.policy = std::make_unique<learning::BcPolicy>(learning::BcPolicy::load(
          bc_policy_path(options.policy_dir, task, kind), vocabulary.signature(), task));
      policies.push_back(std::move(l));
    }
  }

  std::vector<Cell> cells;
  for (std::size_t p = 0; p < policies.size(); ++p)
    for (int n = policies[p].min_objects; n <= policies[p].max_objects; ++n)
      for (int i = 0; i < options.problems; ++i)
        cells.push_back({p, n, i});
  std::vector<CellResult> results(cells.size());
  std::optional<tbb::global_control> threads;
  if (options.threads > 0)
    threads.emplace(tbb::global_control::max_allowed_parallelism,
                    static_cast<std::size_t>(options.threads));
  const world::Robot robot = world::Robot::panda();
  // Each cell is seeded by its own identity (task, count, index), never by scheduling order.
  tbb::parallel_for(std::size_t{0}, cells.size(), [&](std::size_t c) {
    const Cell& cell = cells[c];
    const Loaded& l = policies[cell.policy];
    const std::uint64_t seed = options.seed + static_cast<std::uint64_t>(cell.index);
    const tamp::TampProblem problem = tasks::generate(l.task, cell.objects, seed);
    learning::RolloutOptions ro;
    ro.tries_per_step = options.tries_per_step;
    ro.step_budget = learning::oracle_step_budget(vocabulary, problem).value_or(30 * cell.objects);
    ro.time_limit = options.time_limit;
    ro.seed = seed;
    const learning::RolloutResult r = learning::rollout(vocabulary, robot, problem, *l.policy, ro);
    results[c] = {r.solve.success, r.solve.motion_queries, r.solve.time_s};
  });

  std::vector<BcBenchmarkRow> rows;
  for (std::size_t c = 0; c < cells.size(); ++c) {
    const Cell& cell = cells[c];
    const Loaded& l = policies[cell.policy];
    if (rows.empty() || rows.back().task != l.task || rows.back().features != l.features ||
        rows.back().objects != cell.objects)
      rows.push_back({l.task, l.features, cell.objects, 0, 0, 0, 0});
    BcBenchmarkRow& row = rows.back();
    ++row.problems;
    row.solved += results[c].solved;
    row.motion_queries += results[c].motion_queries;
    row.time_s += results[c].time_s;
  }
  return rows;
}

Json to_json(const std::vector<BcBenchmarkRow>& rows) {
  Json out = Json::array();
  for (const auto& r : rows)
    out.push_back({{"task", r.task},
                   {"features", r.features},
                   {"objects", r.objects},
                   {"problems", r.problems},
                   {"solved", r.solved},
                   {"motion_queries", r.motion_queries},
                   {"time_s", r.time_s}});
  return {{"rows", out}};
}

}  // namespace di::experiments
