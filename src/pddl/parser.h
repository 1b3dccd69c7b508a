// PDDL parser for the subset in model.h. Real IPC files parse as written: any case, ';' comments,
// any whitespace. Features outside the subset (conditional effects, quantifiers, numeric fluents,
// durative actions, derived predicates, action costs, ...) are refused by name. Every error is an
// InputError carrying file:line:column and what was expected or what is undefined.
#pragma once

#include <string>
#include <string_view>

#include "pddl/model.h"

namespace di::pddl {

Domain parse_domain(std::string_view text, const std::string& filename = "");
Problem parse_problem(std::string_view text, const Domain& domain,
                      const std::string& filename = "");
// A plan: one "(action arg ...)" per line; ';' starts a comment; blank lines are ignored.
Plan parse_plan(std::string_view text, const Domain& domain, const Problem& problem,
                const std::string& filename = "");

// Convenience: read and parse files (file errors are InputErrors too).
Domain load_domain(const std::string& path);
Problem load_problem(const std::string& path, const Domain& domain);
Plan load_plan(const std::string& path, const Domain& domain, const Problem& problem);

}  // namespace di::pddl
