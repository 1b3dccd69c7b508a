// Grounding by relaxed reachability. Starting from the initial atoms, every action is instantiated
// by a join over its positive preconditions against the atoms reached so far; the add effects of
// each new ground action are reached in turn, until nothing changes. Static atoms (of predicates no
// action changes), equality and parameter types are checked exactly; negative preconditions on
// fluents are kept for the search but ignored for reachability (a sound over-approximation).
//
// The fixpoint is semi-naive: a pass of an action skips every combination of atoms that its
// previous pass already joined (all of them older than that pass), so each round joins only what
// involves an atom reached since. Only whole subtrees of the nested-loop join are skipped, so the
// ground actions and facts are found in exactly the order of the naive fixpoint.
#include <algorithm>
#include <cassert>
#include <span>

#include "planner/task.h"
#include "planner/tuple_set.h"

namespace di::planner {

using pddl::Atom;
using pddl::Literal;
using pddl::ObjectId;
using pddl::Term;

namespace {

// How one action is instantiated: the order its positive preconditions are joined in and, after
// each join step, the checks that became decidable.
struct JoinPlan {
  struct Check {
    const Literal* literal;
  };
  struct Step {
    const Atom* atom = nullptr;  // null for a step that binds a free parameter by type
    int free_parameter = -1;
    std::vector<Check> checks;  // literals fully bound after this step
  };
  std::vector<Step> steps;
  std::vector<Check> ground_checks;     // literals with no parameters at all
  std::vector<std::vector<char>> fits;  // fits[param][object]
};

// The key of an atom (head: its predicate) or a ground action (head: its action) in a TupleSet.
void tuple_key(int head, std::span<const int> args, std::vector<int>& out) {
  out.clear();
  out.push_back(head);
  out.insert(out.end(), args.begin(), args.end());
}

ObjectId value(const Term& t, std::span<const ObjectId> binding) {
  return t.is_parameter() ? binding[static_cast<std::size_t>(t.index)] : t.index;
}

class Grounder {
 public:
  Grounder(const pddl::Domain& domain, const pddl::Problem& problem, const Deadline& deadline,
           std::size_t memory_bytes)
      : domain_(domain), problem_(problem), deadline_(deadline), memory_bytes_(memory_bytes) {
    object_count_ = pddl::object_count(domain, problem);
    fluent_.assign(domain.predicates.size(), 0);
    for (const auto& action : domain.actions) {
      for (const auto& a : action.add_effects)
        fluent_[static_cast<std::size_t>(a.predicate)] = 1;
      for (const auto& a : action.delete_effects)
        fluent_[static_cast<std::size_t>(a.predicate)] = 1;
    }
    tuples_by_predicate_.resize(domain.predicates.size());
    atom_ids_by_predicate_.resize(domain.predicates.size());
  }

  GroundTask run() {
    for (const auto& atom : problem_.init)
      reach(atom.predicate, atom.args);
    std::vector<JoinPlan> plans;
    plans.reserve(domain_.actions.size());
    for (const auto& action : domain_.actions)
      plans.push_back(make_plan(action));

    // Per action: how many atoms had been reached when its latest pass began (-1: none yet).
    std::vector<int> pass_start(domain_.actions.size(), -1);
    bool changed = true;
    while (changed) {
      changed = false;
      for (std::size_t a = 0; a < domain_.actions.size(); ++a) {
        Join join{static_cast<int>(a), plans[a],
                  std::vector<ObjectId>(domain_.actions[a].parameters.size(), -1),
                  std::max(pass_start[a], 0)};
        const bool first_pass = pass_start[a] < 0;
        pass_start[a] = static_cast<int>(reached_.size());
        if (!checks_hold(join.plan.ground_checks, join.binding))
          continue;
        std::size_t before = reached_.size();
        extend(join, 0, first_pass);
        if (reached_.size() != before)
          changed = true;
      }
    }
    return build_task();
  }

 private:
  JoinPlan make_plan(const pddl::Action& action) {
    JoinPlan plan;
    std::size_t n = action.parameters.size();
    plan.fits.assign(n, std::vector<char>(static_cast<std::size_t>(object_count_), 0));
    for (std::size_t p = 0; p < n; ++p) {
      for (ObjectId o = 0; o < object_count_; ++o) {
        plan.fits[p][static_cast<std::size_t>(o)] =
            domain_.fits(pddl::object_at(domain_, problem_, o).type, action.parameters[p].types);
      }
    }
    std::vector<char> bound(n, 0);
    std::vector<const Atom*> pending;
    for (const auto& lit : action.precondition) {
      if (lit.positive && lit.atom.predicate != pddl::kEquality)
        pending.push_back(&lit.atom);
    }
    auto bound_count = [&](const Atom* atom) {
      int c = 0;
      for (const auto& t : atom->args)
        c += !t.is_parameter() || bound[static_cast<std::size_t>(t.index)];
      return c;
    };
    // Checks: every literal that is not a positive fluent-or-static join atom is checked as soon as
    // its parameters are bound. Positive atoms are joined, so they need no separate check.
    std::vector<const Literal*> checks;
    for (const auto& lit : action.precondition) {
      bool joined = lit.positive && lit.atom.predicate != pddl::kEquality;
      if (joined)
        continue;
      // Negative fluent literals are ignored by reachability; the search checks them.
      if (!lit.positive && lit.atom.predicate != pddl::kEquality &&
          fluent_[static_cast<std::size_t>(lit.atom.predicate)])
        continue;
      checks.push_back(&lit);
    }
    std::vector<char> check_done(checks.size(), 0);
    auto collect_checks = [&](std::vector<JoinPlan::Check>& out) {
      for (std::size_t c = 0; c < checks.size(); ++c) {
        if (check_done[c])
          continue;
        bool ready = true;
        for (const auto& t : checks[c]->atom.args)
          ready = ready && (!t.is_parameter() || bound[static_cast<std::size_t>(t.index)]);
        if (ready) {
          check_done[c] = 1;
          out.push_back({checks[c]});
        }
      }
    };
    collect_checks(plan.ground_checks);
    while (!pending.empty()) {
      // Prefer static atoms (few, fixed tuples), then atoms with more arguments already bound.
      auto best =
          std::max_element(pending.begin(), pending.end(), [&](const Atom* x, const Atom* y) {
            auto key = [&](const Atom* a) {
              return std::make_pair(!fluent_[static_cast<std::size_t>(a->predicate)],
                                    bound_count(a));
            };
            return key(x) < key(y);
          });
      JoinPlan::Step step;
      step.atom = *best;
      pending.erase(best);
      for (const auto& t : step.atom->args)
        if (t.is_parameter())
          bound[static_cast<std::size_t>(t.index)] = 1;
      collect_checks(step.checks);
      plan.steps.push_back(std::move(step));
    }
    for (std::size_t p = 0; p < n; ++p) {
      if (bound[p])
        continue;
      JoinPlan::Step step;
      step.free_parameter = static_cast<int>(p);
      bound[p] = 1;
      collect_checks(step.checks);
      plan.steps.push_back(std::move(step));
    }
    return plan;
  }

  bool checks_hold(const std::vector<JoinPlan::Check>& checks, std::span<const ObjectId> binding) {
    for (const auto& c : checks) {
      const Literal& lit = *c.literal;
      bool holds;
      if (lit.atom.predicate == pddl::kEquality) {
        holds = value(lit.atom.args[0], binding) == value(lit.atom.args[1], binding);
      } else {
        // A static atom (negative literal here): true iff in the initial state.
        holds = reached_.find(bound_key(lit.atom, binding)) >= 0;
      }
      if (holds != lit.positive)
        return false;
    }
    return true;
  }

  // The key of `atom` under `binding` (in a scratch buffer, valid until the next call).
  std::span<const int> bound_key(const Atom& atom, std::span<const ObjectId> binding) {
    args_scratch_.clear();
    for (const auto& t : atom.args)
      args_scratch_.push_back(value(t, binding));
    return key(atom.predicate, args_scratch_);
  }
  std::span<const int> key(int head, std::span<const int> args) {
    tuple_key(head, args, key_scratch_);
    return key_scratch_;
  }

  // One step of work (a join call, a tuple scanned, an operator built): every 4096 steps, well
  // under a millisecond, the limits are checked.
  void tick() {
    if ((++work_ & 4095) == 0)
      check_limits();
  }
  void check_limits() {
    if (deadline_.expired())
      throw GroundingTimeout{};
    if (memory_bytes_ > 0 && memory_used() > memory_bytes_)
      throw GroundingMemoryLimit{};
  }
  std::size_t memory_used() const {
    std::size_t bytes = reached_.memory_bytes() + ground_actions_.memory_bytes() + built_bytes_;
    for (const auto& t : tuples_by_predicate_)
      bytes += t.capacity() * sizeof(int);
    for (const auto& ids : atom_ids_by_predicate_)
      bytes += ids.capacity() * sizeof(int);
    return bytes;
  }

  // One pass of an action's join: the action, its plan, the binding built so far, and the atoms
  // its previous pass already combined (ids below old_atoms).
  struct Join {
    int action;
    const JoinPlan& plan;
    std::vector<ObjectId> binding;
    int old_atoms;
  };

  // Whether a step from `from` on may match an atom reached since the previous pass.
  bool may_match_new_atom(const Join& join, std::size_t from) const {
    for (std::size_t d = from; d < join.plan.steps.size(); ++d) {
      const Atom* atom = join.plan.steps[d].atom;
      if (atom == nullptr)
        continue;
      const auto& ids = atom_ids_by_predicate_[static_cast<std::size_t>(atom->predicate)];
      if (!ids.empty() && ids.back() >= join.old_atoms)
        return true;
    }
    return false;
  }

  // Binds the parameters of step `depth` and on in every way the reached atoms allow, emitting a
  // ground action for each complete binding. `uses_new_atom`: the steps before `depth` matched an
  // atom reached since the previous pass (or this is the first pass); a combination of old atoms
  // only was joined before, so those subtrees are skipped.
  void extend(Join& join, std::size_t depth, bool uses_new_atom) {
    tick();
    const auto& steps = join.plan.steps;
    if (depth == steps.size()) {
      if (uses_new_atom)
        emit(join);
      return;
    }
    if (!uses_new_atom && !may_match_new_atom(join, depth))
      return;
    const JoinPlan::Step& step = steps[depth];
    auto& binding = join.binding;
    if (step.atom == nullptr) {
      auto p = static_cast<std::size_t>(step.free_parameter);
      const auto& fits = join.plan.fits[p];
      for (ObjectId o = 0; o < object_count_; ++o) {
        if (!fits[static_cast<std::size_t>(o)])
          continue;
        binding[p] = o;
        if (checks_hold(step.checks, binding))
          extend(join, depth + 1, uses_new_atom);
      }
      binding[p] = -1;
      return;
    }
    const Atom& atom = *step.atom;
    bool all_bound = true;
    for (const auto& t : atom.args)
      all_bound =
          all_bound && (!t.is_parameter() || binding[static_cast<std::size_t>(t.index)] >= 0);
    if (all_bound) {
      int id = reached_.find(bound_key(atom, binding));
      if (id >= 0 && checks_hold(step.checks, binding))
        extend(join, depth + 1, uses_new_atom || id >= join.old_atoms);
      return;
    }
    const std::size_t arity = atom.args.size();
    const auto predicate = static_cast<std::size_t>(atom.predicate);
    const auto& tuples = tuples_by_predicate_[predicate];
    const auto& ids = atom_ids_by_predicate_[predicate];
    // With only old atoms so far and none possible after this step, only the new atoms of this
    // step's predicate can make a new combination.
    std::size_t first = 0;
    if (!uses_new_atom && !may_match_new_atom(join, depth + 1))
      first = static_cast<std::size_t>(std::lower_bound(ids.begin(), ids.end(), join.old_atoms) -
                                       ids.begin());
    // Tuples appended during this loop (by emit) are reachable too; indices stay valid.
    std::vector<int> newly_bound;
    for (std::size_t i = first; i < ids.size(); ++i) {
      tick();
      const std::size_t start = i * arity;
      newly_bound.clear();
      bool match = true;
      for (std::size_t a = 0; a < arity && match; ++a) {
        ObjectId v = tuples[start + a];
        const Term& t = atom.args[a];
        if (!t.is_parameter()) {
          match = t.index == v;
          continue;
        }
        auto p = static_cast<std::size_t>(t.index);
        if (binding[p] >= 0) {
          match = binding[p] == v;
        } else if (!join.plan.fits[p][static_cast<std::size_t>(v)]) {
          match = false;
        } else {
          binding[p] = v;
          newly_bound.push_back(t.index);
        }
      }
      if (match && checks_hold(step.checks, binding))
        extend(join, depth + 1, uses_new_atom || ids[i] >= join.old_atoms);
      for (int p : newly_bound)
        binding[static_cast<std::size_t>(p)] = -1;
    }
  }

  void emit(const Join& join) {
    if (!ground_actions_.insert(key(join.action, join.binding)).second)
      return;
    std::vector<int> args;
    for (const auto& atom : domain_.actions[static_cast<std::size_t>(join.action)].add_effects) {
      args.clear();
      for (const auto& t : atom.args)
        args.push_back(value(t, join.binding));
      reach(atom.predicate, args);
    }
  }

  void reach(int predicate, std::span<const int> args) {
    auto [id, fresh] = reached_.insert(key(predicate, args));
    if (fresh) {
      auto& tuples = tuples_by_predicate_[static_cast<std::size_t>(predicate)];
      tuples.insert(tuples.end(), args.begin(), args.end());
      atom_ids_by_predicate_[static_cast<std::size_t>(predicate)].push_back(id);
    }
  }

  GroundTask build_task() {
    GroundTask task;
    // Fluent facts get dense ids in the order they were reached.
    std::vector<FactId> fact_of_atom(reached_.size());
    for (std::size_t id = 0; id < reached_.size(); ++id) {
      tick();
      auto tuple = reached_[static_cast<int>(id)];
      if (!fluent_[static_cast<std::size_t>(tuple[0])])
        continue;
      fact_of_atom[id] = task.facts.next_id();
      task.facts.push_back({tuple[0], std::vector<ObjectId>(tuple.begin() + 1, tuple.end())});
      built_bytes_ += sizeof(pddl::GroundAtom) + list_bytes(tuple.size() - 1);
    }
    auto fact_id = [&](std::span<const int> atom_key) {
      int atom = reached_.find(atom_key);
      return atom < 0 ? FactId::none() : fact_of_atom[static_cast<std::size_t>(atom)];
    };

    std::vector<FactId> pre_true, pre_false, add, del;
    for (std::size_t g = 0; g < ground_actions_.size(); ++g) {
      tick();
      auto tuple = ground_actions_[static_cast<int>(g)];
      const auto& action = domain_.actions[static_cast<std::size_t>(tuple[0])];
      const std::vector<ObjectId> binding(tuple.begin() + 1, tuple.end());
      pre_true.clear();
      pre_false.clear();
      add.clear();
      del.clear();
      auto fact_of = [&](const Atom& atom) { return fact_id(bound_key(atom, binding)); };
      for (const auto& lit : action.precondition) {
        if (lit.atom.predicate == pddl::kEquality ||
            !fluent_[static_cast<std::size_t>(lit.atom.predicate)])
          continue;  // decided exactly during the join
        FactId f = fact_of(lit.atom);
        if (lit.positive) {
          assert(f.valid());
          pre_true.push_back(f);
        } else if (f.valid()) {
          pre_false.push_back(f);  // an unreachable atom is always false: nothing to check
        }
      }
      for (const auto& atom : action.add_effects)
        add.push_back(fact_of(atom));
      for (const auto& atom : action.delete_effects) {
        FactId f = fact_of(atom);
        if (f.valid())
          del.push_back(f);
      }
      for (auto* list : {&pre_true, &pre_false, &add, &del}) {
        std::sort(list->begin(), list->end());
        list->erase(std::unique(list->begin(), list->end()), list->end());
      }
      // PDDL applies deletes before adds: an atom both added and deleted ends up true.
      del.erase(
          std::remove_if(del.begin(), del.end(),
                         [&](FactId f) { return std::binary_search(add.begin(), add.end(), f); }),
          del.end());
      bool contradictory = std::any_of(pre_false.begin(), pre_false.end(), [&](FactId f) {
        return std::binary_search(pre_true.begin(), pre_true.end(), f);
      });
      if (contradictory)
        continue;
      task.operators.push_back({tuple[0], std::vector<ObjectId>(tuple.begin() + 1, tuple.end())});
      task.pre_true.add(pre_true);
      task.pre_false.add(pre_false);
      task.add.add(add);
      task.del.add(del);
      built_bytes_ +=
          sizeof(pddl::PlanStep) + list_bytes(tuple.size() - 1) +
          (pre_true.size() + pre_false.size() + add.size() + del.size() + 4) * sizeof(FactId);
    }

    for (const auto& atom : problem_.init) {
      if (!fluent_[static_cast<std::size_t>(atom.predicate)])
        continue;
      task.initial.push_back(fact_id(key(atom.predicate, atom.args)));
    }
    std::sort(task.initial.begin(), task.initial.end());
    task.initial.erase(std::unique(task.initial.begin(), task.initial.end()), task.initial.end());

    for (const auto& lit : problem_.goal) {
      const auto& atom = lit.atom;
      if (atom.predicate == pddl::kEquality) {
        if ((atom.args[0] == atom.args[1]) != lit.positive)
          task.goal_unreachable = true;
        continue;
      }
      if (!fluent_[static_cast<std::size_t>(atom.predicate)]) {
        // Static: holds iff it is an initial atom.
        if ((reached_.find(key(atom.predicate, atom.args)) >= 0) != lit.positive)
          task.goal_unreachable = true;
        continue;
      }
      FactId f = fact_id(key(atom.predicate, atom.args));
      if (lit.positive) {
        if (!f.valid())
          task.goal_unreachable = true;
        else
          task.goal_true.push_back(f);
      } else if (f.valid()) {
        task.goal_false.push_back(f);
      }
    }
    return task;
  }

  const pddl::Domain& domain_;
  const pddl::Problem& problem_;
  const Deadline& deadline_;
  int object_count_ = 0;
  std::vector<char> fluent_;
  TupleSet reached_;                                     // (predicate, args...) of reached atoms
  std::vector<std::vector<int>> tuples_by_predicate_;    // args of reached atoms, flat by arity
  std::vector<std::vector<int>> atom_ids_by_predicate_;  // their ids in reached_, ascending
  TupleSet ground_actions_;                              // (action, args...)
  std::vector<int> args_scratch_;
  std::vector<int> key_scratch_;
  std::uint64_t work_ = 0;
  std::size_t memory_bytes_ = 0;  // 0: no limit
  std::size_t built_bytes_ = 0;   // of the task under construction (its fact and operator lists)
};

}  // namespace

GroundTask ground(const pddl::Domain& domain, const pddl::Problem& problem,
                  const Deadline& deadline, std::size_t memory_bytes) {
  return Grounder(domain, problem, deadline, memory_bytes).run();
}

std::size_t GroundTask::memory_bytes() const {
  std::size_t bytes = capacity_bytes(facts) + capacity_bytes(operators) + pre_true.memory_bytes() +
                      pre_false.memory_bytes() + add.memory_bytes() + del.memory_bytes() +
                      capacity_bytes(initial) + capacity_bytes(goal_true) +
                      capacity_bytes(goal_false);
  for (const auto& f : facts)
    bytes += list_bytes(f.args.capacity());
  for (const auto& o : operators)
    bytes += list_bytes(o.args.capacity());
  return bytes;
}

}  // namespace di::planner
