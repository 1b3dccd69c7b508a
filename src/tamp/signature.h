// The symbolic side of the vocabulary (the full predicate set P and the full action set A): the one
// type hierarchy every task uses and the name and parameter types of each predicate and action.
// Nothing here depends on the world, so the inference layer can work on it alone. The vocabulary
// (tamp/vocabulary.h) adds a classifier to each predicate and a skill to each action.
#pragma once

#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "core/json.h"
#include "pddl/model.h"

namespace di::tamp {

struct ElementSignature {
  std::string name;
  std::vector<std::string> parameter_types;  // type names of the hierarchy in Signature::types
  bool operator==(const ElementSignature&) const = default;
};

struct Signature {
  // A domain that holds only the type hierarchy and the constants (objects every problem has; the
  // standard vocabulary has none): no predicates, no actions.
  pddl::Domain types;
  std::vector<ElementSignature> predicates;  // P
  std::vector<ElementSignature> actions;     // A

  std::optional<int> find_predicate(std::string_view name) const { return find(predicates, name); }
  std::optional<int> find_action(std::string_view name) const { return find(actions, name); }
  // True when an object of type `type` may bind to a parameter of type `parameter` (both names of
  // the hierarchy; false when either is not one).
  bool is_a(std::string_view type, std::string_view parameter) const;

 private:
  static std::optional<int> find(const std::vector<ElementSignature>& v, std::string_view name) {
    for (std::size_t i = 0; i < v.size(); ++i)
      if (v[i].name == name)
        return static_cast<int>(i);
    return std::nullopt;
  }
};

// {"predicates": ["on", …], "actions": ["pick", …]}: the names of P and A in order, which a file
// made for a vocabulary records (dataset@1, precondition-prior@1).
Json names_json(const Signature& signature);
// Throws InputError "<file>: <path>.predicates: made for another vocabulary (…), this one has (…)"
// (or .actions) unless `json` lists exactly the signature's names in order; a field of another
// kind is an InputError naming it.
void check_names_json(const JsonField& json, const Signature& signature);

// What an action asks of the gripper before its skill runs (the vocabulary's skills check it, so a
// skill refuses a request the world cannot meet with the reason).
enum class HandRequirement {
  kEmpty,       // the gripper holds nothing
  kHoldsFirst,  // it holds the first argument
  kHoldsLast,   // it holds the last argument (a tool: label's pen)
};

// One action of A, declared once: its name, its parameter types (the arity follows) and its hand
// requirement. Signature::actions and the vocabulary's skills are both made from these; an
// item-typed parameter must name a body of the scene.
struct ActionDeclaration {
  std::string name;
  std::vector<std::string> parameter_types;
  HandRequirement hand = HandRequirement::kEmpty;
};

// The actions of the standard vocabulary, in signature order.
const std::vector<ActionDeclaration>& standard_actions();

// The signature of the one vocabulary every task draws from (Vocabulary::standard() adds the
// classifiers and skills): its types, P and A. Built once; cheap to reach, with no world behind it,
// so loaders of files over the vocabulary need nothing else.
const Signature& standard_signature();

// A domain over the signature that constrains nothing: its types, every predicate of P, and every
// action of A with its typed parameters and no precondition or effect. A plan of A's actions can
// be read against it when no domain says more; executing it, the skills alone decide whether a
// step can be done.
pddl::Domain unconstrained_domain(const Signature& signature);

}  // namespace di::tamp
