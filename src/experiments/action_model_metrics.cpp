#include "experiments/action_model_metrics.h"

#include <algorithm>
#include <map>
#include <set>

#include <fmt/format.h>

#include "core/error.h"
#include "pddl/parser.h"
#include "pddl/validator.h"
#include "pddl/writer.h"
#include "planner/task.h"

namespace di::experiments {

namespace {

using pddl::State;

// An operator's name as AMLGym matches it: '_' and '-' alike.
std::string operator_key(std::string name) {
  std::replace(name.begin(), name.end(), '_', '-');
  return name;
}

// A lifted literal's atom over parameter positions and constants, e.g. "on(?0,?1)".
std::string atom_key(const pddl::Domain& domain, const pddl::Atom& atom) {
  std::string out = atom.predicate == pddl::kEquality
                        ? std::string("=")
                        : domain.predicates.at(static_cast<std::size_t>(atom.predicate)).name;
  out += "(";
  for (std::size_t i = 0; i < atom.args.size(); ++i) {
    const pddl::Term& t = atom.args[i];
    if (i > 0)
      out += ",";
    out += t.is_parameter() ? fmt::format("?{}", t.index)
                            : domain.constants.at(static_cast<std::size_t>(t.index)).name;
  }
  return out + ")";
}

std::array<std::set<std::string>, 4> parts_of(const pddl::Domain& domain,
                                              const pddl::Action* action) {
  std::array<std::set<std::string>, 4> out;
  if (!action)
    return out;
  for (const pddl::Literal& l : action->precondition)
    out[l.positive ? 0 : 1].insert(atom_key(domain, l.atom));
  for (const pddl::Atom& a : action->add_effects)
    out[2].insert(atom_key(domain, a));
  for (const pddl::Atom& a : action->delete_effects)
    out[3].insert(atom_key(domain, a));
  return out;
}

double mean(const std::vector<double>& v) {
  double sum = 0;
  for (double x : v)
    sum += x;
  return v.empty() ? 1.0 : sum / static_cast<double>(v.size());
}

std::optional<double> mean_of_defined(const std::vector<std::optional<double>>& v) {
  double sum = 0;
  int n = 0;
  for (const auto& x : v) {
    if (x) {
      sum += *x;
      ++n;
    }
  }
  if (n == 0)
    return std::nullopt;
  return sum / n;
}

std::optional<double> ratio(int num, int den) {
  if (den == 0)
    return std::nullopt;
  return static_cast<double>(num) / den;
}

// Reference ids to the learned domain's, by name; the learned view of the reference's problem.
class Translation {
 public:
  Translation(const pddl::Domain& learned, const pddl::Domain& reference,
              const pddl::Problem& problem)
      : learned_(learned) {
    for (const pddl::Predicate& p : reference.predicates) {
      const auto id = learned.find_predicate(p.name);
      if (id && learned.predicates[static_cast<std::size_t>(*id)].arity() != p.arity())
        throw InputError(fmt::format(
            "the learned domain's predicate '{}' takes {} arguments, the "
            "reference's {}",
            p.name, learned.predicates[static_cast<std::size_t>(*id)].arity(), p.arity()));
      predicate_.push_back(id ? *id : -1);
    }
    for (const pddl::Predicate& p : learned.predicates) {
      const auto id = reference.find_predicate(p.name);
      if (!id)
        throw InputError(
            fmt::format("the learned domain's predicate '{}' is not in the reference", p.name));
      back_.push_back(*id);
    }
    for (const pddl::Action& a : reference.actions) {
      std::optional<pddl::ActionId> found;
      for (std::size_t i = 0; i < learned.actions.size(); ++i)
        if (operator_key(learned.actions[i].name) == operator_key(a.name))
          found = static_cast<pddl::ActionId>(i);
      action_.push_back(found);
    }
    learned_problem_.name = problem.name;
    learned_problem_.domain_name = learned.name;
    auto learned_type = [&](pddl::TypeId t) {
      const std::string& name = reference.types.at(static_cast<std::size_t>(t)).name;
      const auto id = learned.find_type(name);
      if (!id)
        throw InputError(fmt::format("the learned domain lacks the reference's type '{}'", name));
      return *id;
    };
    // The reference's constants the learned domain lacks become objects of the problem.
    for (std::size_t k = 0; k < reference.constants.size(); ++k)
      if (!learned.find_constant(reference.constants[k].name))
        learned_problem_.objects.push_back(
            {reference.constants[k].name, learned_type(reference.constants[k].type)});
    for (const pddl::Object& o : problem.objects)
      learned_problem_.objects.push_back({o.name, learned_type(o.type)});
    const int n = pddl::object_count(reference, problem);
    for (pddl::ObjectId o = 0; o < n; ++o) {
      const auto id =
          pddl::find_object(learned, learned_problem_, pddl::object_at(reference, problem, o).name);
      object_.push_back(*id);
    }
    const int m = pddl::object_count(learned, learned_problem_);
    object_back_.assign(static_cast<std::size_t>(m), -1);
    for (std::size_t o = 0; o < object_.size(); ++o)
      object_back_[static_cast<std::size_t>(object_[o])] = static_cast<pddl::ObjectId>(o);
  }

  const pddl::Problem& learned_problem() const { return learned_problem_; }

  // The learned domain's view of a reference state: atoms over predicates it lacks are unseen.
  State to_learned(const State& state) const {
    State out;
    for (const pddl::GroundAtom& a : state) {
      const int p = predicate_[static_cast<std::size_t>(a.predicate)];
      if (p < 0)
        continue;
      pddl::GroundAtom g{p, {}};
      for (const pddl::ObjectId o : a.args)
        g.args.push_back(object_[static_cast<std::size_t>(o)]);
      out.insert(std::move(g));
    }
    return out;
  }

  // A learned successor in the reference's terms; `before` supplies the atoms the learned domain
  // cannot see (they stay as they were).
  State to_reference(const State& learned_state, const State& before) const {
    State out;
    for (const pddl::GroundAtom& a : before)
      if (predicate_[static_cast<std::size_t>(a.predicate)] < 0)
        out.insert(a);
    for (const pddl::GroundAtom& a : learned_state) {
      pddl::GroundAtom g{back_[static_cast<std::size_t>(a.predicate)], {}};
      for (const pddl::ObjectId o : a.args) {
        const pddl::ObjectId r = object_back_[static_cast<std::size_t>(o)];
        if (r < 0)  // a constant of the learned domain only: no reference atom can mention it
          throw InputError("the learned domain mentions a constant the reference lacks");
        g.args.push_back(r);
      }
      out.insert(std::move(g));
    }
    return out;
  }

  // The learned step of a reference step, when the learned domain has its operator and the
  // arguments fit its parameters' types.
  std::optional<pddl::PlanStep> to_learned(const pddl::PlanStep& step) const {
    const auto a = action_[static_cast<std::size_t>(step.action)];
    if (!a)
      return std::nullopt;
    const pddl::Action& action = learned_.actions[static_cast<std::size_t>(*a)];
    if (action.parameters.size() != step.args.size())
      return std::nullopt;
    pddl::PlanStep out{*a, {}};
    for (std::size_t i = 0; i < step.args.size(); ++i) {
      const pddl::ObjectId o = object_[static_cast<std::size_t>(step.args[i])];
      if (!learned_.fits(pddl::object_at(learned_, learned_problem_, o).type,
                         action.parameters[i].types))
        return std::nullopt;
      out.args.push_back(o);
    }
    return out;
  }

 private:
  const pddl::Domain& learned_;
  pddl::Problem learned_problem_;
  std::vector<int> predicate_;  // reference predicate -> learned, -1 when absent
  std::vector<int> back_;       // learned predicate -> reference
  std::vector<std::optional<pddl::ActionId>> action_;
  std::vector<pddl::ObjectId> object_;       // reference object -> learned
  std::vector<pddl::ObjectId> object_back_;  // learned object -> reference, -1 when absent
};

// tarski's LP grounding, which AMLGym's candidates come from, ignores negated atoms other than
// equality.
pddl::Domain without_negative_atoms(pddl::Domain domain) {
  for (pddl::Action& a : domain.actions)
    std::erase_if(a.precondition, [](const pddl::Literal& l) {
      return !l.positive && l.atom.predicate != pddl::kEquality;
    });
  return domain;
}

bool applicable(const pddl::Domain& domain, const State& state, const pddl::PlanStep& step) {
  return !pddl::false_precondition(domain, state, step);
}

Counts effect_counts(const State& before, const State& learned, const State& reference) {
  Counts c;
  // The literals the learned successor changes: atoms it makes true, atoms it makes false.
  for (const pddl::GroundAtom& a : learned)
    if (before.count(a) == 0)
      (reference.count(a) > 0 ? c.tp : c.fp)++;
  for (const pddl::GroundAtom& a : before)
    if (learned.count(a) == 0)
      (reference.count(a) > 0 ? c.fp : c.tp)++;
  // The literals it leaves as they were that the reference changes.
  for (const pddl::GroundAtom& a : before)
    if (learned.count(a) > 0 && reference.count(a) == 0)
      ++c.fn;
  for (const pddl::GroundAtom& a : reference)
    if (before.count(a) == 0 && learned.count(a) == 0)
      ++c.fn;
  return c;
}

PredictionSummary summarise(const std::vector<Counts>& per_operator) {
  std::vector<std::optional<double>> precisions, recalls;
  Counts all;
  for (const Counts& c : per_operator) {
    const PrecisionRecall pr = precision_recall(c);
    precisions.push_back(pr.precision);
    recalls.push_back(pr.recall);
    all += c;
  }
  return {mean_of_defined(precisions), mean_of_defined(recalls), ratio(all.tp, all.tp + all.fp),
          ratio(all.tp, all.tp + all.fn)};
}

Json optional_json(const std::optional<double>& x) {
  return x ? Json(*x) : Json(nullptr);
}

Json to_json(const PredictionSummary& s) {
  return {{"avg_precision", optional_json(s.avg_precision)},
          {"avg_recall", optional_json(s.avg_recall)},
          {"overall_precision", optional_json(s.overall_precision)},
          {"overall_recall", optional_json(s.overall_recall)}};
}

Json to_json(const Counts& c) {
  const PrecisionRecall pr = precision_recall(c);
  return {{"tp", c.tp},
          {"fp", c.fp},
          {"fn", c.fn},
          {"precision", optional_json(pr.precision)},
          {"recall", optional_json(pr.recall)}};
}

}  // namespace

SyntacticMetrics syntactic_metrics(const pddl::Domain& learned, const pddl::Domain& reference) {
  SyntacticMetrics out;
  std::array<std::vector<double>, 4> precisions, recalls;
  std::vector<double> overall_precisions, overall_recalls;
  for (const pddl::Action& ref : reference.actions) {
    const pddl::Action* mine = nullptr;
    for (const pddl::Action& a : learned.actions)
      if (operator_key(a.name) == operator_key(ref.name))
        mine = &a;
    OperatorSyntax op;
    op.name = ref.name;
    op.learned = mine != nullptr;
    const auto want = parts_of(reference, &ref);
    const auto got = parts_of(learned, mine);
    Counts all;
    for (std::size_t k = 0; k < 4; ++k) {
      Counts& c = op.parts[k];
      for (const std::string& l : got[k])
        (want[k].count(l) > 0 ? c.tp : c.fp)++;
      for (const std::string& l : want[k])
        if (got[k].count(l) == 0)
          ++c.fn;
      op.precision[k] = c.tp + c.fp > 0 ? static_cast<double>(c.tp) / (c.tp + c.fp) : 1.0;
      op.recall[k] = c.tp + c.fn > 0 ? static_cast<double>(c.tp) / (c.tp + c.fn) : 1.0;
      precisions[k].push_back(op.precision[k]);
      recalls[k].push_back(op.recall[k]);
      all += c;
    }
    op.overall_precision =
        all.tp + all.fp > 0 ? static_cast<double>(all.tp) / (all.tp + all.fp) : 1;
    op.overall_recall = all.tp + all.fn > 0 ? static_cast<double>(all.tp) / (all.tp + all.fn) : 1;
    overall_precisions.push_back(op.overall_precision);
    overall_recalls.push_back(op.overall_recall);
    out.operators.push_back(std::move(op));
  }
  for (std::size_t k = 0; k < 4; ++k) {
    out.precision[k] = mean(precisions[k]);
    out.recall[k] = mean(recalls[k]);
  }
  out.overall_precision = mean(overall_precisions);
  out.overall_recall = mean(overall_recalls);
  return out;
}

PrecisionRecall precision_recall(const Counts& c) {
  PrecisionRecall out;
  if (c.tp + c.fp > 0)
    out.precision = static_cast<double>(c.tp) / (c.tp + c.fp);
  else if (c.fn > 0)
    out.precision = 1.0;
  if (c.tp + c.fn > 0)
    out.recall = static_cast<double>(c.tp) / (c.tp + c.fn);
  else if (c.fp > 0)
    out.recall = 1.0;
  return out;
}

PredictiveMetrics predictive_metrics(const pddl::Domain& learned, const pddl::Domain& reference,
                                     std::span<const ApplicabilityCase> cases) {
  PredictiveMetrics out;
  std::vector<Counts> applicability(reference.actions.size()), effects(reference.actions.size());
  const pddl::Domain relaxed = without_negative_atoms(reference);
  for (const ApplicabilityCase& c : cases) {
    const Translation tr(learned, reference, c.problem);
    const planner::GroundTask task = planner::ground(relaxed, c.problem);
    std::vector<pddl::PlanStep> candidates(task.operators.begin(), task.operators.end());
    std::vector<std::optional<pddl::PlanStep>> learned_candidates;
    for (const pddl::PlanStep& s : candidates)
      learned_candidates.push_back(tr.to_learned(s));
    auto count_applicability = [&](const State& state) {
      const State seen = tr.to_learned(state);
      for (std::size_t i = 0; i < candidates.size(); ++i) {
        const bool real = applicable(reference, state, candidates[i]);
        const bool predicted =
            learned_candidates[i] && applicable(learned, seen, *learned_candidates[i]);
        Counts& counts = applicability[static_cast<std::size_t>(candidates[i].action)];
        if (real && predicted)
          ++counts.tp;
        else if (predicted)
          ++counts.fp;
        else if (real)
          ++counts.fn;
      }
      ++out.states;
      out.candidates += static_cast<int>(candidates.size());
    };
    State state(c.trace.states.front().begin(), c.trace.states.front().end());
    count_applicability(state);
    for (std::size_t i = 0; i < c.trace.actions.size(); ++i) {
      const pddl::PlanStep& step = c.trace.actions[i];
      if (const auto g = pddl::false_precondition(reference, state, step)) {
        throw InputError(
            fmt::format("{}: action {} ({}) is not applicable in the reference "
                        "domain: {} is false",
                        c.name, i + 1, pddl::to_string(reference, c.problem, step),
                        pddl::to_string(reference, c.problem, *g)));
      }
      State next = state;
      pddl::apply(reference, next, step);
      const State seen = tr.to_learned(state);
      if (const auto mine = tr.to_learned(step); mine && applicable(learned, seen, *mine)) {
        State learned_next = seen;
        pddl::apply(learned, learned_next, *mine);
        effects[static_cast<std::size_t>(step.action)] +=
            effect_counts(state, tr.to_reference(learned_next, state), next);
      }
      state = std::move(next);
      count_applicability(state);
    }
    ++out.traces;
  }
  for (std::size_t a = 0; a < reference.actions.size(); ++a)
    out.operators.push_back({reference.actions[a].name, applicability[a], effects[a]});
  out.applicability = summarise(applicability);
  out.effects = summarise(effects);
  return out;
}

SolvingMetrics solving_metrics(const pddl::Domain& learned, const pddl::Domain& reference,
                               std::span<const std::string> problem_names,
                               std::span<const std::string> problem_texts,
                               const planner::Options& planner) {
  SolvingMetrics out;
  for (std::size_t i = 0; i < problem_texts.size(); ++i) {
    const pddl::Problem mine = pddl::parse_problem(problem_texts[i], learned, problem_names[i]);
    const pddl::Problem real = pddl::parse_problem(problem_texts[i], reference, problem_names[i]);
    ProblemOutcome o;
    o.name = problem_names[i];
    const planner::Result r = planner::solve(learned, mine, planner);
    if (r.solved()) {
      o.plan_length = static_cast<int>(r.plan.size());
      const pddl::Plan plan =
          pddl::parse_plan(pddl::write_plan(learned, mine, r.plan), reference, real, o.name);
      const pddl::ValidationResult v = pddl::validate(reference, real, plan);
      if (v.valid) {
        o.status = "solved";
        ++out.solved;
      } else {
        o.status = "false plan";
        o.detail = v.describe(reference, real, plan);
        ++out.false_plans;
      }
    } else if (r.status == planner::Status::kUnsolvable) {
      o.status = "unsolvable";
      ++out.unsolvable;
    } else {
      o.status = "timed out";
      o.detail = planner::to_string(r.status);
      ++out.timed_out;
    }
    out.outcomes.push_back(std::move(o));
  }
  out.problems = static_cast<int>(problem_texts.size());
  if (out.problems > 0) {
    const double n = out.problems;
    out.solving_ratio = out.solved / n;
    out.false_plans_ratio = out.false_plans / n;
    out.unsolvable_ratio = out.unsolvable / n;
    out.timed_out_ratio = out.timed_out / n;
  }
  return out;
}

Json to_json(const SyntacticMetrics& m) {
  auto parts = [](const std::array<double, 4>& v) {
    Json j = Json::object();
    for (std::size_t k = 0; k < 4; ++k)
      j[kModelPartNames[k]] = v[k];
    return j;
  };
  Json ops = Json::array();
  for (const OperatorSyntax& op : m.operators) {
    Json counts = Json::object();
    for (std::size_t k = 0; k < 4; ++k)
      counts[kModelPartNames[k]] = {
          {"tp", op.parts[k].tp}, {"fp", op.parts[k].fp}, {"fn", op.parts[k].fn}};
    ops.push_back({{"name", op.name},
                   {"learned", op.learned},
                   {"counts", counts},
                   {"precision", parts(op.precision)},
                   {"recall", parts(op.recall)},
                   {"overall_precision", op.overall_precision},
                   {"overall_recall", op.overall_recall}});
  }
  return {{"precision", parts(m.precision)},
          {"recall", parts(m.recall)},
          {"overall_precision", m.overall_precision},
          {"overall_recall", m.overall_recall},
          {"operators", ops}};
}

Json to_json(const PredictiveMetrics& m) {
  Json ops = Json::array();
  for (const OperatorPrediction& op : m.operators)
    ops.push_back({{"name", op.name},
                   {"applicability", to_json(op.applicability)},
                   {"predicted_effects", to_json(op.effects)}});
  return {{"applicability", to_json(m.applicability)},
          {"predicted_effects", to_json(m.effects)},
          {"traces", m.traces},
          {"states", m.states},
          {"candidates", m.candidates},
          {"operators", ops}};
}

Json to_json(const SolvingMetrics& m) {
  Json outcomes = Json::array();
  for (const ProblemOutcome& o : m.outcomes)
    outcomes.push_back({{"problem", o.name},
                        {"status", o.status},
                        {"plan_length", o.plan_length},
                        {"detail", o.detail}});
  return {{"problems", m.problems},
          {"solved", m.solved},
          {"false_plans", m.false_plans},
          {"unsolvable", m.unsolvable},
          {"timed_out", m.timed_out},
          {"solving_ratio", m.solving_ratio},
          {"false_plans_ratio", m.false_plans_ratio},
          {"unsolvable_ratio", m.unsolvable_ratio},
          {"timed_out_ratio", m.timed_out_ratio},
          {"outcomes", outcomes}};
}

}  // namespace di::experiments
