#include "tamp/signature.h"

namespace di::tamp {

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

  auto act = [&](std::string name, std::vector<std::string> types) {
    sig.actions.push_back({std::move(name), std::move(types)});
  };
  act("pick", {"item"});
  act("put-down", {"item"});
  act("stack", {"item", "item"});
  act("unstack", {"item", "item"});
  act("take-out", {"item", "place"});
  act("put-in", {"item", "place"});
  act("wash", {"item", "sink"});
  act("cook", {"item", "stove"});
  act("paint", {"item"});
  act("label", {"item", "pen"});
  act("move", {"disc", "object", "object"});
  act("dry", {"item"});
  act("cool", {"item"});
  return sig;
}

}  // namespace

const Signature& standard_signature() {
  static const Signature sig = make_standard_signature();
  return sig;
}

}  // namespace di::tamp
