// `domain-infer infer --traces T ... --trace-problems P ... --signature DOMAIN.pddl [-o F]`: a PDDL
// domain from symbolic state/action traces (AMLGym's format) instead of demonstrations
// (inference/traces.h); optionally Algorithm 1 (or a baseline) over it, with the symbolic tester on
// given validation problems executed in a reference domain. The demonstration mode is infer.cpp;
// this mode takes its shared flags (-o, --json, --method, ...) from there.
#pragma once

#include <cstdint>
#include <optional>
#include <string>
#include <vector>

namespace di::cli {

class FlagSet;

struct TraceInferFlags {
  std::vector<std::string> traces;
  std::vector<std::string> trace_problems;  // one per trace, in the same order
  std::string signature;
  std::vector<std::string> validation_problems;  // PDDL problems of the reference: Q_v
  std::string reference;                         // the domain the symbolic tester executes in
  // Shared with the demonstration mode (copied from infer's flags).
  std::string output, failure_output;
  bool json = false;
  std::string method = "ours";
  bool search_flags_given = false;  // --method, --scores, --seed or a budget
  std::string scores;
  std::uint64_t seed = 0;
  std::int64_t max_tests = -1, max_queries = -1;
  std::optional<double> time_limit;

  // Whether any flag of this mode was given.
  bool given() const;
};

// Adds the flags of the trace mode to infer's command.
void add_trace_infer_options(FlagSet& flags, TraceInferFlags& f);

int run_infer_traces(const TraceInferFlags& flags);

}  // namespace di::cli
