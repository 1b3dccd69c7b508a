#include "inference/search.h"

#include <algorithm>
#include <optional>
#include <stdexcept>
#include <utility>

#include <fmt/format.h>

#include "core/error.h"
#include "core/rng.h"
#include "core/timer.h"

namespace di::inference {

namespace {

struct BudgetExhausted {
  std::string reason;
};

double success_rate(const TestOutcome& o, int problems) {
  return problems == 0 ? 1.0 : static_cast<double>(o.problems_solved) / problems;
}

class Run {
 public:
  Run(const DomainBuilder& builder, Tester& tester, const SearchOptions& options)
      : builder_(builder),
        tester_(tester),
        options_(options),
        deadline_(Deadline::after_seconds(options.budget.time_s)) {
    result.method = options.method;
  }

  const DomainBuilder& builder() const { return builder_; }
  Tester& tester() { return tester_; }
  const tamp::Signature& signature() const { return builder_.signature(); }
  int problem_count() const { return tester_.problem_count(); }
  std::vector<std::string> goal_predicates() const { return tester_.goal_predicates(); }

  // plan(D, Q_v) for `set`; throws BudgetExhausted, before testing, when a budget is used up.
  TestOutcome test(const DomainSet& set, const std::string& stage, const std::string& change,
                   const TestOptions& test_options = {}) {
    return test(set, dropped, stage, change, test_options);
  }
  TestOutcome test(const DomainSet& set, const std::vector<PreconditionAtom>& dropped,
                   const std::string& stage, const std::string& change,
                   const TestOptions& test_options = {}) {
    const Budget& b = options_.budget;
    if (b.max_tests >= 0 && result.tests >= b.max_tests)
      throw BudgetExhausted{"max tests"};
    if (b.max_motion_queries >= 0 && result.motion_queries >= b.max_motion_queries)
      throw BudgetExhausted{"max motion queries"};
    check_time();
    BuiltDomain built = builder_.build(set, dropped);
    TestOptions with_deadline = test_options;
    with_deadline.deadline = deadline_;
    TestOutcome o = tester_.test(set, built.domain, with_deadline);
    ++result.tests;
    result.motion_queries += o.motion_queries;
    result.memoized_motion_queries += o.memoized_motion_queries;
    result.planner_calls += o.planner_calls;
    result.repeated_plans += o.repeated_plans;
    if (o.limit_hit && !o.solved)
      ++result.limited_tests;
    result.trace.push_back(TraceEntry{stage, change, set, dropped, o, result.motion_queries,
                                      result.planner_calls, clock_.seconds()});
    if (options_.on_test)
      options_.on_test(result.trace.back());
    if (o.timed_out)
      throw BudgetExhausted{expired_reason()};  // this test's answer is unknown: its costs count
    return o;
  }

  // Throws BudgetExhausted once the wall-time budget has passed (or a stop was requested).
  void check_time() const {
    if (deadline_.expired())
      throw BudgetExhausted{expired_reason()};
  }

  // Why the deadline passed: the budget's time, or a request to stop (core/timer.h).
  static std::string expired_reason() {
    return interruption_signal() != 0 ? "interrupted" : "time limit";
  }

  std::string plus(Element e) const { return "+" + describe(signature(), e); }
  std::string minus(Element e) const { return "-" + describe(signature(), e); }

  // The contraction stage: D_optm = d; try removing each element in `order` once. Taking a
  // predicate out may loosen preconditions: that test also runs the plans only the looser domain
  // admits (TestOptions::loosened_from).
  void contract(DomainSet d, const std::vector<Element>& order) {
    current = d;
    current_solved = true;
    for (Element e : order) {
      if (!current.contains(e))
        continue;
      DomainSet perturbed = current.without(e);
      std::optional<BuiltDomain> tighter;
      TestOptions test_options;
      if (e.is_predicate()) {
        tighter = builder_.build(current, dropped);
        test_options.loosened_from = &tighter->domain;
      }
      if (test(perturbed, "contract", minus(e), test_options).solved)
        current = std::move(perturbed);
    }
  }

  SearchResult finish() {
    result.domain_set = current;
    result.solved = current_solved;
    result.size = current.size();
    if (refiner)
      result.refinement = refiner->report();
    if (!current_solved)
      dropped.clear();  // a failed search's domain is the one the demonstrations give
    BuiltDomain built = builder_.build(current, dropped);
    result.preconditions = precondition_records(builder_, current, result.refinement);
    result.domain = std::move(built.domain);
    result.unbuilt_actions = std::move(built.unbuilt_actions);
    result.free_parameters = std::move(built.free_parameters);
    result.time_s = clock_.seconds();
    return std::move(result);
  }

  SearchResult result;
  DomainSet current;  // the best domain set so far
  bool current_solved = false;
  // Precondition atoms left out of every domain tested (the refinement's, once it has found them).
  std::vector<PreconditionAtom> dropped;
  std::optional<Refiner> refiner;  // kOurs with refinement

 private:
  const DomainBuilder& builder_;
  Tester& tester_;
  const SearchOptions& options_;
  Deadline deadline_;
  Stopwatch clock_;
};

void run_ours(Run& run, const Scores& scores, const RefineOptions& refine) {
  const tamp::Signature& sig = run.signature();
  DomainSet d = top_domain_set(sig, scores);
  const GoalSupport support = goal_support(run.builder(), scores, d, run.goal_predicates());
  for (Element e : support.added)
    d.insert(e);
  run.result.goal_support = support.added;
  std::vector<Element> priority = priority_list(sig, scores, d);
  // The goal predicates are never tried for removal: without one, no problem of Q_v can be stated.
  DomainSet removable = d;
  for (Element e : support.predicates)
    removable.erase(e);
  std::vector<Element> element_list = by_descending_score(sig, scores, removable.elements());
  std::optional<Refiner>& refiner = run.refiner;
  if (refine.enabled) {
    refiner.emplace(
        run.builder(), run.tester(), refine,
        [&run](const DomainSet& set, const std::vector<PreconditionAtom>& dropped,
               const std::string& change) { return run.test(set, dropped, "refine", change); },
        [&run] { run.check_time(); });
  }
  // Refinement at d; on success its dropped atoms hold for the rest of the search.
  const auto refined = [&](const DomainSet& set) {
    std::optional<std::vector<PreconditionAtom>> found = refiner->refine(set);
    if (found)
      run.dropped = std::move(*found);
    return found.has_value();
  };
  // A domain of the expansion is tested with the plans that the expansion's last domain (every
  // element still to come added) rejects: a solve that relies on a precondition D lacks yet.
  std::size_t next = 0;
  const auto expansion_test = [&](const std::string& stage, const std::string& change) {
    DomainSet last = d;
    for (std::size_t k = next; k < priority.size(); ++k)
      last.insert(priority[k]);
    const BuiltDomain tighter = run.builder().build(last, run.dropped);
    TestOptions test_options;
    test_options.loosened_from = &tighter.domain;
    return run.test(d, stage, change, test_options);
  };
  run.current = d;
  TestOutcome outcome = expansion_test("initial", "");
  while (!outcome.solved) {
    if (refiner && refiner->should_refine(d, outcome) && refined(d))
      break;
    if (next == priority.size()) {
      // Algorithm 1 has failed: a last attempt on the fullest domain before giving up.
      if (refiner && !refiner->tried(d) && refined(d))
        break;
      run.result.failure = "the priority list ran out: no domain set tried solves Q_v";
      if (refiner && refiner->report().ran)
        run.result.failure += "; precondition refinement: " + refiner->report().failure;
      return;
    }
    // Bound to fail without the refinement, and its attempt at d lacked an action: that action
    // comes next (refinement.h, Refiner::action_that_unblocks).
    if (refiner) {
      if (const std::optional<int> a =
              refiner->action_that_unblocks(d, std::span(priority).subspan(next))) {
        const auto it = std::find(priority.begin() + static_cast<std::ptrdiff_t>(next),
                                  priority.end(), Element::action(*a));
        std::rotate(priority.begin() + static_cast<std::ptrdiff_t>(next), it, it + 1);
      }
    }
    Element e = priority[next++];
    d.insert(e);
    run.current = d;
    outcome = expansion_test("expand", run.plus(e));
    element_list.push_back(e);
  }
  run.contract(d, element_list);
}

void run_contraction(Run& run, Rng& rng) {
  DomainSet d = DomainSet::full(run.signature());
  run.current = d;
  if (const TestOutcome o = run.test(d, "initial", ""); !o.solved) {
    // Not a proof that no subset does: over all of P, an action's precondition also keeps atoms
    // that held by coincidence in every demonstrated instance.
    run.result.failure =
        "the full domain P ∪ A does not solve Q_v, so contraction has no domain to start from: " +
        o.failure;
    return;
  }
  std::vector<Element> order = d.elements();
  rng.shuffle(std::span(order));
  run.contract(d, order);
}

void run_rib(Run& run, Rng& rng, double inclusion) {
  DomainSet d;
  for (Element e : all_elements(run.signature()))
    if (rng.bernoulli(inclusion))
      d.insert(e);
  run.current = d;
  bool solved = run.test(d, "initial", "").solved;
  while (!solved) {
    std::vector<Element> outside;
    for (Element e : all_elements(run.signature()))
      if (!d.contains(e))
        outside.push_back(e);
    if (outside.empty()) {
      run.result.failure = "the full domain P ∪ A does not solve Q_v";
      return;
    }
    Element e =
        outside[static_cast<std::size_t>(rng.uniform_int(0, static_cast<int>(outside.size()) - 1))];
    d.insert(e);
    run.current = d;
    solved = run.test(d, "expand", run.plus(e)).solved;
  }
  std::vector<Element> order = d.elements();
  rng.shuffle(std::span(order));
  run.contract(d, order);
}

void run_hill_climbing(Run& run, Rng& rng, int plateau_moves) {
  const tamp::Signature& sig = run.signature();
  const TestOptions all{.stop_at_first_failure = false};
  DomainSet d;
  std::vector<Element> added;
  run.current = d;
  TestOutcome here = run.test(d, "initial", "", all);
  double rate = success_rate(here, run.problem_count());
  int plateau_left = plateau_moves;
  while (!here.solved) {
    std::vector<Element> candidates;
    for (Element e : all_elements(sig))
      if (!d.contains(e))
        candidates.push_back(e);
    std::sort(candidates.begin(), candidates.end(), [&](Element a, Element b) {
      const std::string &na = element_name(sig, a), &nb = element_name(sig, b);
      return na != nb ? na < nb : a < b;
    });
    if (candidates.empty()) {
      run.result.failure = "the full domain P ∪ A does not solve Q_v";
      return;
    }
    std::vector<std::pair<Element, TestOutcome>> best;
    double best_rate = -1;
    for (Element e : candidates) {
      TestOutcome o = run.test(d.with(e), "climb", run.plus(e), all);
      double r = success_rate(o, run.problem_count());
      if (r > best_rate) {
        best_rate = r;
        best.clear();
      }
      if (r == best_rate)
        best.emplace_back(e, o);
    }
    std::size_t pick = 0;
    if (best_rate < rate) {
      run.result.failure = fmt::format(
          "hill-climbing stopped at success rate {:.3f}: every single addition lowers it", rate);
      return;
    }
    if (best_rate == rate) {
      if (plateau_left == 0) {
        run.result.failure = fmt::format(
            "hill-climbing stopped at success rate {:.3f}: no single addition improves it", rate);
        return;
      }
      if (plateau_left > 0)
        --plateau_left;
      pick = static_cast<std::size_t>(rng.uniform_int(0, static_cast<int>(best.size()) - 1));
    }
    d.insert(best[pick].first);
    added.push_back(best[pick].first);
    here = best[pick].second;
    rate = best_rate;
    run.current = d;
    run.current_solved = here.solved;
  }
  run.contract(d, added);
}

}  // namespace

GoalSupport goal_support(const DomainBuilder& builder, const Scores& scores, const DomainSet& top,
                         const std::vector<std::string>& goal_predicates) {
  const tamp::Signature& sig = builder.signature();
  GoalSupport out;
  DomainSet d = top;
  for (const std::string& name : goal_predicates) {
    const std::optional<int> p = sig.find_predicate(name);
    if (!p)
      throw InputError(fmt::format(
          "the validation problems' goals use predicate '{}', which the vocabulary lacks", name));
    const Element e = Element::predicate(*p);
    out.predicates.push_back(e);
    if (!d.contains(e)) {
      d.insert(e);
      out.added.push_back(e);
    }
  }
  const int action_count = static_cast<int>(sig.actions.size());
  for (Element goal : out.predicates) {
    std::vector<Element> achievers;
    bool achieved = false;
    for (int a = 0; a < action_count && !achieved; ++a) {
      if (!builder.adds(a, goal.index))
        continue;
      achieved = d.contains(Element::action(a));
      achievers.push_back(Element::action(a));
    }
    if (achieved || achievers.empty())
      continue;
    const Element best = by_descending_score(sig, scores, std::move(achievers)).front();
    d.insert(best);
    out.added.push_back(best);
  }
  return out;
}

namespace {

// What runs each search method (search_methods.h names them): one row each.
struct MethodRunner {
  Method method;
  void (*run)(Run& run, const Scores* scores, Rng& rng, const SearchOptions& options);
};

const std::vector<MethodRunner>& method_runners() {
  static const std::vector<MethodRunner> rows = {
      {Method::kOurs, [](Run& run, const Scores* scores, Rng&,
                         const SearchOptions& options) { run_ours(run, *scores, options.refine); }},
      {Method::kRib,
       [](Run& run, const Scores*, Rng& rng, const SearchOptions& options) {
         run_rib(run, rng, options.rib_inclusion);
       }},
      {Method::kContraction,
       [](Run& run, const Scores*, Rng& rng, const SearchOptions&) { run_contraction(run, rng); }},
      {Method::kHillClimbing,
       [](Run& run, const Scores*, Rng& rng, const SearchOptions& options) {
         run_hill_climbing(run, rng, options.plateau_moves);
       }},
  };
  return rows;
}

}  // namespace

bool has_runner(Method method) {
  for (const MethodRunner& row : method_runners())
    if (row.method == method)
      return true;
  return false;
}

SearchResult search(const DomainBuilder& builder, const Scores* scores, Tester& tester,
                    const SearchOptions& options) {
  const MethodInfo& info = method_info(options.method);
  if (info.uses_scores && scores == nullptr)
    throw InputError(fmt::format("the '{}' search needs relevance scores", info.name));
  const auto runner =
      std::find_if(method_runners().begin(), method_runners().end(),
                   [&](const MethodRunner& row) { return row.method == options.method; });
  if (runner == method_runners().end())
    throw std::logic_error("a search method without a row in search.cpp's table of runners");
  Run run(builder, tester, options);
  Rng rng(options.seed);
  try {
    runner->run(run, scores, rng, options);
  } catch (const BudgetExhausted& b) {
    run.result.budget_exhausted = true;
    run.result.budget_reason = b.reason;
  }
  return run.finish();
}

Json to_json(const tamp::Signature& signature, const SearchResult& result) {
  Json j = Json::object();
  j["method"] = to_string(result.method);
  j["solved"] = result.solved;
  j["predicates"] = predicate_names(signature, result.domain_set);
  j["actions"] = action_names(signature, result.domain_set);
  j["goal_support"] = Json::array();
  for (Element e : result.goal_support)
    j["goal_support"].push_back(describe(signature, e));
  j["size"] = result.size;
  j["unbuilt_actions"] = result.unbuilt_actions;
  j["free_parameters"] = Json::array();
  for (const FreeParameter& f : result.free_parameters) {
    j["free_parameters"].push_back({{"action", f.action},
                                    {"parameter", fmt::format("?x{}", f.parameter + 1)},
                                    {"bound_in_demonstrations", f.bound_in_demonstrations}});
  }
  j["motion_queries"] = result.motion_queries;
  j["memoized_motion_queries"] = result.memoized_motion_queries;
  j["planner_calls"] = result.planner_calls;
  j["repeated_plans"] = result.repeated_plans;
  j["tests"] = result.tests;
  j["time_s"] = result.time_s;
  j["budget_exhausted"] = result.budget_exhausted;
  j["budget_reason"] = result.budget_reason;
  j["limited_tests"] = result.limited_tests;
  j["failure"] = result.failure;
  Json trace = Json::array();
  for (const TraceEntry& t : result.trace) {
    Json e = to_json(t.outcome);
    e["stage"] = t.stage;
    e["change"] = t.change;
    e["predicates"] = predicate_names(signature, t.set);
    e["actions"] = action_names(signature, t.set);
    e["dropped_preconditions"] = Json::array();
    for (const PreconditionAtom& a : t.dropped)
      e["dropped_preconditions"].push_back(to_string(signature, a));
    e["motion_queries_total"] = t.motion_queries_total;
    e["planner_calls_total"] = t.planner_calls_total;
    e["time_s"] = t.time_s;
    trace.push_back(std::move(e));
  }
  j["trace"] = std::move(trace);
  j["refinement"] = to_json(signature, result.refinement);
  Json preconditions = Json::array();
  for (const PreconditionRecord& r : result.preconditions) {
    Json steps = Json::array();
    for (const DemonstratedStep& d : r.steps)
      steps.push_back({{"demonstration", d.trajectory + 1},
                       {"step", d.step + 1},
                       {"action", d.action},
                       {"atom", d.atom}});
    preconditions.push_back({{"action", element_name(signature, Element::action(r.atom.action))},
                             {"atom", to_string(signature, r.atom.atom)},
                             {"kept", r.kept},
                             {"reason", r.reason},
                             {"steps", std::move(steps)}});
  }
  j["preconditions"] = std::move(preconditions);
  return j;
}

}  // namespace di::inference
