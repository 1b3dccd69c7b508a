#include "experiments/evaluation.h"

#include <fmt/format.h>

#include <algorithm>
#include <map>
#include <mutex>
#include <set>

#include "core/error.h"
#include "experiments/bc_benchmark.h"
#include "experiments/protocol.h"
#include "inference/domain_inference.h"
#include "inference/precondition_prior.h"
#include "inference/search.h"
#include "learning/bc_policy.h"
#include "learning/policy_rollout.h"
#include "pddl/parser.h"
#include "pddl/writer.h"
#include "tamp/solver.h"
#include "tamp/vocabulary.h"
#include "tasks/tasks.h"

namespace di::experiments {

namespace {

constexpr int kDemoObjects = 3;
// The physical solve of ours' domain (EvaluationOptions::physics).
constexpr const char* kOursPhysics = "ours-physics";
constexpr std::uint64_t kDemoSeedOffset = 500;
constexpr std::uint64_t kValidationSeedOffset = 600;
// demos: the demonstration of size n, repetition k is seed + 700 + 10 n + k; its fresh problems
// start at seed + 1000 + (10 n + k) · demos_fresh.
constexpr std::uint64_t kDemosSeedOffset = 700;
constexpr std::uint64_t kDemosFreshSeedOffset = 1000;
constexpr int kMaxDemosPerSize = 10;
constexpr int kMaxDemosFresh = 10;
constexpr int kMaxDemosObjects = 29;       // keeps the demonstrations' seeds below seed + 1000
constexpr int kMaxProblemsPerCount = 500;  // keeps the test seeds below the demonstration's
const std::vector<std::string> kBcKinds = {"logical", "continuous", "hybrid"};

bool contains(const std::vector<std::string>& list, const std::string& x) {
  return std::find(list.begin(), list.end(), x) != list.end();
}

// The paper's tasks of `kind` ("" every one) that the options ask for, in the paper's order; with
// `other_tasks`, then the tasks asked for that are not the paper's (task files), which take the
// Table I protocol.
std::vector<const tasks::TaskInfo*> tasks_of(const EvaluationOptions& o, const std::string& kind,
                                             bool other_tasks = false) {
  std::vector<const tasks::TaskInfo*> out;
  std::vector<const tasks::TaskInfo*> asked;
  for (const std::string& t : o.tasks)
    asked.push_back(&tasks::find_task(t));
  const auto is_asked = [&](const tasks::TaskInfo& t) {
    return o.tasks.empty() ||
           std::any_of(asked.begin(), asked.end(),
                       [&](const tasks::TaskInfo* a) { return a->name == t.name; });
  };
  for (const tasks::TaskInfo& t : tasks::task_list())
    if ((kind.empty() || t.kind == kind) && is_asked(t))
      out.push_back(&t);
  if (other_tasks)
    for (const tasks::TaskInfo* t : asked)
      if (!t->paper && std::find(out.begin(), out.end(), t) == out.end())
        out.push_back(t);
  return out;
}

struct CellList {
  std::vector<EvaluationCell> cells;
  std::map<std::string, int> index;

  int add(EvaluationCell c) {
    const auto it = index.find(c.key);
    if (it != index.end())
      return it->second;
    const int i = static_cast<int>(cells.size());
    index.emplace(c.key, i);
    cells.push_back(std::move(c));
    return i;
  }
};

EvaluationCell search_cell(const EvaluationOptions& o, const std::string& task,
                           const std::string& method, int validation, int demonstrations,
                           std::uint64_t seed) {
  EvaluationCell c;
  c.key = fmt::format("search/{}/{}/q{}/d{}/s{}", task, method, validation, demonstrations, seed);
  c.demonstrations = demonstrations;
  c.experiment = "search";
  c.task = task;
  c.method = method;
  c.objects = kDemoObjects;
  c.validation = validation;
  c.seed = seed;
  c.demo_seed = o.seed + kDemoSeedOffset;
  return c;
}

std::uint64_t demos_run_index(int objects, int repetition) {
  return 10 * static_cast<std::uint64_t>(objects) + static_cast<std::uint64_t>(repetition);
}

// demos: the search from one demonstration of `objects` objects, repetition k.
EvaluationCell demos_search_cell(const EvaluationOptions& o, const std::string& task, int objects,
                                 int repetition) {
  EvaluationCell c = search_cell(o, task, "ours", o.validation, 1, 0);
  c.key = fmt::format("search/{}/ours/q{}/n{}/r{}", task, o.validation, objects, repetition);
  c.objects = objects;
  c.demo_seed = o.seed + kDemosSeedOffset + demos_run_index(objects, repetition);
  return c;
}

std::vector<EvaluationCell> make_cells(const EvaluationOptions& o,
                                       const std::vector<std::string>& experiments) {
  const auto wanted = [&](const char* e) { return contains(experiments, e); };
  CellList list;
  const auto basic = tasks_of(o, "basic");
  const auto composed = tasks_of(o, "composed", true);
  const auto every = tasks_of(o, "");
  // Algorithm 1's searches first: every `ours` solve waits for one.
  std::map<std::string, int> ours;  // "task/q" -> cell
  const auto ours_search = [&](const std::string& task, int q) {
    const std::string k = fmt::format("{}/{}", task, q);
    if (!ours.count(k))
      ours[k] = list.add(search_cell(o, task, "ours", q, 1, 0));
    return ours[k];
  };
  if (wanted("fig4") || wanted("scale"))
    for (const auto* t : basic)
      ours_search(t->name, o.validation);
  if (wanted("fig6"))
    for (const auto* t : basic)
      for (const int q : o.validation_sizes)
        ours_search(t->name, q);
  if (wanted("table1"))
    for (const auto* t : composed)
      ours_search(t->name, o.validation);
  if (wanted("fig5")) {
    const int d = o.fig5_demonstrations;
    for (const auto* t : every)
      list.add(search_cell(o, t->name, "ours", o.validation, d, 0));
    for (const auto* t : every) {
      list.add(search_cell(o, t->name, "contraction", o.validation, d, 0));
      list.add(search_cell(o, t->name, "hill-climbing", o.validation, d, 0));
      for (int s = 0; s < o.rib_seeds; ++s)
        list.add(search_cell(o, t->name, "rib", o.validation, d, static_cast<std::uint64_t>(s)));
    }
  }
  // demos: the sizes within each task's paper range.
  const auto demo_sizes = [&](const tasks::TaskInfo& t) {
    std::vector<int> out;
    for (int n = std::max(o.min_objects, t.min_objects);
         n <= std::min(o.max_objects, t.paper_max_objects); ++n)
      out.push_back(n);
    return out;
  };
  std::map<std::string, int> demos_searches;  // "task/n/k" -> cell
  if (wanted("demos"))
    for (const auto* t : every)
      for (const int n : demo_sizes(*t))
        for (int k = 0; k < o.demos_per_size; ++k)
          demos_searches[fmt::format("{}/{}/{}", t->name, n, k)] =
              list.add(demos_search_cell(o, t->name, n, k));
  const auto solves = [&](const std::string& experiment, const tasks::TaskInfo& t,
                          const std::string& method, int objects, int q) {
    for (int i = 0; i < o.problems_per_count; ++i) {
      EvaluationCell c;
      c.experiment = experiment;
      c.task = t.name;
      c.method = method;
      c.objects = objects;
      c.seed = o.seed + static_cast<std::uint64_t>(i);
      if (method == "ours" || method == kOursPhysics) {
        c.validation = q;
        c.depends_on = ours_search(t.name, q);
      }
      c.key = experiment == "fig6"
                  ? fmt::format("{}/{}/{}/q{}/n{}/i{}", experiment, t.name, method, q, objects, i)
                  : fmt::format("{}/{}/{}/n{}/i{}", experiment, t.name, method, objects, i);
      list.add(std::move(c));
    }
  };
  if (wanted("fig4")) {
    std::vector<std::string> methods = {"ours", "bc-logical", "bc-continuous", "bc-hybrid"};
    if (o.physics)
      methods.push_back(kOursPhysics);
    for (const auto* t : basic)
      for (const std::string& m : methods)
        for (int n = std::max(o.min_objects, t->min_objects);
             n <= std::min(o.max_objects, t->max_objects); ++n)
          solves("fig4", *t, m, n, o.validation);
  }
  if (wanted("fig6")) {
    for (const auto* t : basic)
      for (const int q : o.validation_sizes)
        for (int n = std::max(o.min_objects, t->min_objects);
             n <= std::min(o.max_objects, t->max_objects); ++n)
          solves("fig6", *t, "ours", n, q);
  }
  if (wanted("table1")) {
    for (const auto* t : composed)
      for (const char* m : {"ours", kOursPhysics})
        if (m == std::string("ours") || o.physics)
          for (int n = std::max({3, o.min_objects, t->min_objects});
               n <= std::min(o.max_objects, t->max_objects); ++n)
            solves("table1", *t, m, n, o.validation);
  }
  if (wanted("demos")) {
    for (const auto* t : every)
      for (const int n : demo_sizes(*t))
        for (int k = 0; k < o.demos_per_size; ++k) {
          std::vector<int> counts = {t->paper_max_objects};
          if (t->max_objects > t->paper_max_objects)
            counts.push_back(t->max_objects);
          for (const int objects : counts)
            for (int i = 0; i < o.demos_fresh; ++i) {
              EvaluationCell c;
              c.experiment = "demos";
              c.task = t->name;
              c.method = "ours";
              c.objects = objects;
              c.validation = o.validation;
              c.seed = o.seed + kDemosFreshSeedOffset +
                       demos_run_index(n, k) * static_cast<std::uint64_t>(o.demos_fresh) +
                       static_cast<std::uint64_t>(i);
              c.depends_on = demos_searches.at(fmt::format("{}/{}/{}", t->name, n, k));
              c.key = fmt::format("demos/{}/ours/d{}/r{}/n{}/i{}", t->name, n, k, objects, i);
              list.add(std::move(c));
            }
        }
  }
  if (wanted("scale")) {
    for (const auto* t : basic)
      for (const std::string& m : {std::string("ours"), "bc-" + o.scale_bc})
        for (const int n : o.scale_objects)
          if (n >= t->min_objects && n <= t->max_objects)
            solves("scale", *t, m, n, o.validation);
  }
  return list.cells;
}

Json base_row(const EvaluationCell& c) {
  return {{"cell", c.key},
          {"experiment", c.experiment},
          {"kind", c.is_search() ? "search" : "solve"},
          {"task", c.task},
          {"method", c.method},
          {"objects", c.objects},
          {"seed", c.seed},
          {"validation", c.validation},
          {"demonstrations", c.demonstrations},
          {"success", false},
          {"reason", ""},
          {"motion_queries", 0},
          {"posed_motion_queries", 0},
          {"planner_calls", 0},
          {"tests", 0},
          {"domain_set", ""},
          {"domain", ""},
          {"dropped_preconditions", Json::array()},
          {"time_s", 0.0}};
}

}  // namespace

const std::vector<std::string>& experiment_names() {
  static const std::vector<std::string> names = {"fig4",   "fig5",  "fig6",
                                                 "table1", "scale", "demos"};
  return names;
}

std::vector<std::string> evaluation_output_files() {
  std::vector<std::string> files = {"results.json", "results.csv", "report.html"};
  for (const std::string& e : experiment_names())
    files.push_back(e + ".svg");
  return files;
}

void EvaluationOptions::check() const {
  for (const std::string& e : experiments)
    if (!contains(experiment_names(), e))
      throw InputError(fmt::format(
          "unknown experiment '{}' (known: fig4, fig5, fig6, table1, scale, demos)", e));
  for (const std::string& t : tasks) {
    const tasks::TaskInfo& info = tasks::find_task(t);
    if (!info.paper && info.reference_domain.empty())
      throw InputError(fmt::format(
          "task '{}' has no reference domain: evaluate records its demonstration with it (give "
          "the task file a \"reference_domain\")",
          info.name));
  }
  if (problems_per_count < 1 || problems_per_count > kMaxProblemsPerCount)
    throw InputError(fmt::format("problems per count must be 1 to {}, not {}", kMaxProblemsPerCount,
                                 problems_per_count));
  if (min_objects < 1 || min_objects > max_objects)
    throw InputError(fmt::format("object range {}-{} is empty", min_objects, max_objects));
  for (const int q : validation_sizes)
    if (q < 1 || q > 50)
      throw InputError(fmt::format("validation sizes must be 1 to 50, not {}", q));
  if (validation < 1 || validation > 50)
    throw InputError(fmt::format("|Q_v| must be 1 to 50, not {}", validation));
  for (const int n : scale_objects)
    if (n < 1 || n > 1000)
      throw InputError(fmt::format("scale object counts must be 1 to 1000, not {}", n));
  if (fig5_demonstrations < 1 || fig5_demonstrations > 50)
    throw InputError(
        fmt::format("fig5's demonstrations must be 1 to 50, not {}", fig5_demonstrations));
  if (rib_seeds < 0 || rib_seeds > 100)
    throw InputError(fmt::format("RIB seeds must be 0 to 100, not {}", rib_seeds));
  if (!contains(kBcKinds, scale_bc))
    throw InputError(fmt::format(
        "unknown BC baseline '{}' for scale (known: logical, continuous, hybrid)", scale_bc));
  if (!(time_limit > 0))
    throw InputError("the time limit must be > 0");
  if (demos_per_size < 1 || demos_per_size > kMaxDemosPerSize)
    throw InputError(fmt::format("demos: seeds per size must be 1 to {}, not {}", kMaxDemosPerSize,
                                 demos_per_size));
  if (demos_fresh < 0 || demos_fresh > kMaxDemosFresh)
    throw InputError(fmt::format("demos: fresh problems per run must be 0 to {}, not {}",
                                 kMaxDemosFresh, demos_fresh));
  const bool demos = experiments.empty() || contains(experiments, "demos");
  if (demos && max_objects > kMaxDemosObjects)
    throw InputError(
        fmt::format("demos: demonstrations of at most {} objects (its seeds stay apart), not {}",
                    kMaxDemosObjects, max_objects));
}

Json EvaluationOptions::protocol_json() const {
  std::vector<std::uint64_t> validation_seeds;
  const int largest = std::max(
      validation, validation_sizes.empty()
                      ? 0
                      : *std::max_element(validation_sizes.begin(), validation_sizes.end()));
  for (int i = 0; i < largest; ++i)
    validation_seeds.push_back(seed + kValidationSeedOffset + static_cast<std::uint64_t>(i));
  Json protocol = {
      {"problems_per_count", problems_per_count},
      {"objects", {min_objects, max_objects}},
      {"scale_objects", scale_objects},
      {"validation", validation},
      {"validation_sizes", validation_sizes},
      {"rib_seeds", rib_seeds},
      {"fig5_demonstrations", fig5_demonstrations},
      {"time_limit", time_limit},
      {"seed", seed},
      {"scale_bc", "bc-" + scale_bc},
      {"model", model_path.empty() ? "shipped" : model_path},
      {"policies", policy_dir.empty() ? "shipped" : policy_dir},
      {"refine", refine ? "prior" : "none"},
      {"prior", !refine              ? ""
                : prior_path.empty() ? "shipped"
                                     : prior_path},
      {"demos_per_size", demos_per_size},
      {"demos_fresh", demos_fresh},
      {"seeds",
       {{"test_problems", {seed, seed + static_cast<std::uint64_t>(problems_per_count) - 1}},
        {"demonstrations",
         {seed + kDemoSeedOffset,
          seed + kDemoSeedOffset + static_cast<std::uint64_t>(fig5_demonstrations) - 1}},
        {"demonstration_objects", kDemoObjects},
        {"validation", validation_seeds},
        {"demos_demonstrations",
         {seed + kDemosSeedOffset + demos_run_index(min_objects, 0),
          seed + kDemosSeedOffset + demos_run_index(max_objects, demos_per_size - 1)}},
        {"demos_fresh",
         {seed + kDemosFreshSeedOffset,
          seed + kDemosFreshSeedOffset +
              demos_run_index(max_objects + 1, 0) * static_cast<std::uint64_t>(demos_fresh)}}}}};
  // The task files' definitions, which the rows of their tasks depend on.
  Json files = Json::object();
  for (const std::string& t : tasks) {
    const tasks::TaskInfo& info = tasks::find_task(t);
    if (!info.paper)
      files[info.name] = info.fingerprint;
  }
  if (!files.empty())
    protocol["task_files"] = files;
  // Only when asked: the files of kinematic runs, older than the option, resume as they did.
  if (physics)
    protocol["physics"] = true;
  return protocol;
}

Json resumed_protocol(const Json& previous, const Json& current, const std::string& file) {
  const auto without_files = [](Json p) {
    p.erase("task_files");
    return p;
  };
  if (without_files(previous) != without_files(current))
    throw InputError(fmt::format(
        "{}: made with another protocol, so its rows cannot be resumed (its protocol: {}; this "
        "run's: {})",
        file, previous.dump(), current.dump()));
  Json merged = previous;
  if (current.contains("task_files")) {
    for (const auto& [name, fingerprint] : current["task_files"].items()) {
      const Json* before = previous.contains("task_files") && previous["task_files"].contains(name)
                               ? &previous["task_files"][name]
                               : nullptr;
      if (before && *before != fingerprint)
        throw InputError(fmt::format(
            "{}: its rows of task '{}' come from another definition of the task (task file "
            "digest {}, now {}), so they cannot be resumed",
            file, name, before->dump(), fingerprint.dump()));
      merged["task_files"][name] = fingerprint;
    }
  }
  return merged;
}

struct Evaluation::Resources {
  const tamp::Vocabulary& vocabulary = tamp::Vocabulary::standard();
  tamp::TampSolver solver{tamp::Vocabulary::standard()};
  std::string model_path;
  std::string policy_dir;
  inference::RefineOptions refine;  // its prior loaded once, by the constructor
  mutable std::mutex mutex;         // guards the lazily loaded models below
  mutable std::unique_ptr<NamedScoresProvider> scores;
  mutable std::map<std::string, std::unique_ptr<learning::BcPolicy>> policies;

  inference::Scores predict(const std::string& task,
                            const std::vector<demo::Demonstration>& demos) const {
    const std::lock_guard lock(mutex);
    if (!scores)
      scores = std::make_unique<NamedScoresProvider>(model_scores(model_path));
    return scores->provide(task, demos);
  }
  const learning::BcPolicy& policy(const std::string& task, const std::string& features) const {
    const std::lock_guard lock(mutex);
    const std::string path = bc_policy_path(policy_dir, task, features);
    auto& p = policies[path];
    if (!p)
      p = std::make_unique<learning::BcPolicy>(
          learning::BcPolicy::load(path, vocabulary.signature(), task));
    return *p;
  }
};

Evaluation::Evaluation(EvaluationOptions options) : options_(std::move(options)) {
  options_.check();
  const std::vector<std::string> requested =
      options_.experiments.empty() ? experiment_names() : options_.experiments;
  cells_ = make_cells(options_, requested);
  EvaluationOptions every = options_;
  every.tasks.clear();
  all_cells_ = make_cells(every, experiment_names());
  resources_ = std::make_unique<Resources>();
  resources_->model_path = options_.model_path;
  resources_->policy_dir = options_.policy_dir;
  resources_->refine.enabled = options_.refine;
  if (options_.refine)
    resources_->refine.prior =
        std::make_shared<const inference::PreconditionPrior>(inference::load_precondition_prior(
            options_.prior_path.empty() ? inference::default_precondition_prior_path()
                                        : options_.prior_path,
            resources_->vocabulary.signature()));
}

Evaluation::~Evaluation() = default;

void Evaluation::check_resumed_row(const Json& row, const std::string& where) const {
  const std::string key = row.at("cell").get<std::string>();
  const auto cell = std::find_if(all_cells_.begin(), all_cells_.end(),
                                 [&](const EvaluationCell& c) { return c.key == key; });
  if (cell == all_cells_.end())
    throw InputError(fmt::format("{}: cell '{}' is not a cell of this protocol", where, key));
  const Json expected = base_row(*cell);
  for (const char* field : {"experiment", "kind", "task", "method", "objects", "seed", "validation",
                            "demonstrations"}) {
    if (row.at(field) != expected.at(field)) {
      throw InputError(fmt::format("{}: {} is {}, but cell '{}' has {}", where, field,
                                   row.at(field).dump(), key, expected.at(field).dump()));
    }
  }
  const std::string domain = row.at("domain").get<std::string>();
  if (!domain.empty()) {
    try {
      tamp::check_domain(resources_->vocabulary.signature(),
                         pddl::parse_domain(domain, where + ": domain"));
    } catch (const InputError& e) {
      throw InputError(fmt::format("{}: domain: {}", where, e.what()));
    }
  }
}

Json Evaluation::run(std::size_t index, const Json* dependency) const {
  const EvaluationCell& c = cells_.at(index);
  const Resources& r = *resources_;
  Json row = base_row(c);
  if (c.is_search()) {
    const tamp::Signature& signature = r.vocabulary.signature();
    std::vector<demo::Demonstration> demos;
    for (int i = 0; i < c.demonstrations; ++i)
      demos.push_back(record_oracle_demonstration(c.task, c.objects,
                                                  c.demo_seed + static_cast<std::uint64_t>(i)));
    std::vector<demo::LogicalTrajectory> trajectories =
        inference::logical_trajectories(r.vocabulary, demos);
    inference::InferenceOptions options;
    options.tester.memoize = true;  // exact; the paper's count adds the memoized queries back
    options.tester.solve.time_limit = options_.time_limit;
    options.search.method = inference::parse_method(c.method);
    options.search.seed = c.seed;
    // Failing tests of the blind baselines are cheap (most find no plan, with no motion query),
    // and hill-climbing needs several hundred of them.
    options.search.budget = {.max_tests = 5000, .max_motion_queries = -1, .time_s = 300};
    options.search.refine = r.refine;
    inference::ScoresProvider scores;  // the blind baselines need none
    if (inference::method_info(options.search.method).uses_scores)
      scores = [&](const auto&) { return r.predict(c.task, demos); };
    inference::DomainInference inference(
        r.vocabulary, std::move(trajectories),
        tasks::generate_many(c.task, tasks::default_validation_objects(c.task), c.validation,
                             options_.seed + kValidationSeedOffset),
        std::move(scores), std::move(options), c.task + " demonstrations");
    const inference::SearchResult s = inference.run().search;
    row["success"] = s.solved;
    row["reason"] = s.solved ? "" : (s.failure.empty() ? s.budget_reason : s.failure);
    row["motion_queries"] = s.motion_queries + s.memoized_motion_queries;
    row["posed_motion_queries"] = s.motion_queries;
    row["planner_calls"] = s.planner_calls;
    row["tests"] = s.tests;
    row["domain_set"] = inference::to_string(signature, s.domain_set);
    if (s.solved)
      row["domain"] = pddl::write_domain(s.domain);
    for (const inference::DroppedPrecondition& d : s.refinement.dropped)
      row["dropped_preconditions"].push_back(inference::to_string(signature, d.atom));
    row["time_s"] = s.time_s;
    return row;
  }
  const tamp::TampProblem problem = tasks::generate(c.task, c.objects, c.seed);
  tamp::SolveResult solved;
  if (c.method == "ours" || c.method == kOursPhysics) {
    if (!dependency || !(*dependency)["success"].get<bool>()) {
      row["reason"] =
          "the domain search found no domain: " +
          (dependency ? (*dependency)["reason"].get<std::string>() : std::string("not run"));
      return row;
    }
    row["domain_set"] = (*dependency)["domain_set"];
    const pddl::Domain domain = pddl::parse_domain((*dependency)["domain"].get<std::string>(),
                                                   (*dependency)["cell"].get<std::string>());
    tamp::SolveOptions so;
    so.time_limit = options_.time_limit;
    so.seed = c.seed;
    if (c.method == kOursPhysics)
      so.physics = physics::PhysicsOptions{};
    solved = r.solver.solve(domain, problem, so);
  } else {
    const learning::BcPolicy& policy = r.policy(c.task, c.method.substr(3));
    learning::RolloutOptions ro;
    ro.step_budget = learning::oracle_step_budget(r.vocabulary, problem).value_or(30 * c.objects);
    ro.time_limit = options_.time_limit;
    ro.seed = c.seed;
    const learning::RolloutResult rolled =
        learning::rollout(r.vocabulary, r.solver.robot(), problem, policy, ro);
    solved = rolled.solve;
    if (!solved.success && solved.reason.empty())
      solved.reason = learning::to_string(rolled.stop);
  }
  row["success"] = solved.success;
  row["reason"] = solved.reason;
  row["motion_queries"] = solved.motion_queries + solved.memoized_motion_queries;
  row["posed_motion_queries"] = solved.motion_queries;
  row["planner_calls"] = solved.planner_calls;
  row["time_s"] = solved.time_s;
  return row;
}

}  // namespace di::experiments
