#include "inference/refinement.h"

#include <fmt/format.h>

#include <algorithm>
#include <map>
#include <utility>

namespace di::inference {

namespace {

template <class T>
const T* find_atom(const std::vector<T>& list, const PreconditionAtom& atom) {
  const auto it =
      std::find_if(list.begin(), list.end(), [&](const T& x) { return x.atom == atom; });
  return it == list.end() ? nullptr : &*it;
}

std::vector<PreconditionAtom> without(std::vector<PreconditionAtom> atoms,
                                      const PreconditionAtom& atom) {
  atoms.erase(std::remove(atoms.begin(), atoms.end(), atom), atoms.end());
  return atoms;
}

std::string action_text(const tamp::Signature& signature, int action) {
  const auto& a = signature.actions.at(static_cast<std::size_t>(action));
  std::string out = "(" + a.name;
  for (std::size_t k = 0; k < a.parameter_types.size(); ++k)
    out += fmt::format(" ?x{}", k + 1);
  return out + ")";
}

}  // namespace

std::string demonstration_needed(const tamp::Signature& signature, const PreconditionAtom& atom) {
  return fmt::format("a demonstration of {} in which {} is false",
                     action_text(signature, atom.action), to_string(signature, atom.atom));
}

std::vector<PreconditionRecord> precondition_records(const DomainBuilder& builder,
                                                     const DomainSet& set,
                                                     const RefinementReport& report) {
  const tamp::Signature& sig = builder.signature();
  std::vector<PreconditionRecord> out;
  for (const int a : set.actions()) {
    if (builder.instance_count(a) == 0)
      continue;
    const std::string& name = sig.actions.at(static_cast<std::size_t>(a)).name;
    for (const LiftedAtom& l : builder.precondition(a)) {
      // A dropped atom is reported even when contraction took its predicate out afterwards.
      if (!set.contains_predicate(l.predicate) &&
          !find_atom(report.dropped, PreconditionAtom{a, l}))
        continue;
      PreconditionRecord r;
      r.atom = {a, l};
      r.steps = builder.provenance(r.atom);
      if (const auto* d = find_atom(report.dropped, r.atom)) {
        r.kept = false;
        r.reason = fmt::format(
            "dropped: a coincidence of the demonstrations; with it, validation problem {} has no "
            "task plan (plausibility {:.3f}){}",
            d->problem, d->plausibility,
            set.contains_predicate(l.predicate) ? ""
                                                : "; the contraction then removed its predicate");
      } else if (const auto* n = find_atom(report.needed, r.atom)) {
        r.reason = "kept: needed; without it the world refused a step: " + n->refusal;
      } else if (!report.ran) {
        r.reason = "kept: it held before every demonstrated " + name;
      } else if (builder.deletes(r.atom)) {
        r.reason = "kept: " + name + " makes it false (an effect, not a coincidence)";
      } else {
        r.reason = "kept: it held before every demonstrated " + name +
                   ", and the validation problems have task plans with it";
      }
      out.push_back(std::move(r));
    }
  }
  return out;
}

Refiner::Refiner(const DomainBuilder& builder, Tester& tester, RefineOptions options, TestFn test,
                 BudgetCheck check_budget)
    : builder_(builder),
      tester_(tester),
      options_(std::move(options)),
      test_(std::move(test)),
      check_budget_(std::move(check_budget)) {}

double Refiner::plausibility(const PreconditionAtom& atom) const {
  return options_.prior ? options_.prior->plausibility(atom) : 0.5;
}

bool Refiner::tried(const DomainSet& set) const {
  return std::find(tried_.begin(), tried_.end(), set) != tried_.end();
}

bool Refiner::should_refine(const DomainSet& set, const TestOutcome& outcome) {
  if (outcome.solved || !outcome.no_plan || outcome.failed_problem < 0 || tried(set))
    return false;
  DomainSet every_action = set;
  const int actions = static_cast<int>(builder_.signature().actions.size());
  for (int a = 0; a < actions; ++a)
    if (builder_.instance_count(a) > 0)
      every_action.insert(Element::action(a));
  if (every_action == set)
    return true;  // the test's own planner call proved it
  check_budget_();
  ++report_.planner_calls;
  return tester_.plannable(builder_.build(every_action).domain, outcome.failed_problem) ==
         Tester::Plannable::kNo;
}

int Refiner::first_unplannable(const DomainSet& set, const std::vector<PreconditionAtom>& dropped) {
  const pddl::Domain domain = builder_.build(set, dropped).domain;
  const int n = tester_.problem_count();
  for (int k = 0; k < n; ++k) {
    const int i = (hint_ + k) % n;
    check_budget_();
    ++report_.planner_calls;
    if (tester_.plannable(domain, i) != Tester::Plannable::kYes) {
      hint_ = i;
      return i;
    }
  }
  return -1;
}

std::vector<PreconditionAtom> Refiner::candidates(const DomainSet& set) const {
  std::vector<PreconditionAtom> out;
  for (const int a : set.actions())
    for (const LiftedAtom& l : builder_.precondition(a))
      if (set.contains_predicate(l.predicate) && !builder_.deletes({a, l}))
        out.push_back({a, l});
  return out;
}

bool Refiner::plannable_without_candidates(const DomainSet& set) {
  std::vector<PreconditionAtom> open;
  for (const PreconditionAtom& c : candidates(set))
    if (set.predicates() != needed_predicates_ || !find_atom(needed_, c))
      open.push_back(c);
  return first_unplannable(set, open) < 0;
}

std::optional<int> Refiner::action_that_unblocks(const DomainSet& set,
                                                 std::span<const Element> later) {
  if (!lacks_an_action_ || !tried(set))
    return std::nullopt;
  for (const Element e : later)
    if (!e.is_predicate() && !set.contains(e) && builder_.instance_count(e.index) > 0 &&
        plannable_without_candidates(set.with(e)))
      return e.index;
  return std::nullopt;
}

std::optional<std::vector<PreconditionAtom>> Refiner::refine(const DomainSet& set) {
  const tamp::Signature& sig = builder_.signature();
  tried_.push_back(set);
  report_.ran = true;
  ++report_.attempts;
  lacks_an_action_ = false;
  const std::vector<PreconditionAtom> candidates = this->candidates(set);

  // What the world showed to be needed holds while the predicates stay the same: a predicate
  // added since may be what the refused step really lacked.
  if (set.predicates() != needed_predicates_) {
    needed_.clear();
    needed_predicates_ = set.predicates();
  }
  std::vector<NeededPrecondition>& needed = needed_;
  std::vector<BlockingPrecondition> blocking;
  const auto fail = [&](std::string why) -> std::optional<std::vector<PreconditionAtom>> {
    report_.failure = std::move(why);
    report_.needed = needed;
    for (const NeededPrecondition& n : needed) {
      auto it = std::find_if(blocking.begin(), blocking.end(),
                             [&](const BlockingPrecondition& b) { return b.atom == n.atom; });
      if (it == blocking.end())
        blocking.push_back({n.atom, n.plausibility, "", n.refusal});
      else
        it->needed = n.refusal;
    }
    if (!blocking.empty())
      report_.blocking = std::move(blocking);
    return std::nullopt;
  };

  while (true) {
    std::vector<PreconditionAtom> open;
    for (const PreconditionAtom& c : candidates)
      if (!find_atom(needed, c))
        open.push_back(c);
    if (open.empty()) {
      lacks_an_action_ = needed.empty();  // D itself has no plan (the trigger): as at step 2
      return fail(needed.empty()
                      ? "no precondition atom of the domain can be dropped (every one is made "
                        "false by its action)"
                      : "every precondition atom that blocks the validation problems is needed: "
                        "the world refused a step without it");
    }
    if (const int p = first_unplannable(set, open); p >= 0) {
      lacks_an_action_ = true;
      return fail(fmt::format(
          "validation problem {} has no task plan even without all {} precondition atom(s) "
          "that their actions keep true, so none of them is what blocks it",
          tester_.problem_name(p), open.size()));
    }
    // The deletion filter, most plausible first.
    std::vector<std::pair<double, PreconditionAtom>> order;
    for (const PreconditionAtom& c : open)
      order.emplace_back(plausibility(c), c);
    std::stable_sort(order.begin(), order.end(),
                     [](const auto& x, const auto& y) { return x.first > y.first; });
    std::vector<PreconditionAtom> drop = open;
    std::map<PreconditionAtom, std::string> blocked_problem;
    for (const auto& [u, c] : order) {
      std::vector<PreconditionAtom> trial = without(drop, c);
      if (const int p = first_unplannable(set, trial); p >= 0)
        blocked_problem[c] = tester_.problem_name(p);
      else
        drop = std::move(trial);
    }
    blocking.clear();
    for (const PreconditionAtom& c : drop)
      blocking.push_back({c, plausibility(c), blocked_problem[c], ""});

    std::string change;
    for (const PreconditionAtom& c : drop)
      change += (change.empty() ? "" : ", ") + ("-precondition " + to_string(sig, c));
    const TestOutcome outcome = test_(set, drop, change);
    if (outcome.solved) {
      report_.dropped.clear();
      for (const PreconditionAtom& c : drop)
        report_.dropped.push_back({c, plausibility(c), blocked_problem[c]});
      report_.needed = needed;
      report_.blocking.clear();
      report_.failure.clear();
      return drop;
    }
    if (!outcome.refused)
      return fail("the refined domain fails the validation problems: " + outcome.failure);
    const RefusedStep& refused = *outcome.refused;
    const std::optional<int> action = sig.find_action(refused.action);
    std::vector<PreconditionAtom> blamed;
    for (const PreconditionAtom& c : drop) {
      if (!action || c.action != *action)
        continue;
      const bool fits = std::all_of(c.atom.params.begin(), c.atom.params.end(), [&](int k) {
        return k >= 0 && static_cast<std::size_t>(k) < refused.args.size();
      });
      if (fits && !refused.state.count(ground(sig, c.atom, refused.args)))
        blamed.push_back(c);
    }
    if (blamed.empty()) {
      return fail(
          "the world refused a step of the refined domain, and no dropped atom is false there: " +
          outcome.failure);
    }
    for (const PreconditionAtom& c : blamed)
      needed.push_back({c, plausibility(c), outcome.failure});
  }
}

Json to_json(const tamp::Signature& signature, const RefinementReport& report) {
  const auto base = [&](const PreconditionAtom& a, double plausibility) {
    return Json{{"action", signature.actions.at(static_cast<std::size_t>(a.action)).name},
                {"atom", to_string(signature, a.atom)},
                {"plausibility", plausibility}};
  };
  Json j = {{"ran", report.ran},
            {"attempts", report.attempts},
            {"planner_calls", report.planner_calls},
            {"failure", report.failure},
            {"dropped", Json::array()},
            {"needed", Json::array()},
            {"blocking", Json::array()}};
  for (const DroppedPrecondition& d : report.dropped) {
    Json e = base(d.atom, d.plausibility);
    e["problem"] = d.problem;
    j["dropped"].push_back(std::move(e));
  }
  for (const NeededPrecondition& n : report.needed) {
    Json e = base(n.atom, n.plausibility);
    e["refusal"] = n.refusal;
    j["needed"].push_back(std::move(e));
  }
  for (const BlockingPrecondition& b : report.blocking) {
    Json e = base(b.atom, b.plausibility);
    e["problem"] = b.problem;
    e["needed"] = b.needed;
    e["demonstration_needed"] = demonstration_needed(signature, b.atom);
    j["blocking"].push_back(std::move(e));
  }
  return j;
}

}  // namespace di::inference
