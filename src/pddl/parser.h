// PDDL parser for the subset in model.h. Real IPC files parse as written: any case, ';' comments,
// any whitespace. Features outside the subset (conditional effects, quantifiers, numeric fluents,
// durative actions, derived predicates, action costs, ...) are refused by name. Every error is an
// InputError carrying file:line:column and what was expected or what is undefined.
#pragma once

#include <string>
#include <string_view>
#include <vector>

#include "core/error.h"
#include "pddl/model.h"

namespace di::pddl {

// Where each declaration of a parsed domain was read, for messages of checks made after parsing
// (tamp::check_domain: "domain.pddl:12:5: predicate 'ontable' is not in the vocabulary"). Indexed
// like the domain's vectors; the implicit root type "object" has no location (line 0).
struct DomainSource {
  SourceLocation domain;  // the domain's name
  std::vector<SourceLocation> types;
  std::vector<SourceLocation> constants;
  std::vector<SourceLocation> predicates;
  std::vector<SourceLocation> actions;
};

// With `source`, also records where every declaration was read.
Domain parse_domain(std::string_view text, const std::string& filename = "",
                    DomainSource* source = nullptr);
Problem parse_problem(std::string_view text, const Domain& domain,
                      const std::string& filename = "");
// A plan: one "(action arg ...)" per line; ';' starts a comment; blank lines are ignored.
Plan parse_plan(std::string_view text, const Domain& domain, const Problem& problem,
                const std::string& filename = "");

// A state/action trace of AMLGym ("(:trajectory (:state ATOM ...) (:action (NAME OBJ ...))
// (:state ...) ...)"): states and actions alternate, starting and ending with a state. Objects are
// the problem's (and the domain's constants); atoms and actions are type-checked as in a problem
// and a plan. Negative literals (partial observability) and numeric values are refused by name.
Trace parse_trace(std::string_view text, const Domain& domain, const Problem& problem,
                  const std::string& filename = "");

// Convenience: read and parse files (file errors are InputErrors too).
Domain load_domain(const std::string& path, DomainSource* source = nullptr);
Problem load_problem(const std::string& path, const Domain& domain);
Plan load_plan(const std::string& path, const Domain& domain, const Problem& problem);
Trace load_trace(const std::string& path, const Domain& domain, const Problem& problem);

}  // namespace di::pddl
