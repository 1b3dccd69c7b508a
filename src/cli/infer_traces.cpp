#include "cli/infer_traces.h"

#include <fmt/format.h>

#include "cli/command.h"
#include "core/error.h"
#include "core/files.h"
#include "core/json.h"
#include "core/timer.h"
#include "inference/scores.h"
#include "inference/search.h"
#include "inference/symbolic_tester.h"
#include "inference/traces.h"
#include "pddl/parser.h"
#include "pddl/writer.h"

namespace di::cli {

namespace {

// The methods that need no scores (search.h's table), in its order.
std::vector<std::string> blind_methods() {
  std::vector<std::string> out;
  for (const inference::MethodInfo& m : inference::methods())
    if (!m.uses_scores)
      out.emplace_back(m.name);
  return out;
}

Json instances_json(const inference::TraceSet& traces, const inference::DomainBuilder& builder) {
  Json out = Json::object();
  for (std::size_t a = 0; a < traces.signature.actions.size(); ++a)
    out[traces.signature.actions[a].name] = builder.instance_count(static_cast<int>(a));
  return out;
}

// The learned model of every action, written or printed.
int learn_only(const TraceInferFlags& f, const inference::TraceSet& traces,
               const Stopwatch& clock) {
  const inference::DomainBuilder builder = inference::trace_builder(traces);
  const inference::BuiltDomain built = builder.build(inference::DomainSet::full(traces.signature));
  const double learning_s = clock.seconds();
  const std::string text = pddl::write_domain(built.domain);
  if (!f.output.empty())
    write_file_atomically(f.output, text);
  const inference::BuildOptions options = inference::trace_build_options(traces.domain);
  if (f.json) {
    Json out = {{"traces", traces.trajectories.size()},
                {"actions", traces.actions},
                {"learning_s", learning_s},
                {"negative_preconditions", options.negative_preconditions},
                {"equality", options.equality},
                {"instances", instances_json(traces, builder)},
                {"unbuilt_actions", built.unbuilt_actions},
                {"output", f.output.empty() ? Json(nullptr) : Json(f.output)}};
    if (f.output.empty())
      out["domain"] = text;
    fmt::print("{}\n", out.dump());
    return kExitSuccess;
  }
  // PDDL comments, so that without -o the whole output is the domain file.
  fmt::print("; learned from {} traces ({} actions) in {:.3f} s{}{}\n", traces.trajectories.size(),
             traces.actions, learning_s,
             options.negative_preconditions ? "; negative preconditions" : "",
             options.equality ? "; equality" : "");
  if (!built.unbuilt_actions.empty())
    fmt::print(";   no trace shows (left out): {}\n", fmt::join(built.unbuilt_actions, ", "));
  if (f.output.empty())
    fmt::print("{}", text);
  else
    fmt::print(";   domain written to {}\n", f.output);
  return kExitSuccess;
}

// Algorithm 1 (or a baseline) over the traces' model, Q_v executed in the reference domain.
int search(const TraceInferFlags& f, const inference::TraceSet& traces) {
  if (f.reference.empty())
    throw InputError(
        "--validation-problem needs --reference DOMAIN.pddl: the domain the symbolic tester "
        "executes the plans in");
  const pddl::Domain reference = pddl::load_domain(f.reference);
  std::vector<inference::LogicalProblem> problems;
  for (const std::string& path : f.validation_problems)
    problems.push_back(
        inference::logical_problem_of(reference, pddl::load_problem(path, reference)));
  inference::SymbolicTester tester(reference, std::move(problems));
  const inference::DomainBuilder builder = inference::trace_builder(traces);

  inference::SearchOptions options;
  options.method = inference::parse_method(f.method);
  options.seed = f.seed;
  options.budget.max_tests = f.max_tests;
  options.budget.max_motion_queries = f.max_queries;
  if (f.time_limit)
    options.budget.time_s = *f.time_limit;
  std::optional<inference::Scores> scores;
  if (!f.scores.empty())
    scores = inference::load_scores(f.scores, traces.signature);
  else if (inference::method_info(options.method).uses_scores)
    throw InputError(fmt::format(
        "the '{}' search on traces needs relevance scores: give --scores F (scores@1 over the "
        "signature's names), or --method {} (the estimators score the robot vocabulary only)",
        f.method, fmt::join(blind_methods(), "|")));
  const inference::SearchResult result =
      inference::search(builder, scores ? &*scores : nullptr, tester, options);
  const std::string text = pddl::write_domain(result.domain);
  std::string written;
  if (result.solved && !f.output.empty())
    written = f.output;
  else if (!result.solved && !f.failure_output.empty())
    written = f.failure_output;
  if (!written.empty())
    write_file_atomically(written, text);
  if (f.json) {
    Json out = inference::to_json(traces.signature, result);
    out["traces"] = traces.trajectories.size();
    out["actions"] = traces.actions;
    out["output"] = written.empty() ? Json(nullptr) : Json(written);
    if (result.solved && f.output.empty())
      out["domain"] = text;
    fmt::print("{}\n", out.dump());
  } else {
    fmt::print("; {}: {} with {} elements {}\n", inference::to_string(result.method),
               result.solved ? "solved" : "not solved", result.size,
               inference::to_string(traces.signature, result.domain_set));
    fmt::print(";   {} tests, {} executed steps, {} planner calls, {:.2f} s\n", result.tests,
               result.motion_queries, result.planner_calls, result.time_s);
    if (!result.failure.empty())
      fmt::print(";   {}\n", result.failure);
    if (!written.empty())
      fmt::print(";   domain written to {}\n", written);
    else if (result.solved)
      fmt::print("{}", text);
  }
  if (result.solved)
    return kExitSuccess;
  return result.budget_exhausted ? kExitLimit : kExitNegative;
}

}  // namespace

bool TraceInferFlags::given() const {
  return !traces.empty() || !trace_problems.empty() || !signature.empty() ||
         !validation_problems.empty() || !reference.empty();
}

void add_trace_infer_options(FlagSet& flags, TraceInferFlags& f) {
  flags.inputs("--traces", f.traces,
               "Symbolic state/action traces (AMLGym's format) instead of --demo; several");
  flags.inputs("--trace-problems", f.trace_problems,
               "The PDDL problem of each trace (its objects), in the same order");
  flags.input("--signature", f.signature,
              "With --traces: the PDDL domain whose types, constants, predicates and action "
              "parameters the model uses (its preconditions and effects are ignored)");
  flags.inputs("--validation-problem", f.validation_problems,
               "With --traces: PDDL problems Q_v for Algorithm 1 with the symbolic tester; "
               "repeatable");
  flags.input("--reference", f.reference,
              "With --validation-problem: the PDDL domain the tester executes plans in");
}

int run_infer_traces(const TraceInferFlags& f) {
  if (f.traces.empty())
    throw InputError("give the traces: --traces T ... --trace-problems P ... --signature D");
  if (f.signature.empty())
    throw InputError(
        "--traces needs --signature DOMAIN.pddl: the types, predicates and action parameters");
  if (f.validation_problems.empty() && (f.search_flags_given || !f.reference.empty()))
    throw InputError(
        "--method, --scores, --seed, --reference and the budgets need --validation-problem: "
        "without Q_v the traces' model is the answer");
  const Stopwatch clock;
  const inference::TraceSet traces =
      inference::load_traces(f.signature, f.traces, f.trace_problems);
  if (f.validation_problems.empty())
    return learn_only(f, traces, clock);
  return search(f, traces);
}

}  // namespace di::cli
