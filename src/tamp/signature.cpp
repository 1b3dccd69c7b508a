#include "tamp/signature.h"

#include <fmt/format.h>

namespace di::tamp {

namespace {

std::vector<std::string> names_of(const std::vector<ElementSignature>& elements) {
  std::vector<std::string> out;
  for (const ElementSignature& e : elements)
    out.push_back(e.name);
  return out;
}

}  // namespace

Json names_json(const Signature& signature) {
  return {{"predicates", names_of(signature.predicates)}, {"actions", names_of(signature.actions)}};
}

void check_names_json(const JsonField& json, const Signature& signature) {
  for (const auto& [key, expected] : {std::pair{"predicates", names_of(signature.predicates)},
                                      std::pair{"actions", names_of(signature.actions)}}) {
    std::vector<std::string> got;
    for (const JsonField& name : json[key].elements())
      got.push_back(name.text());
    if (got != expected)
      json[key].fail(fmt::format("made for another vocabulary ({}), this one has ({})",
                                 fmt::join(got, ", "), fmt::join(expected, ", ")));
  }
}

bool Signature::is_a(std::string_view type, std::string_view parameter) const {
  const auto a = types.find_type(type);
  const auto b = types.find_type(parameter);
  return a && b && types.is_subtype(*a, *b);
}

namespace {

Signature make_standard_signature() {
  Signature sig;
  pddl::Domain& t = sig.types;
  t.name = "vocabulary";
  t.requirements = {":strips", ":typing", ":negative-preconditions"};
  auto add_type = [&](const std::string& name, const std::string& parent) {
    t.types.push_back({name, *t.find_type(parent)});
  };
  add_type("item", "object");
  add_type("place", "object");
  for (const char* n : {"block", "food", "disc", "pen"})
    add_type(n, "item");
  for (const char* n : {"zone", "sink", "stove", "bin", "plate", "peg"})
    add_type(n, "place");

  auto pred = [&](std::string name, std::vector<std::string> types) {
    sig.predicates.push_back({std::move(name), std::move(types)});
  };
  pred("on", {"item", "object"});
  pred("on-table", {"item"});
  pred("clear", {"object"});
  pred("holding", {"item"});
  pred("hand-empty", {});
  pred("in", {"item", "place"});
  pred("clean", {"item"});
  pred("cooked", {"item"});
  pred("painted", {"item"});
  pred("labeled", {"item"});
  pred("smaller", {"item", "object"});
  pred("hot", {"item"});
  pred("wet", {"item"});
  pred("near", {"item", "item"});
  pred("left-of", {"item", "item"});
  pred("heavy", {"item"});
  pred("upright", {"item"});

  for (const ActionDeclaration& a : standard_actions())
    sig.actions.push_back({a.name, a.parameter_types});
  return sig;
}

}  // namespace

const std::vector<ActionDeclaration>& standard_actions() {
  using enum HandRequirement;
  static const std::vector<ActionDeclaration> actions = {
      {"pick", {"item"}, kEmpty},
      {"put-down", {"item"}, kHoldsFirst},
      {"stack", {"item", "item"}, kHoldsFirst},
      {"unstack", {"item", "item"}, kEmpty},
      {"take-out", {"item", "place"}, kEmpty},
      {"put-in", {"item", "place"}, kHoldsFirst},
      {"wash", {"item", "sink"}, kEmpty},
      {"cook", {"item", "stove"}, kEmpty},
      {"paint", {"item"}, kEmpty},
      {"label", {"item", "pen"}, kHoldsLast},
      {"move", {"disc", "object", "object"}, kEmpty},
      {"dry", {"item"}, kHoldsFirst},
      {"cool", {"item"}, kHoldsFirst},
  };
  return actions;
}

pddl::Domain unconstrained_domain(const Signature& signature) {
  pddl::Domain d = signature.types;
  d.name = "unconstrained";
  const auto parameters = [&](const ElementSignature& e) {
    std::vector<pddl::Parameter> out;
    for (std::size_t i = 0; i < e.parameter_types.size(); ++i)
      out.push_back({"?x" + std::to_string(i + 1), {*d.find_type(e.parameter_types[i])}});
    return out;
  };
  for (const ElementSignature& p : signature.predicates)
    d.predicates.push_back({p.name, parameters(p)});
  for (const ElementSignature& a : signature.actions) {
    pddl::Action action;
    action.name = a.name;
    action.parameters = parameters(a);
    d.actions.push_back(std::move(action));
  }
  return d;
}

const Signature& standard_signature() {
  static const Signature sig = make_standard_signature();
  return sig;
}

}  // namespace di::tamp
