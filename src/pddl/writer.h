// Canonical PDDL text: lower-case, fixed layout. Parsing the output gives back an equal model.
#pragma once

#include <string>

#include "pddl/model.h"

namespace di::pddl {

std::string write_domain(const Domain& domain);
std::string write_problem(const Domain& domain, const Problem& problem);
// One "(action arg ...)" per line, the format parse_plan reads.
std::string write_plan(const Domain& domain, const Problem& problem, const Plan& plan);

}  // namespace di::pddl
