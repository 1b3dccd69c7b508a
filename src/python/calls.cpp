#include "python/calls.h"

#include <fmt/format.h>
#include <pybind11/numpy.h>
#include <pybind11/stl.h>
#include <pybind11/stl/filesystem.h>

#include <optional>

#include "core/data_dir.h"
#include "core/error.h"
#include "core/files.h"
#include "core/json.h"
#include "core/timer.h"
#include "demo/demonstration.h"
#include "inference/domain_inference.h"
#include "inference/scores.h"
#include "inference/search.h"
#include "learning/relevance_model.h"
#include "pddl/parser.h"
#include "pddl/writer.h"
#include "planner/planner.h"
#include "python/errors.h"
#include "python/values.h"
#include "tamp/solver.h"
#include "tamp/vocabulary.h"
#include "tasks/tasks.h"
#include "world/robot.h"

namespace di::python {

namespace {

using Array = py::array_t<double>;

const tamp::Signature& signature() {
  return tamp::Vocabulary::standard().signature();
}

py::object to_python(const Json& j) {
  static const py::handle loads = py::object(py::module_::import("json").attr("loads")).release();
  return loads(j.dump(-1, ' ', false, Json::error_handler_t::replace));
}

Json from_python(const py::handle& o, const std::string& source) {
  static const py::handle dumps = py::object(py::module_::import("json").attr("dumps")).release();
  return parse_json(dumps(o).cast<std::string>(), source);
}

// scores: a dict shaped as scores@1 (the format tag may be left out), or a path to a scores@1
// file.
inference::Scores scores_argument(const py::handle& scores, const std::string& source) {
  if (is_path(scores))
    return inference::load_scores(path_text(scores), signature());
  if (!py::isinstance<py::dict>(scores))
    throw InputError(source + ": expected a dict {\"predicates\": {...}, \"actions\": {...}}");
  py::dict d = py::reinterpret_borrow<py::dict>(scores);
  if (!d.contains("format")) {
    d = py::dict(d);
    d["format"] = format_tag("scores", 1);
  }
  return inference::parse_scores(from_python(d, source), signature(), source);
}

std::string model_path(const std::optional<std::filesystem::path>& model) {
  return model ? model->string() : learning::default_model_path();
}

std::int64_t limit_or_none(const std::optional<std::int64_t>& v, const char* name) {
  if (v && *v < 0)
    throw InputError(fmt::format("{}: expected a non-negative integer or None, got {}", name, *v));
  return v.value_or(-1);
}

double seconds(double v, const char* name) {
  if (!(v > 0) || v > 1e6)
    throw InputError(
        fmt::format("{}: expected seconds, a number > 0 and at most 1000000, got {}", name, v));
  return v;
}

py::dict task_view(const tasks::TaskInfo& t) {
  py::dict d;
  d["name"] = t.name;
  d["kind"] = t.kind;
  d["min_objects"] = t.min_objects;
  d["max_objects"] = t.max_objects;
  d["paper_max_objects"] = t.paper_max_objects;
  d["limit_reason"] = t.limit_reason;
  d["description"] = t.description;
  d["paper"] = t.paper;
  d["file"] = t.file.empty() ? py::object(py::none()) : py::object(py::str(t.file));
  d["reference_domain"] =
      t.reference_domain.empty() ? py::object(py::none()) : py::object(py::str(t.reference_domain));
  return d;
}

// The paper's twelve, then the shipped task files, as `domain-infer tasks --json` lists them.
py::list tasks_list() {
  py::list out;
  for (const tasks::TaskInfo& t : tasks::task_list())
    out.append(task_view(t));
  for (const tasks::TaskInfo& t : tasks::shipped_tasks())
    out.append(task_view(t));
  return out;
}

// ---- plan -------------------------------------------------------------------------------------

struct PlanOutcome {
  std::string status;  // planner::to_string: "solved", "unsolvable", "time limit", ...
  bool solved = false;
  bool limit_hit = false;
  std::vector<std::string> plan;
  std::string plan_text;  // write_plan: the format parse_plan reads
  planner::Statistics stats;
};

std::pair<std::string, std::string> pddl_argument(const py::handle& o, const char* name) {
  if (is_path(o)) {
    const std::string path = path_text(o);
    return {read_file(path), path};
  }
  return {o.cast<std::string>(), name};
}

PlanOutcome plan(const py::handle& domain_arg, const py::handle& problem_arg,
                 const std::string& search, const std::optional<std::string>& heuristic,
                 double time_limit, std::size_t memory_limit,
                 const std::optional<std::int64_t>& max_expansions) {
  planner::Options options;
  options.search = planner::parse_search_kind(search);
  if (heuristic) {
    if (options.search != planner::SearchKind::kAstar)
      throw InputError(fmt::format(
          "heuristic={} chooses A*'s heuristic: give search='astar' too (gbfs-ff uses FF)",
          *heuristic));
    if (*heuristic != "lmcut" && *heuristic != "hmax")
      throw InputError(fmt::format("heuristic: expected 'lmcut' or 'hmax', got '{}'", *heuristic));
    options.admissible = *heuristic == "hmax" ? planner::AdmissibleHeuristic::kHmax
                                              : planner::AdmissibleHeuristic::kLmCut;
  }
  options.limits.time_s = seconds(time_limit, "time_limit");
  if (memory_limit < 1 || memory_limit > (std::size_t{1} << 20))
    throw InputError(fmt::format(
        "memory_limit: expected megabytes, an integer from 1 to 1048576, got {}", memory_limit));
  options.limits.memory_mb = memory_limit;
  options.limits.max_expansions = limit_or_none(max_expansions, "max_expansions");

  std::optional<DomainValue> given;
  std::pair<std::string, std::string> domain_text;
  if (py::isinstance<DomainValue>(domain_arg))
    given = domain_arg.cast<DomainValue>();
  else
    domain_text = pddl_argument(domain_arg, "domain.pddl");
  const auto problem_text = pddl_argument(problem_arg, "problem.pddl");
  return long_call([&] {
    const pddl::Domain domain =
        given ? given->domain : pddl::parse_domain(domain_text.first, domain_text.second);
    const pddl::Problem problem =
        pddl::parse_problem(problem_text.first, domain, problem_text.second);
    const planner::Result r = planner::solve(domain, problem, options);
    PlanOutcome out;
    out.status = planner::to_string(r.status);
    out.solved = r.solved();
    out.limit_hit = r.limit_hit();
    for (const pddl::PlanStep& step : r.plan)
      out.plan.push_back(pddl::to_string(domain, problem, step));
    out.plan_text = pddl::write_plan(domain, problem, r.plan);
    out.stats = r.stats;
    return out;
  });
}

// ---- solve ------------------------------------------------------------------------------------

// Joint waypoints of a step's moves, each row the 7 joints and the gripper's opening.
Array step_trajectory(const tamp::ExecutedStep& step) {
  std::size_t rows = 0;
  for (const motion::TrajectorySegment& s : step.trajectory.segments)
    rows += s.path.size();
  Array a({static_cast<py::ssize_t>(rows), py::ssize_t{world::kArmDof + 1}});
  auto m = a.mutable_unchecked<2>();
  py::ssize_t r = 0;
  for (const motion::TrajectorySegment& s : step.trajectory.segments) {
    for (const world::JointVector& q : s.path) {
      for (int j = 0; j < world::kArmDof; ++j)
        m(r, j) = q(j);
      m(r, world::kArmDof) = s.gripper;
      ++r;
    }
  }
  return a;
}

tamp::SolveResult solve(const py::handle& problem_arg, const py::handle& domain_arg,
                        const std::optional<std::string>& plan_text, int replans, double time_limit,
                        std::uint64_t seed, bool keep_trajectory) {
  if (replans < 0 || replans > 1000)
    throw InputError(fmt::format("replans: expected an integer from 0 to 1000, got {}", replans));
  if (plan_text && replans > 0)
    throw InputError("replans applies to planning, not to executing a given plan");
  const tamp::TampProblem problem = problem_argument(problem_arg);
  const DomainValue domain = domain_argument(domain_arg, problem.task);
  tamp::SolveOptions options;
  options.replans = replans;
  options.time_limit = seconds(time_limit, "time_limit");
  options.seed = seed;
  options.keep_trajectory = keep_trajectory;
  return long_call([&] {
    tamp::check_domain(signature(), domain.domain, domain.where());
    if (!plan_text)
      return tamp::solve(domain.domain, problem, options);
    pddl::Problem planning;
    std::string why;
    (void)tamp::build_planning_problem(tamp::Vocabulary::standard(), domain.domain, problem,
                                       problem.scene, planning, why);
    return tamp::execute(domain.domain, problem,
                         pddl::parse_plan(*plan_text, domain.domain, planning, "plan"), options);
  });
}

// ---- record -----------------------------------------------------------------------------------

demo::Demonstration record(const std::string& task, int objects, std::uint64_t seed,
                           int frames_per_action, double time_limit) {
  if (frames_per_action < 2 || frames_per_action > 1000)
    throw InputError(fmt::format("frames_per_action: expected an integer from 2 to 1000, got {}",
                                 frames_per_action));
  seconds(time_limit, "time_limit");
  return long_call([&] {
    const tamp::TampProblem problem = tasks::generate(task, objects, seed);
    // As `domain-infer record --task T` (cli/record.cpp): solved with the task's reference domain.
    const tasks::TaskInfo* info = tasks::known_task(problem.task);
    if (info == nullptr || info->reference_domain.empty())
      throw InputError(
          fmt::format("task '{}' has no reference domain to solve it with", problem.task));
    tamp::SolveOptions options;
    options.seed = seed;
    options.time_limit = time_limit;
    options.keep_trajectory = true;
    const tamp::SolveResult r = tamp::solve(tasks::oracle_domain(info->name), problem, options);
    if (!r.success) {
      const std::string why =
          fmt::format("record: the solve of {} failed: {}", problem.name, r.reason);
      if (r.limit_hit)
        throw LimitError(why);
      throw NotSolved(why);
    }
    return demo::record_demonstration(problem, r, world::Robot::panda(), frames_per_action);
  });
}

// ---- predict ----------------------------------------------------------------------------------

py::object predict(const py::object& demos, const py::object& problem,
                   const std::optional<std::filesystem::path>& model) {
  if (demos.is_none() == problem.is_none())
    throw InputError("give either demos=... or problem=...");
  std::vector<std::string> sources;
  std::vector<demo::Demonstration> demonstrations;
  std::optional<tamp::TampProblem> tamp_problem;
  if (!demos.is_none())
    demonstrations = demonstrations_argument(demos, sources);
  else
    tamp_problem = problem_argument(problem);
  const Json scores = long_call([&] {
    const learning::RelevanceModel m =
        learning::RelevanceModel::load(model_path(model), signature());
    if (tamp_problem)
      return inference::scores_to_json(signature(),
                                       m.predict(tamp::Vocabulary::standard(), *tamp_problem));
    std::vector<demo::LogicalTrajectory> trajectories;
    for (const demo::Demonstration& d : demonstrations)
      trajectories.push_back(demo::logical_trajectory(tamp::Vocabulary::standard(), d));
    return inference::scores_to_json(signature(), m.predict(trajectories));
  });
  return to_python(scores);
}

// ---- infer ------------------------------------------------------------------------------------

struct InferOutcome {
  inference::SearchResult result;
  bool solved = false;  // a finished search's domain that solves Q_v
  std::string limit;    // which limit stopped the search, when one did
  Json report;          // as `domain-infer infer --json`
};

// infer's keyword arguments: the ones of the pipeline's options (search seed, tester knobs,
// problem_time_limit as tester.solve.time_limit) are its InferenceOptions; the others are turned
// into them (method by name, the budget's None for no limit, time_limit the call's deadline).
struct InferOptions {
  std::string method = "ours";
  std::optional<std::int64_t> max_tests;
  std::optional<std::int64_t> max_queries;
  std::optional<double> time_limit;
  inference::InferenceOptions inference;
};

// Which limit stopped the search, in the terms of the argument that set it.
std::string budget_text(const inference::SearchResult& r, const InferOptions& o) {
  if (r.budget_reason == "max tests")
    return fmt::format("the test budget ran out (max_tests={})", *o.max_tests);
  if (r.budget_reason == "max motion queries")
    return fmt::format("the query budget ran out (max_queries={})", *o.max_queries);
  if (r.budget_reason == "time limit")
    return fmt::format("the time limit passed (time_limit={} s)", o.time_limit.value_or(0));
  return r.budget_reason;
}

// The validation problems: given ones, or `count` generated ones of `task`.
std::vector<tamp::TampProblem> validation_argument(const py::handle& validation,
                                                   const std::string& task,
                                                   const std::optional<int>& objects,
                                                   std::uint64_t first_seed) {
  if (!py::isinstance<py::int_>(validation)) {
    std::vector<tamp::TampProblem> problems;
    for (const py::handle p : validation)
      problems.push_back(problem_argument(p));
    if (problems.empty())
      throw InputError("validation: no problems given");
    return problems;
  }
  const int count = validation.cast<int>();
  if (count < 1 || count > 1000)
    throw InputError(fmt::format("validation: expected an integer from 1 to 1000, got {}", count));
  if (task.empty())
    throw InputError(
        "give the validation problems: task=T (or demonstrations of a task) with validation=M, "
        "or validation=[Problem, ...]");
  const tasks::TaskInfo& info = tasks::find_task(task);
  const int n = objects.value_or(tasks::default_validation_objects(info.name));
  if (n < info.min_objects || n > info.max_objects)
    throw InputError(fmt::format("validation_objects={}: task '{}' takes {} to {} objects", n,
                                 info.name, info.min_objects, info.max_objects));
  return tasks::generate_many(info.name, n, count, first_seed);
}

InferOutcome infer(const py::object& demos, const py::object& validation,
                   const std::optional<std::string>& task_arg,
                   const std::optional<int>& validation_objects, std::uint64_t validation_seed,
                   const py::object& scores_arg, const std::optional<std::filesystem::path>& model,
                   bool allow_other_task, const InferOptions& o) {
  inference::InferenceOptions options = o.inference;
  options.search.method = inference::parse_method(o.method);
  options.search.budget.max_tests = limit_or_none(o.max_tests, "max_tests");
  options.search.budget.max_motion_queries = limit_or_none(o.max_queries, "max_queries");
  const Deadline deadline = o.time_limit
                                ? Deadline::after_seconds(seconds(*o.time_limit, "time_limit"))
                                : Deadline::never();
  seconds(options.tester.solve.time_limit, "problem_time_limit");
  if (options.tester.tie_breakings < 1 || options.tester.tie_breakings > 100)
    throw InputError(fmt::format("tie_breakings: expected an integer from 1 to 100, got {}",
                                 options.tester.tie_breakings));
  if (options.tester.rebound_plans < 0 || options.tester.rebound_plans > 100)
    throw InputError(fmt::format("rebound_plans: expected an integer from 0 to 100, got {}",
                                 options.tester.rebound_plans));

  std::vector<std::string> sources;
  std::vector<demo::Demonstration> demonstrations = demonstrations_argument(demos, sources);
  if (demonstrations.empty())
    throw InputError("give the demonstrations: demos=[Demonstration or path, ...]");
  std::string task = task_arg.value_or("");
  if (task.empty() && py::isinstance<py::int_>(validation)) {
    for (const demo::Demonstration& d : demonstrations)
      if (!d.task.empty()) {
        task = d.task;
        break;
      }
  }
  std::vector<tamp::TampProblem> problems =
      validation_argument(validation, task, validation_objects, validation_seed);
  if (task.empty() && !problems.empty()) {
    task = problems.front().task;
    for (const tamp::TampProblem& p : problems)
      if (p.task != task)
        task.clear();
  }
  for (std::size_t i = 0; i < demonstrations.size(); ++i) {
    const std::string& d = demonstrations[i].task;
    if (!allow_other_task && !task.empty() && !d.empty() && d != task) {
      throw InputError(SourceLocation{sources[i], 0, 0},
                       fmt::format("task: a demonstration of '{}', but the validation problems are "
                                   "of '{}' (give allow_other_task=True if that is intended)",
                                   d, task));
    }
  }

  // Relevance scores: given (a dict, a file, or what a callable returns for the
  // demonstrations), else the shipped estimators' prediction; the blind baselines need none.
  std::optional<inference::Scores> scores;
  Json scores_source = nullptr;
  const bool predicts =
      scores_arg.is_none() && inference::method_info(options.search.method).uses_scores;
  if (!scores_arg.is_none()) {
    if (model)
      throw InputError("give either scores=... or model=..., not both");
    if (PyCallable_Check(scores_arg.ptr()) != 0) {
      scores = scores_argument(scores_arg(demos), "scores returned by the callable");
      scores_source = {{"kind", "callable"}, {"path", nullptr}};
    } else {
      scores = scores_argument(scores_arg, is_path(scores_arg) ? path_text(scores_arg) : "scores");
      scores_source = {{"kind", is_path(scores_arg) ? "file" : "dict"},
                       {"path", is_path(scores_arg) ? Json(path_text(scores_arg)) : Json(nullptr)}};
    }
  } else if (predicts) {
    scores_source = {{"kind", "model"}, {"path", model_path(model)}};
  }

  return long_call([&] {
    const tamp::Vocabulary& vocabulary = tamp::Vocabulary::standard();
    inference::ScoresProvider provider;
    if (scores)
      provider = [&](const auto&) { return *scores; };
    else if (predicts)
      provider = [&](const std::vector<demo::LogicalTrajectory>& trajectories) {
        return learning::RelevanceModel::load(model_path(model), signature()).predict(trajectories);
      };
    inference::DomainInference inference(
        vocabulary, inference::logical_trajectories(vocabulary, demonstrations),
        std::move(problems), std::move(provider), std::move(options),
        fmt::format("{}", fmt::join(sources, ", ")));
    inference::InferenceResult inferred = inference.run(deadline);
    InferOutcome out;
    out.result = std::move(inferred.search);
    out.solved = inferred.answered();
    scores = std::move(inferred.scores);
    const inference::SearchResult& r = out.result;
    if (r.budget_exhausted)
      out.limit = budget_text(r, o);
    else if (!r.solved && r.limited_tests > 0)
      out.limit = fmt::format(
          "{} of {} tests stopped on a problem's limit (problem_time_limit={} s, or the task "
          "planner's), so whether a domain set solves Q_v is unknown",
          r.limited_tests, r.tests, o.inference.tester.solve.time_limit);
    out.report = inference::to_json(signature(), r);
    out.report["scores_source"] = scores_source;
    if (scores)
      out.report["scores"] = inference::scores_to_json(signature(), *scores);
    out.report["limit"] = out.limit.empty() ? Json(nullptr) : Json(out.limit);
    out.report["domain"] = pddl::write_domain(r.domain);
    return out;
  });
}

py::object none_if_empty(const std::string& s) {
  return s.empty() ? py::object(py::none()) : py::object(py::str(s));
}

void bind_results(py::module_& m) {
  py::class_<planner::Statistics>(m, "PlannerStatistics")
      .def_readonly("facts", &planner::Statistics::facts)
      .def_readonly("operators", &planner::Statistics::operators)
      .def_readonly("expanded", &planner::Statistics::expanded)
      .def_readonly("evaluated", &planner::Statistics::evaluated)
      .def_readonly("generated", &planner::Statistics::generated)
      .def_readonly("states", &planner::Statistics::states)
      .def_readonly("grounding_s", &planner::Statistics::grounding_s)
      .def_readonly("search_s", &planner::Statistics::search_s);
  py::class_<PlanOutcome>(m, "PlanResult", "The task planner's answer (as `domain-infer plan`).")
      .def_readonly("status", &PlanOutcome::status)
      .def_readonly("solved", &PlanOutcome::solved)
      .def_readonly("limit_hit", &PlanOutcome::limit_hit)
      .def_readonly("plan", &PlanOutcome::plan)
      .def_readonly("plan_text", &PlanOutcome::plan_text)
      .def_readonly("stats", &PlanOutcome::stats)
      .def("__len__", [](const PlanOutcome& p) { return p.plan.size(); })
      .def("__repr__", [](const PlanOutcome& p) {
        return fmt::format("<PlanResult {}: {} steps>", p.status, p.plan.size());
      });
  py::class_<tamp::ExecutedStep>(m, "ExecutedStep")
      .def_readonly("action", &tamp::ExecutedStep::action)
      .def_readonly("args", &tamp::ExecutedStep::args)
      .def_readonly("before", &tamp::ExecutedStep::before)
      .def_property_readonly("trajectory", &step_trajectory,
                             "Waypoints × [7 joints (rad), gripper opening (m)] of the moves.");
  py::class_<tamp::SolveResult>(m, "SolveResult", "A TAMP solve (as `domain-infer solve`).")
      .def_readonly("solved", &tamp::SolveResult::success)
      .def_readonly("limit_hit", &tamp::SolveResult::limit_hit)
      .def_readonly("plan", &tamp::SolveResult::plan)
      .def_property_readonly(
          "reason",
          [](const tamp::SolveResult& r) { return none_if_empty(r.success ? "" : r.reason); })
      .def_readonly("steps", &tamp::SolveResult::steps, "With keep_trajectory=True.")
      .def_readonly("motion_queries", &tamp::SolveResult::motion_queries)
      .def_readonly("memoized_motion_queries", &tamp::SolveResult::memoized_motion_queries)
      .def_readonly("planner_calls", &tamp::SolveResult::planner_calls)
      .def_readonly("replans", &tamp::SolveResult::replans)
      .def_readonly("time_s", &tamp::SolveResult::time_s)
      .def_readonly("planning_s", &tamp::SolveResult::planning_s)
      .def_readonly("motion_s", &tamp::SolveResult::motion_s)
      .def_readonly("final_scene", &tamp::SolveResult::final_scene)
      .def("__repr__", [](const tamp::SolveResult& r) {
        return fmt::format("<SolveResult {}: {} steps, {} motion queries>",
                           r.success ? "solved" : "failed", r.plan.size(), r.motion_queries);
      });
  py::class_<InferOutcome>(m, "InferResult",
                           "A domain search's answer (as `domain-infer infer --json`).")
      .def_readonly("solved", &InferOutcome::solved,
                    "The search finished and its domain solves every validation problem.")
      .def_property_readonly(
          "limit", [](const InferOutcome& o) { return none_if_empty(o.limit); },
          "Which limit stopped the search (the answer is then unknown), else None.")
      .def_property_readonly("domain",
                             [](const InferOutcome& o) {
                               return DomainValue{o.result.domain, {}, false};
                             })
      .def_property_readonly(
          "pddl", [](const InferOutcome& o) { return pddl::write_domain(o.result.domain); })
      .def_property_readonly("failure",
                             [](const InferOutcome& o) { return none_if_empty(o.result.failure); })
      .def_property_readonly("tests", [](const InferOutcome& o) { return o.result.tests; })
      .def_property_readonly("motion_queries",
                             [](const InferOutcome& o) { return o.result.motion_queries; })
      .def_property_readonly("planner_calls",
                             [](const InferOutcome& o) { return o.result.planner_calls; })
      .def_property_readonly("time_s", [](const InferOutcome& o) { return o.result.time_s; })
      .def_property_readonly(
          "predicates", [](const InferOutcome& o) { return to_python(o.report["predicates"]); })
      .def_property_readonly("actions",
                             [](const InferOutcome& o) { return to_python(o.report["actions"]); })
      .def_property_readonly("trace",
                             [](const InferOutcome& o) { return to_python(o.report["trace"]); })
      .def_property_readonly("scores",
                             [](const InferOutcome& o) -> py::object {
                               if (!o.report.contains("scores"))
                                 return py::none();
                               return to_python(o.report["scores"]);
                             })
      .def(
          "to_json", [](const InferOutcome& o) { return to_python(o.report); },
          "Everything as a dict: the fields of `domain-infer infer --json` with the domain's text.")
      .def("__repr__", [](const InferOutcome& o) {
        return fmt::format("<InferResult {}: {} elements, {} tests, {} motion queries>",
                           o.solved ? "solved" : "not solved", o.result.size, o.result.tests,
                           o.result.motion_queries);
      });
}

}  // namespace

void bind_calls(py::module_& m) {
  bind_results(m);
  m.def("data_dir", &data_dir, "The shipped data directory ($DI_DATA_DIR overrides it).");
  m.def("tasks", &tasks_list, "The task families, as `domain-infer tasks --json` lists them.");
  m.def(
      "generate",
      [](const std::string& task, int objects, std::uint64_t seed) {
        return long_call([&] { return tasks::generate(task, objects, seed); });
      },
      py::arg("task"), py::arg("objects") = 3, py::arg("seed") = 0,
      "A generated problem of a task (as `domain-infer generate`).");
  m.def("record", &record, py::arg("task"), py::arg("objects") = 3, py::arg("seed") = 0,
        py::kw_only(), py::arg("frames_per_action") = 8, py::arg("time_limit") = 30.0,
        "Solves a generated problem with the oracle domain and returns the execution as a "
        "Demonstration (as `domain-infer record`).");
  m.def("plan", &plan, py::arg("domain"), py::arg("problem"), py::kw_only(),
        py::arg("search") = "gbfs-ff", py::arg("heuristic") = py::none(),
        py::arg("time_limit") = 30.0, py::arg("memory_limit") = 4096,
        py::arg("max_expansions") = py::none(),
        "Plans a PDDL problem with the in-process planner (as `domain-infer plan`). domain and "
        "problem: PDDL text, or a pathlib.Path to a file; domain may also be a Domain.");
  m.def("solve", &solve, py::arg("problem"), py::arg("domain") = "oracle", py::kw_only(),
        py::arg("plan") = py::none(), py::arg("replans") = 0, py::arg("time_limit") = 30.0,
        py::arg("seed") = 0, py::arg("keep_trajectory") = false,
        "TAMP-solves a Problem (or a tamp-problem@1 file) with a domain: 'oracle', a Domain, "
        "PDDL text or a pathlib.Path (as `domain-infer solve`); plan=PDDL plan text executes it "
        "instead of planning.");
  m.def("predict", &predict, py::kw_only(), py::arg("demos") = py::none(),
        py::arg("problem") = py::none(), py::arg("model") = py::none(),
        "Relevance scores (a scores@1 dict) from the estimators, for demonstrations or a problem "
        "(as `domain-infer predict`).");
  m.def(
      "infer",
      [](const py::object& demos, const py::object& validation,
         const std::optional<std::string>& task, const std::optional<int>& validation_objects,
         std::uint64_t validation_seed, const py::object& scores,
         const std::optional<std::filesystem::path>& model, const std::string& method,
         std::uint64_t seed, const std::optional<std::int64_t>& max_tests,
         const std::optional<std::int64_t>& max_queries, const std::optional<double>& time_limit,
         double problem_time_limit, bool memoize, int tie_breakings, int rebound_plans,
         bool allow_other_task) {
        InferOptions o;
        o.method = method;
        o.max_tests = max_tests;
        o.max_queries = max_queries;
        o.time_limit = time_limit;
        o.inference.search.seed = seed;
        o.inference.tester.solve.time_limit = problem_time_limit;
        o.inference.tester.memoize = memoize;
        o.inference.tester.tie_breakings = tie_breakings;
        o.inference.tester.rebound_plans = rebound_plans;
        return infer(demos, validation, task, validation_objects, validation_seed, scores, model,
                     allow_other_task, o);
      },
      py::arg("demos"), py::arg("validation") = 3, py::kw_only(), py::arg("task") = py::none(),
      py::arg("validation_objects") = py::none(), py::arg("validation_seed") = 1000,
      py::arg("scores") = py::none(), py::arg("model") = py::none(), py::arg("method") = "ours",
      py::arg("seed") = 0, py::arg("max_tests") = py::none(), py::arg("max_queries") = py::none(),
      py::arg("time_limit") = py::none(), py::arg("problem_time_limit") = 30.0,
      py::arg("memoize") = false, py::arg("tie_breakings") = inference::kDefaultTieBreakings,
      py::arg("rebound_plans") = inference::kDefaultReboundPlans,
      py::arg("allow_other_task") = false,
      "Infers a PDDL domain from demonstrations (as `domain-infer infer`). validation: a count "
      "of generated problems of `task` (default: the demonstrations' task) or a list of "
      "Problems; scores: None (the estimators' prediction), a scores@1 dict, a path, or a "
      "callable given `demos` that returns such a dict.");
}

}  // namespace di::python
