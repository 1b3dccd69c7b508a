// TAMP problems as JSON ("format": "domain-infer/tamp-problem@1"): a name, the task family
// (optional), the typed objects, the goal atoms over P and the scene (an embedded scene@1 object).
// A task's rules (Hanoi's "never a larger disc on a smaller one") belong to the task, not to the
// file: tasks::load_problem attaches them. Atoms are written as in the rest of domain-infer's JSON
// (`abstract --json`, `solve --json` plans): the text "(on b1 b0)".
#pragma once

#include <string>
#include <string_view>

#include "core/json.h"
#include "tamp/logical_state.h"
#include "tamp/problem.h"

namespace di::tamp {

// "(on b1 b0)", "(hand-empty)".
std::string atom_to_text(const NamedAtom& atom);
// The inverse of atom_to_text (white space between the names may vary); throws InputError
// naming `where` unless `text` is a parenthesized predicate name followed by argument names.
NamedAtom atom_from_text(std::string_view text, const std::string& where);

// Everything but the rules.
Json problem_to_json(const TampProblem& problem);
// Checks the format tag, the scene, every object (a body or fixture of the scene, declared once,
// typed by the vocabulary's hierarchy: bodies by a kind of item, fixtures by a kind of place) and
// every goal atom (a predicate of P with its arity, over declared objects whose types fit its
// parameters). Throws InputError naming `source` and the field. The result has no rules, and its
// task name is not checked against the tasks (tasks::load_problem does both).
TampProblem problem_from_json(const JsonField& json);
TampProblem problem_from_json(const Json& json, const std::string& source);

TampProblem load_problem_file(const std::string& path);
// Atomic: a reader sees the old file or the complete new one.
void save_problem_file(const TampProblem& problem, const std::string& path);

}  // namespace di::tamp
