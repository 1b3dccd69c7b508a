// Property: the writer's canonical text parses back to an equal model, for random domains (type
// hierarchies, either-typed parameters, constants, literals with equality) and random problems and
// plans over them.
#include <gtest/gtest.h>
#include <rapidcheck/gtest.h>

#include <algorithm>
#include <numeric>
#include <string>
#include <vector>

#include "pddl/parser.h"
#include "pddl/writer.h"

namespace di::pddl {
namespace {

int pick(int lo, int hi) {
  return *rc::gen::inRange(lo, hi + 1);
}
bool coin() {
  return *rc::gen::arbitrary<bool>();
}

// prefix + index keeps names distinct; the suffix exercises the characters PDDL names may hold.
std::string name(const std::string& prefix, int index) {
  static const std::string kChars = "abcdefghijklmnopqrstuvwxyz0123456789-";
  std::string s = prefix + std::to_string(index);
  int extra = pick(0, 4);
  if (extra > 0) {
    s += '_';
    for (int i = 0; i < extra; ++i)
      s += kChars[static_cast<std::size_t>(pick(0, 36))];
  }
  return s;
}

std::vector<TypeId> random_types(const Domain& d) {
  int n = pick(1, std::min<int>(3, static_cast<int>(d.types.size())));
  std::vector<TypeId> types;
  for (int i = 0; i < n; ++i)
    types.push_back(pick(0, static_cast<int>(d.types.size()) - 1));
  return types;
}

std::vector<Parameter> random_parameters(const Domain& d, const std::string& prefix, int max) {
  std::vector<Parameter> params;
  int n = pick(0, max);
  for (int i = 0; i < n; ++i)
    params.push_back(Parameter{"?" + name(prefix, i), random_types(d)});
  return params;
}

Domain random_domain() {
  Domain d;
  d.name = name("dom", pick(0, 9));
  std::vector<std::string> flags = {":strips", ":typing", ":negative-preconditions", ":equality"};
  for (const std::string& f : flags) {
    if (coin())
      d.requirements.push_back(f);
  }
  std::reverse(d.requirements.begin(), d.requirements.end());

  // A random forest: each type's parent is object or a type of lower rank (so no cycles), while
  // ids and ranks differ, so parents may come later in the list than their children.
  int types = pick(0, 6);
  std::vector<int> rank(static_cast<std::size_t>(types));
  std::iota(rank.begin(), rank.end(), 0);
  for (int i = types - 1; i > 0; --i)
    std::swap(rank[static_cast<std::size_t>(i)], rank[static_cast<std::size_t>(pick(0, i))]);
  for (int i = 0; i < types; ++i)
    d.types.push_back(Type{name("t", i), kObjectType});
  for (int i = 0; i < types; ++i) {
    std::vector<TypeId> candidates{kObjectType};
    for (int j = 0; j < types; ++j) {
      if (rank[static_cast<std::size_t>(j)] < rank[static_cast<std::size_t>(i)])
        candidates.push_back(j + 1);
    }
    d.types[static_cast<std::size_t>(i + 1)].parent =
        candidates[static_cast<std::size_t>(pick(0, static_cast<int>(candidates.size()) - 1))];
  }

  int constants = pick(0, 3);
  for (int i = 0; i < constants; ++i) {
    d.constants.push_back(Object{name("k", i), pick(0, static_cast<int>(d.types.size()) - 1)});
  }
  int predicates = pick(0, 5);
  for (int i = 0; i < predicates; ++i) {
    d.predicates.push_back(Predicate{name("p", i), random_parameters(d, "a", 3)});
  }
  int actions = pick(0, 4);
  for (int i = 0; i < actions; ++i) {
    Action a;
    a.name = name("act", i);
    a.parameters = random_parameters(d, "x", 3);
    auto random_term = [&]() -> std::optional<Term> {
      bool has_params = !a.parameters.empty(), has_constants = !d.constants.empty();
      if (!has_params && !has_constants)
        return std::nullopt;
      if (has_params && (!has_constants || coin())) {
        return Term::parameter(pick(0, static_cast<int>(a.parameters.size()) - 1));
      }
      return Term::constant(pick(0, static_cast<int>(d.constants.size()) - 1));
    };
    auto random_atom = [&](bool allow_equality) -> std::optional<Atom> {
      int choices = static_cast<int>(d.predicates.size()) + (allow_equality ? 1 : 0);
      if (choices == 0)
        return std::nullopt;
      int c = pick(0, choices - 1);
      Atom atom{c == static_cast<int>(d.predicates.size()) ? kEquality : c, {}};
      int arity =
          atom.predicate == kEquality ? 2 : d.predicates[static_cast<std::size_t>(c)].arity();
      for (int k = 0; k < arity; ++k) {
        auto t = random_term();
        if (!t)
          return std::nullopt;
        atom.args.push_back(*t);
      }
      return atom;
    };
    int pre = pick(0, 4), add = pick(0, 3), del = pick(0, 3);
    for (int k = 0; k < pre; ++k) {
      if (auto atom = random_atom(true))
        a.precondition.push_back(Literal{*atom, coin()});
    }
    for (int k = 0; k < add; ++k) {
      if (auto atom = random_atom(false))
        a.add_effects.push_back(*atom);
    }
    for (int k = 0; k < del; ++k) {
      if (auto atom = random_atom(false))
        a.delete_effects.push_back(*atom);
    }
    d.actions.push_back(std::move(a));
  }
  return d;
}

// A random object of the problem's object space that fits `types`, if there is one.
std::optional<ObjectId> fitting_object(const Domain& d, const Problem& p,
                                       const std::vector<TypeId>& types) {
  std::vector<ObjectId> fits;
  for (ObjectId o = 0; o < object_count(d, p); ++o) {
    if (d.fits(object_at(d, p, o).type, types))
      fits.push_back(o);
  }
  if (fits.empty())
    return std::nullopt;
  return fits[static_cast<std::size_t>(pick(0, static_cast<int>(fits.size()) - 1))];
}

std::optional<GroundAtom> random_ground_atom(const Domain& d, const Problem& p, bool equality) {
  if (equality) {
    if (object_count(d, p) == 0)
      return std::nullopt;
    return GroundAtom{kEquality,
                      {pick(0, object_count(d, p) - 1), pick(0, object_count(d, p) - 1)}};
  }
  if (d.predicates.empty())
    return std::nullopt;
  int c = pick(0, static_cast<int>(d.predicates.size()) - 1);
  GroundAtom atom{c, {}};
  for (const Parameter& param : d.predicates[static_cast<std::size_t>(c)].parameters) {
    auto o = fitting_object(d, p, param.types);
    if (!o)
      return std::nullopt;
    atom.args.push_back(*o);
  }
  return atom;
}

Problem random_problem(const Domain& d) {
  Problem p;
  p.name = name("prob", pick(0, 9));
  p.domain_name = d.name;
  int objects = pick(0, 6);
  for (int i = 0; i < objects; ++i) {
    p.objects.push_back(Object{name("o", i), pick(0, static_cast<int>(d.types.size()) - 1)});
  }
  int init = pick(0, 8), goal = pick(0, 5);
  for (int i = 0; i < init; ++i) {
    if (auto atom = random_ground_atom(d, p, false))
      p.init.push_back(*atom);
  }
  for (int i = 0; i < goal; ++i) {
    if (auto atom = random_ground_atom(d, p, pick(0, 5) == 0)) {
      p.goal.push_back(GroundLiteral{*atom, coin()});
    }
  }
  return p;
}

Plan random_plan(const Domain& d, const Problem& p) {
  Plan plan;
  if (d.actions.empty())
    return plan;
  int steps = pick(0, 5);
  for (int i = 0; i < steps; ++i) {
    int a = pick(0, static_cast<int>(d.actions.size()) - 1);
    PlanStep step{a, {}};
    bool ok = true;
    for (const Parameter& param : d.actions[static_cast<std::size_t>(a)].parameters) {
      auto o = fitting_object(d, p, param.types);
      if (!o) {
        ok = false;
        break;
      }
      step.args.push_back(*o);
    }
    if (ok)
      plan.push_back(std::move(step));
  }
  return plan;
}

RC_GTEST_PROP(RoundTrip, DomainProblemAndPlanParseBackEqual, ()) {
  Domain d = random_domain();
  std::string dt = write_domain(d);
  RC_LOG() << dt;
  Domain d2 = parse_domain(dt);
  RC_ASSERT(d2 == d);
  RC_ASSERT(write_domain(d2) == dt);

  Problem p = random_problem(d);
  std::string pt = write_problem(d, p);
  RC_LOG() << pt;
  RC_ASSERT(parse_problem(pt, d2) == p);

  Plan plan = random_plan(d, p);
  RC_ASSERT(parse_plan(write_plan(d, p, plan), d2, p) == plan);
}

}  // namespace
}  // namespace di::pddl
