// Learning from symbolic traces, the input of action-model learning (AMLGym's benchmark): a
// signature domain, whose types, constants, predicates and action parameters are all that is read
// of it (its preconditions and effects are ignored), and state/action traces, each with the
// problem that names its objects. They become the tamp::Signature and the demo::LogicalTrajectory
// values the domain builder consumes (signature_of and logical_trajectory, symbolic_tester.h), so
// the lifted model is built by the same rules as from a robot's demonstrations (domain_builder.h):
// preconditions are the intersection of the lifted pre-images, effects are the changes.
#pragma once

#include <span>
#include <string>
#include <vector>

#include "demo/logical.h"
#include "inference/domain_builder.h"
#include "pddl/model.h"
#include "tamp/signature.h"

namespace di::inference {

struct TraceSet {
  pddl::Domain domain;  // the signature domain as parsed
  tamp::Signature signature;
  std::vector<demo::LogicalTrajectory> trajectories;  // one per trace, in order
  std::vector<std::string> trace_files;               // where each came from
  int actions = 0;                                    // action instances in all the traces
};

// Deletes are also learned where an action found them outside its precondition (the traces are
// exact states, not a robot's classifiers). The signature domain's requirements decide what else
// the model may say: negative preconditions with :negative-preconditions, equality literals with
// :equality. The learned domain keeps the signature
// domain's name, so that the problems of that domain parse against it.
BuildOptions trace_build_options(const pddl::Domain& domain);

// Reads the signature domain, then each problem and its trace (problem_files[i] names the objects
// of trace_files[i]). Every error is an InputError with file:line:column, including an (either ...)
// parameter type, which a signature cannot express, and unsupported PDDL (refused by name).
TraceSet load_traces(const std::string& signature_file, std::span<const std::string> trace_files,
                     std::span<const std::string> problem_files);

// A builder over the traces, with trace_build_options.
DomainBuilder trace_builder(const TraceSet& traces);

// The model of every action of the signature (the full domain set): one build.
BuiltDomain learn_from_traces(const TraceSet& traces);

}  // namespace di::inference
