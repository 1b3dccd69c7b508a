#include "learning/dataset.h"

#include <fmt/format.h>
#include <tbb/enumerable_thread_specific.h>
#include <tbb/global_control.h>
#include <tbb/parallel_for.h>

#include <algorithm>
#include <atomic>
#include <cmath>
#include <numeric>
#include <optional>

#include "core/error.h"
#include "core/timer.h"
#include "inference/domain_set.h"
#include "inference/scores.h"
#include "tamp/problem_io.h"
#include "tamp/solver.h"
#include "tamp/vocabulary.h"
#include "tasks/tasks.h"

namespace di::learning {

namespace {

std::vector<float> labels(std::size_t count, const std::vector<int>& relevant) {
  std::vector<float> out(count, 0.0f);
  for (int i : relevant)
    out[static_cast<std::size_t>(i)] = 1.0f;
  return out;
}

// One candidate: the problem and the oracle's solve of it, or nothing when the oracle fails.
// A kept problem, or none; `limited` says the solve that failed stopped on its time limit.
std::optional<DatasetProblem> solve_candidate(const tamp::TampSolver& solver,
                                              const std::string& task, int objects,
                                              std::uint64_t seed, double time_limit,
                                              bool& limited) {
  const tamp::Vocabulary& vocabulary = solver.vocabulary();
  const tamp::Signature& signature = vocabulary.signature();
  tamp::TampProblem problem = tasks::generate(task, objects, seed);
  tamp::SolveOptions options;
  options.keep_trajectory = true;
  options.time_limit = time_limit;
  const pddl::Domain& oracle = tasks::oracle_domain(task);
  const tamp::SolveResult r = solver.solve(oracle, problem, options);
  limited = !r.success && r.limit_hit;
  if (!r.success)
    return std::nullopt;
  DatasetProblem out;
  out.name = problem.name;
  out.task = task;
  out.seed = seed;
  out.objects = problem.objects;
  out.initial = vocabulary.abstract(problem.scene, problem.objects);
  out.goal = problem.goal;
  out.final = vocabulary.abstract(r.final_scene, problem.objects);
  const inference::DomainSet relevant = inference::domain_set_of(signature, oracle);
  out.predicate_labels = labels(signature.predicates.size(), relevant.predicates());
  out.action_labels = labels(signature.actions.size(), relevant.actions());
  for (const tamp::ExecutedStep& step : r.steps) {
    DatasetStep s;
    s.action = step.action;
    s.args = step.args;
    s.state = vocabulary.abstract(step.before, problem.objects);
    s.gripper = step.before.robot.gripper;
    for (const demo::ObjectDecl& o : problem.objects)
      s.objects.push_back(object_state(step.before, o));
    out.steps.push_back(std::move(s));
  }
  return out;
}

}  // namespace

ProblemSplit split_problems(std::size_t n, double held_out, Rng& rng) {
  ProblemSplit split;
  split.order.resize(n);
  std::iota(split.order.begin(), split.order.end(), 0);
  std::shuffle(split.order.begin(), split.order.end(), rng.engine());
  split.held = std::clamp<std::size_t>(
      static_cast<std::size_t>(std::ceil(held_out * static_cast<double>(n))), 1, n - 1);
  return split;
}

ObjectState object_state(const world::Scene& scene, const demo::ObjectDecl& decl) {
  ObjectState s;
  s.name = decl.name;
  const world::Pose* pose = nullptr;
  const Eigen::Vector3d* extents = nullptr;
  const world::Properties* properties = nullptr;
  if (const int b = scene.find_body(decl.name); b >= 0) {
    const world::Body& body = scene.bodies[static_cast<std::size_t>(b)];
    pose = &body.pose;
    extents = &body.extents;
    properties = &body.properties;
  } else if (const int f = scene.find_fixture(decl.name); f >= 0) {
    const world::Fixture& fixture = scene.fixtures[static_cast<std::size_t>(f)];
    s.fixture = true;
    pose = &fixture.pose;
    extents = &fixture.extents;
    properties = &fixture.properties;
  } else {
    throw InputError(fmt::format("dataset: object '{}' is not in the scene", decl.name));
  }
  const Eigen::Vector3d p = pose->translation();
  const Eigen::Quaterniond q(pose->linear());
  s.position = {p.x(), p.y(), p.z()};
  s.orientation = {q.w(), q.x(), q.y(), q.z()};
  s.size = {extents->x(), extents->y(), extents->z()};
  for (const auto& [name, value] : *properties)
    s.properties.emplace(name, value);
  return s;
}

Dataset generate_dataset(const tamp::Vocabulary& vocabulary, const DatasetOptions& options,
                         const std::function<void(int, int)>& progress, DatasetStats* stats) {
  DatasetStats local;
  DatasetStats& report = stats != nullptr ? *stats : local;
  report = {};
  if (options.per_task < 1)
    throw InputError("dataset: --per-task must be at least 1");
  if (options.min_objects > options.max_objects)
    throw InputError(fmt::format("dataset: object range {}-{} is empty", options.min_objects,
                                 options.max_objects));
  std::vector<std::string> task_names = options.tasks;
  if (task_names.empty()) {
    for (const tasks::TaskInfo& t : tasks::task_list())
      if (t.kind == "basic")
        task_names.push_back(t.name);
  }
  for (const std::string& name : task_names) {
    const tasks::TaskInfo& info = tasks::find_task(name);
    if (info.kind != "basic")
      throw InputError(
          fmt::format("dataset: '{}' is a {} task; the training set holds basic "
                      "tasks only (the composed ones are for testing)",
                      name, info.kind));
    if (options.min_objects < info.min_objects || options.max_objects > info.paper_max_objects)
      throw InputError(fmt::format("dataset: task '{}' takes {} to {} objects, not {}-{}", name,
                                   info.min_objects, info.paper_max_objects, options.min_objects,
                                   options.max_objects));
    (void)tasks::oracle_domain(name);  // parsed here, before the threads
  }

  std::optional<tbb::global_control> threads;
  if (options.threads > 0)
    threads.emplace(tbb::global_control::max_allowed_parallelism,
                    static_cast<std::size_t>(options.threads));
  tbb::enumerable_thread_specific<tamp::TampSolver> solvers(
      [&vocabulary] { return tamp::TampSolver(vocabulary); });
  const int range = options.max_objects - options.min_objects + 1;
  const int total = static_cast<int>(task_names.size()) * options.per_task;

  Dataset dataset;
  dataset.options = options;
  dataset.options.tasks = task_names;
  std::vector<std::vector<DatasetProblem>> kept(task_names.size());
  std::vector<int> next(task_names.size(), 0);     // next candidate index per task
  std::vector<int> limited(task_names.size(), 0);  // candidates that stopped on the time limit
  std::atomic<int> done{0};
  // Rounds: every task still short of per_task tries as many new candidates as it lacks, all in
  // parallel; candidates are kept in candidate order, so the result is independent of scheduling.
  while (true) {
    struct Job {
      std::size_t task;
      int candidate;
    };
    std::vector<Job> jobs;
    for (std::size_t t = 0; t < task_names.size(); ++t) {
      const int missing = options.per_task - static_cast<int>(kept[t].size());
      for (int k = 0; k < missing; ++k)
        jobs.push_back({t, next[t]++});
    }
    if (jobs.empty())
      break;
    if (interruption_signal() != 0)
      throw LimitError(fmt::format("dataset: interrupted (signal {})", interruption_signal()));
    for (std::size_t t = 0; t < task_names.size(); ++t) {
      if (next[t] <= 20 * options.per_task + 20)
        continue;
      const std::string what =
          fmt::format("dataset: the oracle of '{}' solved only {} of {} problems", task_names[t],
                      kept[t].size(), next[t]);
      // Failures that a limit decided are a limit hit, not an answer about the task.
      if (limited[t] > 0)
        throw LimitError(fmt::format("{}: {} stopped on the time limit ({} s per solve)", what,
                                     limited[t], options.time_limit));
      throw InputError(what);
    }
    std::vector<std::optional<DatasetProblem>> results(jobs.size());
    std::vector<char> stopped(jobs.size(), 0);
    std::vector<double> seconds(jobs.size(), 0.0);
    tbb::parallel_for(std::size_t{0}, jobs.size(), [&](std::size_t j) {
      const Job& job = jobs[j];
      const int objects = options.min_objects + job.candidate % range;
      bool limit = false;
      const Stopwatch clock;
      results[j] = solve_candidate(solvers.local(), task_names[job.task], objects,
                                   options.seed + static_cast<std::uint64_t>(job.candidate),
                                   options.time_limit, limit);
      seconds[j] = clock.seconds();
      stopped[j] = limit ? 1 : 0;
      done.fetch_add(results[j] ? 1 : 0);
    });
    for (std::size_t j = 0; j < jobs.size(); ++j) {
      if (results[j])
        kept[jobs[j].task].push_back(std::move(*results[j]));
      limited[jobs[j].task] += stopped[j];
      report.limited_solves += stopped[j];
      report.longest_solve_s = std::max(report.longest_solve_s, seconds[j]);
    }
    if (progress)
      progress(std::min(done.load(), total), total);
  }
  for (auto& problems : kept)
    for (DatasetProblem& p : problems)
      dataset.problems.push_back(std::move(p));
  return dataset;
}

Dataset dataset_from_json(const Json& json, const tamp::Signature& signature,
                          const std::string& source) {
  Dataset d = parse_dataset(json, signature, source);
  for (std::size_t i = 0; i < d.problems.size(); ++i) {
    try {
      (void)tasks::find_task(d.problems[i].task);
    } catch (const InputError& e) {
      throw InputError(SourceLocation{source, 0, 0}, fmt::format("problems[{}].task", i), e.what());
    }
  }
  return d;
}

Dataset load_dataset(const std::string& path, const tamp::Signature& signature) {
  return dataset_from_json(read_json_file(path), signature, path);
}

void save_dataset(const Dataset& dataset, const tamp::Signature& signature,
                  const std::string& path) {
  write_json_file(path, dataset_to_json(dataset, signature), -1);
}

}  // namespace di::learning
