#include "cli/command.h"

#include <fmt/core.h>

#include <charconv>
#include <csignal>
#include <cstdio>
#include <exception>
#include <filesystem>

#include "core/files.h"
#include "core/json.h"
#include "core/timer.h"
#include "pddl/parser.h"
#include "tamp/vocabulary.h"
#include "tasks/tasks.h"

namespace di::cli {

namespace {

bool g_json_errors = false;
int g_verbosity = 0;
std::string g_command_line;

}  // namespace

void set_json_errors(bool on) {
  g_json_errors = on;
}

bool json_errors() {
  return g_json_errors;
}

void set_command_line(std::string line) {
  g_command_line = std::move(line);
}

const std::string& command_line() {
  return g_command_line;
}

void set_verbosity(int level) {
  g_verbosity = level;
}

int verbosity() {
  return g_verbosity;
}

void report_error(const ErrorReport& r) {
  const std::string located = r.where.file.empty() ? r.what : r.where.to_string() + ": " + r.what;
  fmt::print(stderr, "error: {}\n", located);
  if (!g_json_errors)
    return;
  using Ordered = nlohmann::ordered_json;
  const auto or_null = [](int v) { return v > 0 ? Ordered(v) : Ordered(nullptr); };
  const auto text_or_null = [](const std::string& s) {
    return s.empty() ? Ordered(nullptr) : Ordered(s);
  };
  const Ordered j = {{"error", r.what},
                     {"file", text_or_null(r.where.file)},
                     {"line", or_null(r.where.line)},
                     {"column", or_null(r.where.column)},
                     {"field", text_or_null(r.field)},
                     {"message", r.message.empty() ? Ordered(r.what) : Ordered(r.message)},
                     {"exit", r.exit_status}};
  // Bad UTF-8 in a file name or message must not turn the report into another exception.
  fmt::print("{}\n", j.dump(-1, ' ', false, Ordered::error_handler_t::replace));
}

void report_error(const std::string& what, const SourceLocation& where, int exit_code) {
  report_error(ErrorReport{exit_code, what, where, {}, what});
}

int report_current_exception() {
  const ErrorReport r = describe_exception(std::current_exception());
  report_error(r);
  return r.exit_status;
}

namespace {

// The first SIGINT or SIGTERM asks the command to stop (core/timer.h: every deadline expires, so
// the work stops at its next limit check and the command reports what it has); a second one ends
// the process at once, as it would have without this handler.
extern "C" void request_stop(int signal) {
  di::request_interruption(signal);
  std::signal(signal, SIG_DFL);
}

const char* signal_name(int signal) {
  return signal == SIGINT ? "SIGINT" : signal == SIGTERM ? "SIGTERM" : "a signal";
}

}  // namespace

int guarded(const std::function<int()>& body) {
  std::signal(SIGINT, request_stop);
  std::signal(SIGTERM, request_stop);
  int status = kExitSuccess;
  try {
    status = body();
  } catch (...) {
    status = report_current_exception();
  }
  const int signal = interruption_signal();
  if (signal != 0 && status != kExitLimit) {
    // The body finished its answer (or failed) while interrupted: the answer is not to be trusted.
    report_error(
        ErrorReport{kExitLimit,
                    fmt::format("interrupted by {}: the command stopped before it finished",
                                signal_name(signal)),
                    {},
                    {},
                    {}});
    return kExitLimit;
  }
  return status;
}

int guarded(const FlagSet& flags, const std::function<int()>& body) {
  return guarded([&] {
    flags.check();
    return body();
  });
}

CLI::Option* add_generator_options(CLI::App& cmd, FlagSet& flags, GeneratorFlags& generator,
                                   const std::string& seed_help) {
  (void)cmd;
  CLI::Option* task = flags.input(
      "--task", generator.task, "Task: a name (see `domain-infer tasks`) or a task file (task@1)");
  flags.count("--objects", generator.objects, 1, 1000,
              "Number of task objects (within the task's range, see `domain-infer tasks`)");
  flags.seed("--seed", generator.seed, seed_help);
  return task;
}

void add_tester_options(FlagSet& flags, int& tie_breakings, int& rebound_plans) {
  flags.count("--tie-breakings", tie_breakings, 1, 100,
              "A validation problem counts as solved only if it is under this many task-planner "
              "tie-breakings: the grounding's order, then seeded random ones");
  flags.count("--rebound-plans", rebound_plans, 0, 100,
              "Per validation problem, also execute this many plans the domain admits as well, "
              "which differ in an argument no precondition constrains");
}

void add_scores_options(CLI::App& cmd, FlagSet& flags, ScoresFlags& scores) {
  cmd.add_option("--model", scores.model,
                 "Relevance estimators whose scores the searches start from (default: "
                 "data/models/relevance.pt)");
  cmd.add_flag("--scores-from-oracle", scores.from_oracle,
               "Instead, scores made from the oracle domain: 0.85 for its elements, 0.15 for the "
               "rest, plus noise");
  flags.number("--noise", scores.noise, 0.0, 1.0, "Sigma of the oracle scores' noise");
  flags.seed("--scores-seed", scores.seed, "Seed of the oracle scores' noise");
}

experiments::NamedScoresProvider scores_provider(const ScoresFlags& scores) {
  if (scores.from_oracle) {
    if (!scores.model.empty())
      throw InputError("give either --model F or --scores-from-oracle, not both");
    return experiments::oracle_scores(scores.noise, scores.seed);
  }
  return experiments::model_scores(scores.model);
}

void ProblemFlags::check() const {
  if (!problem.empty()) {
    if (!generated.task.empty() || objects_given)
      throw InputError("give either --problem F or --task T [--objects N], not both");
  } else if (generated.task.empty()) {
    throw InputError("give the problem: --task T [--objects N] [--seed S], or --problem F");
  }
}

tamp::TampProblem ProblemFlags::load() const {
  if (!problem.empty())
    return tasks::load_problem(problem);
  return tasks::generate(generated.task, generated.objects, generated.seed);
}

tamp::SolveResult solve_or_execute(const pddl::Domain& domain, const tamp::TampProblem& problem,
                                   const std::string& plan, const tamp::SolveOptions& options) {
  if (plan.empty())
    return tamp::solve(domain, problem, options);
  pddl::Problem planning;
  std::string why;
  (void)tamp::build_planning_problem(tamp::Vocabulary::standard(), domain, problem, problem.scene,
                                     planning, why);
  return tamp::execute(domain, problem, pddl::load_plan(plan, domain, planning), options);
}

Json solve_result_json(const std::string& problem, const tamp::SolveResult& r,
                       const std::string& render) {
  return {{"solved", r.success},
          {"problem", problem},
          {"plan", r.plan},
          {"motion_queries", r.motion_queries},
          {"planner_calls", r.planner_calls},
          {"replans", r.replans},
          {"time_s", r.time_s},
          {"planning_s", r.planning_s},
          {"motion_s", r.motion_s},
          {"limit_hit", r.limit_hit},
          {"reason", r.success ? Json(nullptr) : Json(r.reason)},
          {"render", render.empty() ? Json(nullptr) : Json(render)},
          {"physics", r.simulated_s > 0
                          ? Json{{"simulated_s", r.simulated_s},
                                 {"physics_s", r.physics_s},
                                 {"failure", r.physical_failure.empty() ? Json(nullptr)
                                                                        : Json(r.physical_failure)}}
                          : Json(nullptr)}};
}

void add_refine_options(FlagSet& flags, std::string& mode, std::string& prior) {
  flags.choice("--refine", mode, {"prior", "none"},
               "Precondition refinement where Algorithm 1 alone cannot succeed: prior (leave out "
               "the precondition atoms that block Q_v, the prior's least plausible ones) or none "
               "(Algorithm 1 exactly)");
  flags.input(
      "--prior", prior,
      "Precondition prior of the refinement (default: data/models/precondition-prior.json)");
}

inference::RefineOptions refine_options(const std::string& mode, const std::string& prior,
                                        const tamp::Signature& signature) {
  inference::RefineOptions options;
  options.enabled = mode != "none";
  if (!options.enabled) {
    if (!prior.empty())
      throw InputError("--prior is used by the refinement; --refine none has none");
    return options;
  }
  options.prior =
      std::make_shared<const inference::PreconditionPrior>(inference::load_precondition_prior(
          prior.empty() ? inference::default_precondition_prior_path() : prior, signature));
  return options;
}

void add_all_commands(CLI::App& app, int& exit_code) {
  add_plan_command(app, exit_code);
  add_validate_command(app, exit_code);
  add_bench_command(app, exit_code);
  add_render_command(app, exit_code);
  add_infer_command(app, exit_code);
  add_tasks_command(app, exit_code);
  add_vocabulary_command(app, exit_code);
  add_solve_command(app, exit_code);
  add_record_command(app, exit_code);
  add_abstract_command(app, exit_code);
  add_generate_command(app, exit_code);
  add_dataset_command(app, exit_code);
  add_train_command(app, exit_code);
  add_prior_command(app, exit_code);
  add_bc_command(app, exit_code);
  add_predict_command(app, exit_code);
  add_import_track_command(app, exit_code);
  add_import_problem_command(app, exit_code);
  add_export_track_command(app, exit_code);
  add_evaluate_command(app, exit_code);
}

std::pair<int, int> parse_range(const std::string& text, const std::string& flag) {
  auto number = [&](std::string_view s) {
    int v = 0;
    const auto [end, ec] = std::from_chars(s.data(), s.data() + s.size(), v);
    if (ec != std::errc() || end != s.data() + s.size() || s.empty())
      throw InputError(fmt::format("{} takes N or MIN-MAX (e.g. 2-4), not '{}'", flag, text));
    return v;
  };
  const auto dash = text.find('-');
  if (dash == std::string::npos) {
    const int v = number(text);
    return {v, v};
  }
  return {number(std::string_view(text).substr(0, dash)),
          number(std::string_view(text).substr(dash + 1))};
}

}  // namespace di::cli
