// Canonical PDDL text: lower-case, fixed layout. Parsing the output gives back an equal model.
#pragma once

#include <string>

#include "pddl/model.h"

namespace di::pddl {

std::string write_domain(const Domain& domain);
std::string write_problem(const Domain& domain, const Problem& problem);
// One "(action arg ...)" per line, the format parse_plan reads.
std::string write_plan(const Domain& domain, const Problem& problem, const Plan& plan);
// One atom of an action as the domain text writes it: "(on ?x1 ?x2)", "(= ?x1 ?x2)".
std::string to_string(const Domain& domain, const Action& action, const Atom& atom);

}  // namespace di::pddl
