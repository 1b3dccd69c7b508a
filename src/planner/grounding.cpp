// Grounding by relaxed reachability. Starting from the initial atoms, every action is instantiated
// by a join over its positive preconditions against the atoms reached so far; the add effects of
// each new ground action are reached in turn, until nothing changes. Static atoms (of predicates no
// action changes), equality and parameter types are checked exactly; negative preconditions on
// fluents are kept for the search but ignored for reachability (a sound over-approximation).
#include <algorithm>
#include <cassert>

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
  }

  GroundTask run() {
    for (const auto& atom : problem_.init)
      reach(atom.predicate, atom.args);
    std::vector<JoinPlan> plans;
    plans.reserve(domain_.actions.size());
    for (const auto& action : domain_.actions)
      plans.push_back(make_plan(action));

    bool changed = true;
    while (changed) {
      changed = false;
      for (std::size_t a = 0; a < domain_.actions.size(); ++a) {
        action_ = static_cast<int>(a);
        binding_.assign(domain_.actions[a].parameters.size(), -1);
        plan_ = &plans[a];
        if (!checks_hold(plan_->ground_checks))
          continue;
        std::size_t before = reached_.size();
        join(0);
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

  ObjectId value(const Term& t) const {
    return t.is_parameter() ? binding_[static_cast<std::size_t>(t.index)] : t.index;
  }

  bool checks_hold(const std::vector<JoinPlan::Check>& checks) {
    for (const auto& c : checks) {
      const Literal& lit = *c.literal;
      bool holds;
      if (lit.atom.predicate == pddl::kEquality) {
        holds = value(lit.atom.args[0]) == value(lit.atom.args[1]);
      } else {
        // A static atom (negative literal here): true iff in the initial state.
        instantiate(lit.atom);
        holds = reached_.find(scratch_) >= 0;
      }
      if (holds != lit.positive)
        return false;
    }
    return true;
  }

  // scratch_ = (predicate, args...) of the atom under the current binding.
  void instantiate(const Atom& atom) {
    scratch_.clear();
    scratch_.push_back(atom.predicate);
    for (const auto& t : atom.args)
      scratch_.push_back(value(t));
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
    return bytes;
  }

  void join(std::size_t depth) {
    tick();
    if (depth == plan_->steps.size()) {
      emit();
      return;
    }
    const JoinPlan::Step& step = plan_->steps[depth];
    if (step.atom == nullptr) {
      auto p = static_cast<std::size_t>(step.free_parameter);
      const auto& fits = plan_->fits[p];
      for (ObjectId o = 0; o < object_count_; ++o) {
        if (!fits[static_cast<std::size_t>(o)])
          continue;
        binding_[p] = o;
        if (checks_hold(step.checks))
          join(depth + 1);
      }
      binding_[p] = -1;
      return;
    }
    const Atom& atom = *step.atom;
    bool all_bound = true;
    for (const auto& t : atom.args)
      all_bound =
          all_bound && (!t.is_parameter() || binding_[static_cast<std::size_t>(t.index)] >= 0);
    if (all_bound) {
      instantiate(atom);
      if (reached_.find(scratch_) >= 0 && checks_hold(step.checks))
        join(depth + 1);
      return;
    }
    const std::size_t arity = atom.args.size();
    const auto& tuples = tuples_by_predicate_[static_cast<std::size_t>(atom.predicate)];
    // Tuples appended during this loop (by emit) are reachable too; indices stay valid.
    std::vector<int> newly_bound;
    for (std::size_t start = 0; start < tuples.size(); start += arity) {
      tick();
      newly_bound.clear();
      bool match = true;
      for (std::size_t i = 0; i < arity && match; ++i) {
        ObjectId v = tuples[start + i];
        const Term& t = atom.args[i];
        if (!t.is_parameter()) {
          match = t.index == v;
          continue;
        }
        auto p = static_cast<std::size_t>(t.index);
        if (binding_[p] >= 0) {
          match = binding_[p] == v;
        } else if (!plan_->fits[p][static_cast<std::size_t>(v)]) {
          match = false;
        } else {
          binding_[p] = v;
          newly_bound.push_back(t.index);
        }
      }
      if (match && checks_hold(step.checks))
        join(depth + 1);
      for (int p : newly_bound)
        binding_[static_cast<std::size_t>(p)] = -1;
    }
  }

  void emit() {
    scratch_.clear();
    scratch_.push_back(action_);
    scratch_.insert(scratch_.end(), binding_.begin(), binding_.end());
    if (!ground_actions_.insert(scratch_).second)
      return;
    for (const auto& atom : domain_.actions[static_cast<std::size_t>(action_)].add_effects) {
      std::vector<int> args;
      args.reserve(atom.args.size());
      for (const auto& t : atom.args)
        args.push_back(value(t));
      reach(atom.predicate, args);
    }
  }

  void reach(int predicate, const std::vector<int>& args) {
    std::vector<int> key;
    key.reserve(args.size() + 1);
    key.push_back(predicate);
    key.insert(key.end(), args.begin(), args.end());
    if (reached_.insert(key).second) {
      auto& tuples = tuples_by_predicate_[static_cast<std::size_t>(predicate)];
      tuples.insert(tuples.end(), args.begin(), args.end());
    }
  }

  GroundTask build_task() {
    GroundTask task;
    // Fluent facts get dense ids in the order they were reached.
    std::vector<int> fact_of_atom(reached_.size(), -1);
    for (std::size_t id = 0; id < reached_.size(); ++id) {
      tick();
      auto tuple = reached_[static_cast<int>(id)];
      if (!fluent_[static_cast<std::size_t>(tuple[0])])
        continue;
      fact_of_atom[id] = task.fact_count();
      task.facts.push_back({tuple[0], std::vector<ObjectId>(tuple.begin() + 1, tuple.end())});
      built_bytes_ += sizeof(pddl::GroundAtom) + list_bytes(tuple.size() - 1);
    }
    auto fact_of = [&](int predicate, const std::vector<int>& args) {
      scratch_.clear();
      scratch_.push_back(predicate);
      scratch_.insert(scratch_.end(), args.begin(), args.end());
      int atom = reached_.find(scratch_);
      return atom < 0 ? -1 : fact_of_atom[static_cast<std::size_t>(atom)];
    };

    std::vector<int> pre_true, pre_false, add, del, args;
    for (std::size_t g = 0; g < ground_actions_.size(); ++g) {
      tick();
      auto tuple = ground_actions_[static_cast<int>(g)];
      const auto& action = domain_.actions[static_cast<std::size_t>(tuple[0])];
      binding_.assign(tuple.begin() + 1, tuple.end());
      pre_true.clear();
      pre_false.clear();
      add.clear();
      del.clear();
      auto ground_args = [&](const Atom& atom) {
        args.clear();
        for (const auto& t : atom.args)
          args.push_back(value(t));
        return args;
      };
      for (const auto& lit : action.precondition) {
        if (lit.atom.predicate == pddl::kEquality ||
            !fluent_[static_cast<std::size_t>(lit.atom.predicate)])
          continue;  // decided exactly during the join
        int f = fact_of(lit.atom.predicate, ground_args(lit.atom));
        if (lit.positive) {
          assert(f >= 0);
          pre_true.push_back(f);
        } else if (f >= 0) {
          pre_false.push_back(f);  // an unreachable atom is always false: nothing to check
        }
      }
      for (const auto& atom : action.add_effects)
        add.push_back(fact_of(atom.predicate, ground_args(atom)));
      for (const auto& atom : action.delete_effects) {
        int f = fact_of(atom.predicate, ground_args(atom));
        if (f >= 0)
          del.push_back(f);
      }
      for (auto* list : {&pre_true, &pre_false, &add, &del}) {
        std::sort(list->begin(), list->end());
        list->erase(std::unique(list->begin(), list->end()), list->end());
      }
      // PDDL applies deletes before adds: an atom both added and deleted ends up true.
      del.erase(
          std::remove_if(del.begin(), del.end(),
                         [&](int f) { return std::binary_search(add.begin(), add.end(), f); }),
          del.end());
      bool contradictory = std::any_of(pre_false.begin(), pre_false.end(), [&](int f) {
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
          (pre_true.size() + pre_false.size() + add.size() + del.size() + 4) * sizeof(int);
    }

    for (const auto& atom : problem_.init) {
      if (!fluent_[static_cast<std::size_t>(atom.predicate)])
        continue;
      task.initial.push_back(fact_of(atom.predicate, atom.args));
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
      int f = fact_of(atom.predicate, atom.args);
      if (!fluent_[static_cast<std::size_t>(atom.predicate)]) {
        // Static: holds iff it is an initial atom.
        scratch_.clear();
        scratch_.push_back(atom.predicate);
        scratch_.insert(scratch_.end(), atom.args.begin(), atom.args.end());
        if ((reached_.find(scratch_) >= 0) != lit.positive)
          task.goal_unreachable = true;
        continue;
      }
      if (lit.positive) {
        if (f < 0)
          task.goal_unreachable = true;
        else
          task.goal_true.push_back(f);
      } else if (f >= 0) {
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
  TupleSet reached_;                                   // (predicate, args...) of reached atoms
  std::vector<std::vector<int>> tuples_by_predicate_;  // args of reached atoms, flat by arity
  TupleSet ground_actions_;                            // (action, args...)
  int action_ = 0;
  const JoinPlan* plan_ = nullptr;
  std::vector<ObjectId> binding_;
  std::vector<int> scratch_;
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
  std::size_t bytes =
      facts.capacity() * sizeof(pddl::GroundAtom) + operators.capacity() * sizeof(pddl::PlanStep) +
      pre_true.memory_bytes() + pre_false.memory_bytes() + add.memory_bytes() + del.memory_bytes() +
      (initial.capacity() + goal_true.capacity() + goal_false.capacity()) * sizeof(FactId);
  for (const auto& f : facts)
    bytes += list_bytes(f.args.capacity());
  for (const auto& o : operators)
    bytes += list_bytes(o.args.capacity());
  return bytes;
}

}  // namespace di::planner
