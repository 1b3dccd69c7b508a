#include "inference/traces.h"

#include <algorithm>

#include <fmt/format.h>

#include "core/error.h"
#include "inference/domain_set.h"
#include "inference/symbolic_tester.h"
#include "pddl/parser.h"

namespace di::inference {

namespace {

bool declares(const pddl::Domain& domain, std::string_view requirement) {
  return std::find(domain.requirements.begin(), domain.requirements.end(), requirement) !=
         domain.requirements.end();
}

}  // namespace

BuildOptions trace_build_options(const pddl::Domain& domain) {
  BuildOptions options;
  options.domain_name = domain.name;
  options.observed_deletes = true;
  options.negative_preconditions = declares(domain, ":negative-preconditions");
  options.equality = declares(domain, ":equality");
  return options;
}

TraceSet load_traces(const std::string& signature_file, std::span<const std::string> trace_files,
                     std::span<const std::string> problem_files) {
  if (trace_files.size() != problem_files.size()) {
    throw InputError(
        fmt::format("{} traces but {} problems: give one problem per trace, in the "
                    "same order",
                    trace_files.size(), problem_files.size()));
  }
  TraceSet out;
  pddl::DomainSource source;
  out.domain = pddl::load_domain(signature_file, &source);
  out.signature = signature_of(out.domain, &source);
  for (std::size_t i = 0; i < trace_files.size(); ++i) {
    const pddl::Problem problem = pddl::load_problem(problem_files[i], out.domain);
    const pddl::Trace trace = pddl::load_trace(trace_files[i], out.domain, problem);
    out.trajectories.push_back(logical_trajectory(out.domain, problem, trace));
    out.trace_files.push_back(trace_files[i]);
    out.actions += static_cast<int>(trace.actions.size());
  }
  return out;
}

DomainBuilder trace_builder(const TraceSet& traces) {
  return DomainBuilder(traces.signature, traces.trajectories, trace_build_options(traces.domain),
                       fmt::format("{}", fmt::join(traces.trace_files, ", ")));
}

BuiltDomain learn_from_traces(const TraceSet& traces) {
  return trace_builder(traces).build(DomainSet::full(traces.signature));
}

}  // namespace di::inference
