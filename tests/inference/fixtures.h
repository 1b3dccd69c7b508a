// Shared fixtures of the inference tests: a blocksworld "physics" over a vocabulary with distractor
// predicates and actions, random problems, a demonstration recorded from a hand-written plan, and
// oracle-derived scores.
#pragma once

#include <algorithm>
#include <cmath>
#include <string>
#include <vector>

#include <fmt/format.h>

#include "core/rng.h"
#include "demo/logical.h"
#include "inference/domain_set.h"
#include "inference/scores.h"
#include "inference/symbolic_tester.h"
#include "pddl/parser.h"
#include "tamp/signature.h"

namespace di::inference::testing {

// The reference domain: 4-operator blocksworld plus distractors (painted, wet, heavy, near, hot;
// paint, dry, heat, push) that no blocksworld goal needs.
inline const char* kReferenceDomain = R"(
(define (domain bw-world)
  (:requirements :strips :typing)
  (:types block)
  (:predicates (on ?x - block ?y - block) (ontable ?x - block) (clear ?x - block)
               (holding ?x - block) (handempty)
               (painted ?x - block) (wet ?x - block) (heavy ?x - block)
               (near ?x - block ?y - block) (hot ?x - block))
  (:action pick-up :parameters (?x - block)
    :precondition (and (clear ?x) (ontable ?x) (handempty))
    :effect (and (not (ontable ?x)) (not (clear ?x)) (not (handempty)) (holding ?x)))
  (:action put-down :parameters (?x - block)
    :precondition (holding ?x)
    :effect (and (not (holding ?x)) (clear ?x) (handempty) (ontable ?x)))
  (:action stack :parameters (?x - block ?y - block)
    :precondition (and (holding ?x) (clear ?y))
    :effect (and (not (holding ?x)) (not (clear ?y)) (clear ?x) (handempty) (on ?x ?y)))
  (:action unstack :parameters (?x - block ?y - block)
    :precondition (and (on ?x ?y) (clear ?x) (handempty))
    :effect (and (holding ?x) (clear ?y) (not (clear ?x)) (not (handempty)) (not (on ?x ?y))))
  (:action paint :parameters (?x - block)
    :precondition (holding ?x)
    :effect (and (painted ?x) (wet ?x)))
  (:action dry :parameters (?x - block)
    :precondition (wet ?x)
    :effect (not (wet ?x)))
  (:action heat :parameters (?x - block)
    :precondition (and (ontable ?x) (clear ?x))
    :effect (hot ?x))
  (:action push :parameters (?x - block ?y - block)
    :precondition (and (near ?x ?y) (ontable ?x))
    :effect (and (near ?y ?x) (not (near ?x ?y)))))
)";

inline const std::vector<std::string> kOraclePredicates = {"on", "ontable", "clear", "holding",
                                                           "handempty"};
inline const std::vector<std::string> kOracleActions = {"pick-up", "put-down", "stack", "unstack"};

inline pddl::Domain reference_domain() {
  return pddl::parse_domain(kReferenceDomain, "world");
}

inline DomainSet oracle_set(const tamp::Signature& sig) {
  return DomainSet::from_names(sig, kOraclePredicates, kOracleActions);
}

// A random blocksworld state of n blocks b1..bn: towers from a random permutation.
inline std::vector<tamp::NamedAtom> random_towers(int n, Rng& rng) {
  std::vector<int> order(static_cast<std::size_t>(n));
  for (int i = 0; i < n; ++i)
    order[static_cast<std::size_t>(i)] = i + 1;
  for (int i = n - 1; i > 0; --i)
    std::swap(order[static_cast<std::size_t>(i)],
              order[static_cast<std::size_t>(rng.uniform_int(0, i))]);
  std::vector<tamp::NamedAtom> atoms;
  auto b = [](int i) { return fmt::format("b{}", i); };
  for (std::size_t i = 0; i < order.size(); ++i) {
    bool new_tower = i == 0 || rng.bernoulli(0.4);
    if (new_tower)
      atoms.push_back({"ontable", {b(order[i])}});
    else
      atoms.push_back({"on", {b(order[i]), b(order[i - 1])}});
  }
  return atoms;
}

// A random problem: random towers to random towers, with random static distractor facts.
inline LogicalProblem random_problem(const std::string& name, int n, Rng& rng) {
  LogicalProblem p;
  p.name = name;
  for (int i = 1; i <= n; ++i)
    p.objects.push_back({fmt::format("b{}", i), "block"});
  auto start = random_towers(n, rng);
  p.initial.insert(start.begin(), start.end());
  std::vector<bool> covered(static_cast<std::size_t>(n + 1), false);
  for (const auto& a : start)
    if (a.predicate == "on")
      covered[static_cast<std::size_t>(std::stoi(a.args[1].substr(1)))] = true;
  for (int i = 1; i <= n; ++i) {
    if (!covered[static_cast<std::size_t>(i)])
      p.initial.insert({"clear", {fmt::format("b{}", i)}});
    if (rng.bernoulli(0.5))
      p.initial.insert({"heavy", {fmt::format("b{}", i)}});
    if (rng.bernoulli(0.3))
      p.initial.insert({"hot", {fmt::format("b{}", i)}});
    int j = static_cast<int>(rng.uniform_int(1, n));
    if (j != i && rng.bernoulli(0.5))
      p.initial.insert({"near", {fmt::format("b{}", i), fmt::format("b{}", j)}});
  }
  p.initial.insert({"handempty", {}});
  std::vector<tamp::NamedAtom> goal;
  do {
    goal = random_towers(n, rng);
  } while (std::all_of(goal.begin(), goal.end(),
                       [&](const tamp::NamedAtom& a) { return p.initial.count(a) > 0; }));
  p.goal = goal;
  return p;
}

inline std::vector<LogicalProblem> random_problems(const std::string& prefix, int count,
                                                   int min_blocks, int max_blocks,
                                                   std::uint64_t seed) {
  Rng rng(seed);
  std::vector<LogicalProblem> out;
  for (int i = 0; i < count; ++i) {
    int n = static_cast<int>(rng.uniform_int(min_blocks, max_blocks));
    out.push_back(random_problem(fmt::format("{}-{}", prefix, i + 1), n, rng));
  }
  return out;
}

// The demonstration: a tower of three rebuilt onto b4 by a hand-written plan that uses all four
// blocksworld actions, stacks and unstacks both on and off the table (one demonstration must vary
// what it can, or the intersection keeps accidents like "the lower block is on the table"), and
// paints b1 on the way: a step the task does not need, as in a human demonstration.
inline const char* kDemoProblem = R"(
(define (problem demo) (:domain bw-world)
  (:objects b1 b2 b3 b4 - block)
  (:init (ontable b1) (on b2 b1) (on b3 b2) (clear b3) (ontable b4) (clear b4) (handempty)
         (heavy b4) (near b1 b3) (near b4 b2))
  (:goal (and (on b3 b1) (on b1 b2) (on b2 b4) (ontable b4))))
)";
inline const char* kDemoPlan = R"(
(unstack b3 b2)
(put-down b3)
(unstack b2 b1)
(stack b2 b4)
(pick-up b1)
(paint b1)
(stack b1 b2)
(pick-up b3)
(stack b3 b1)
)";

inline demo::LogicalTrajectory demonstration(const pddl::Domain& world) {
  pddl::Problem problem = pddl::parse_problem(kDemoProblem, world, "demo");
  pddl::Plan plan = pddl::parse_plan(kDemoPlan, world, problem, "demo-plan");
  return record_trajectory(world, problem, plan);
}

// Oracle-derived scores: `high` for the oracle's elements, `low` for the rest, plus Gaussian
// noise of `sigma`, clamped to [0.01, 0.99].
inline Scores oracle_scores(const tamp::Signature& sig, double high, double low, double sigma,
                            std::uint64_t seed) {
  return scores_around(sig, oracle_set(sig), high, low, sigma, seed);
}

inline void set_score(const tamp::Signature& sig, Scores& s, const std::string& name, double u) {
  if (auto p = sig.find_predicate(name))
    s.predicates[static_cast<std::size_t>(*p)] = u;
  else
    s.actions.at(static_cast<std::size_t>(*sig.find_action(name))) = u;
}

}  // namespace di::inference::testing
