// AMLGym's metrics (experiments/action_model_metrics.h) on small hand-checked cases, and the
// benchmark on the sample in tests/data/amlgym (bench amlgym --dir tests/data/amlgym).
#include "experiments/amlgym_benchmark.h"

#include <gtest/gtest.h>

#include <filesystem>

#include "core/error.h"
#include "pddl/parser.h"

namespace di::experiments {
namespace {

constexpr const char* kReference =
    "(define (domain bw) (:requirements :strips :typing) (:types block)\n"
    " (:predicates (on ?x - block ?y - block) (ontable ?x - block) (clear ?x - block)"
    " (handempty) (holding ?x - block))\n"
    " (:action pick_up :parameters (?x - block)\n"
    "  :precondition (and (clear ?x) (ontable ?x) (handempty))\n"
    "  :effect (and (not (ontable ?x)) (not (clear ?x)) (not (handempty)) (holding ?x)))\n"
    " (:action put_down :parameters (?x - block)\n"
    "  :precondition (holding ?x)\n"
    "  :effect (and (not (holding ?x)) (clear ?x) (handempty) (ontable ?x))))\n";

// pick-up (AMLGym matches it with pick_up) misses (ontable ?x) and (not (handempty)), adds a
// needless (not (holding ?x)) and a wrong (on ?x ?x); put_down is absent.
constexpr const char* kLearned =
    "(define (domain bw) (:requirements :strips :typing) (:types block)\n"
    " (:predicates (on ?x - block ?y - block) (ontable ?x - block) (clear ?x - block)"
    " (handempty) (holding ?x - block))\n"
    " (:action pick-up :parameters (?b - block)\n"
    "  :precondition (and (clear ?b) (handempty) (not (holding ?b)))\n"
    "  :effect (and (not (ontable ?b)) (not (clear ?b)) (holding ?b) (on ?b ?b))))\n";

TEST(SyntacticMetrics, CountsLiteralsByParameterPositionAndMatchesNamesLikeAmlgym) {
  const pddl::Domain reference = pddl::parse_domain(kReference);
  const pddl::Domain learned = pddl::parse_domain(kLearned);
  const SyntacticMetrics m = syntactic_metrics(learned, reference);
  ASSERT_EQ(m.operators.size(), 2u);
  const OperatorSyntax& pick = m.operators[0];
  EXPECT_TRUE(pick.learned);  // pick-up and pick_up are one operator
  EXPECT_EQ(pick.parts[0].tp, 2);
  EXPECT_EQ(pick.parts[0].fn, 1);
  EXPECT_DOUBLE_EQ(pick.precision[0], 1.0);
  EXPECT_DOUBLE_EQ(pick.recall[0], 2.0 / 3);
  EXPECT_DOUBLE_EQ(pick.precision[1], 0.0);  // (not (holding ?x)): one false positive
  EXPECT_DOUBLE_EQ(pick.recall[1], 1.0);     // nothing to find
  EXPECT_DOUBLE_EQ(pick.precision[2], 0.5);  // (holding ?x) right, (on ?x ?x) wrong
  EXPECT_DOUBLE_EQ(pick.recall[2], 1.0);
  EXPECT_DOUBLE_EQ(pick.precision[3], 1.0);
  EXPECT_DOUBLE_EQ(pick.recall[3], 2.0 / 3);  // (not (handempty)) missed
  EXPECT_DOUBLE_EQ(pick.overall_precision, 5.0 / 7);
  EXPECT_DOUBLE_EQ(pick.overall_recall, 5.0 / 7);
  const OperatorSyntax& put = m.operators[1];
  EXPECT_FALSE(put.learned);
  EXPECT_DOUBLE_EQ(put.precision[0], 1.0);  // nothing learned
  EXPECT_DOUBLE_EQ(put.recall[0], 0.0);
  EXPECT_DOUBLE_EQ(put.recall[2], 0.0);
  EXPECT_DOUBLE_EQ(m.recall[0], (2.0 / 3 + 0.0) / 2);
  EXPECT_DOUBLE_EQ(m.precision[1], 0.5);
}

TEST(PrecisionRecall, AmlgymsConventionsForEmptyPools) {
  EXPECT_FALSE(precision_recall({0, 0, 0}).precision);
  EXPECT_FALSE(precision_recall({0, 0, 0}).recall);
  EXPECT_EQ(precision_recall({0, 0, 3}).precision, 1.0);  // observed, never predicted
  EXPECT_EQ(precision_recall({0, 2, 0}).recall, 1.0);     // predicted, never observed
  EXPECT_EQ(precision_recall({1, 1, 2}).precision, 0.5);
  EXPECT_EQ(precision_recall({1, 1, 2}).recall, 1.0 / 3);
}

// Two blocks on the table, and pick_up b1.
TEST(PredictiveMetrics, ApplicabilityAndChangesAgainstTheReference) {
  const pddl::Domain reference = pddl::parse_domain(kReference);
  const pddl::Domain learned = pddl::parse_domain(kLearned);
  ApplicabilityCase c;
  c.name = "case";
  c.problem = pddl::parse_problem(
      "(define (problem p) (:domain bw) (:objects b1 b2 - block)"
      " (:init (ontable b1) (clear b1) (handempty) (ontable b2) (clear b2)) (:goal (holding b1)))",
      reference);
  c.trace = pddl::parse_trace(
      "(:trajectory (:state (ontable b1) (clear b1) (handempty) (ontable b2) (clear b2))"
      " (:action (pick_up b1)) (:state (holding b1) (ontable b2) (clear b2)))",
      reference, c.problem);
  const PredictiveMetrics m = predictive_metrics(learned, reference, std::span(&c, 1));
  EXPECT_EQ(m.traces, 1);
  EXPECT_EQ(m.states, 2);
  // Candidates: pick_up b1, pick_up b2, put_down b1, put_down b2 (relaxed reachable) in 2 states.
  EXPECT_EQ(m.candidates, 8);
  const OperatorPrediction& pick = m.operators[0];
  // State 1: both picks, in both domains; state 2: no pick in either (handempty is false).
  EXPECT_EQ(pick.applicability.tp, 2);
  EXPECT_EQ(pick.applicability.fp, 0);
  EXPECT_EQ(pick.applicability.fn, 0);
  const OperatorPrediction& put = m.operators[1];
  EXPECT_EQ(put.applicability.tp, 0);
  EXPECT_EQ(put.applicability.fn, 1);  // put_down b1 in state 2, which the learned domain lacks
  // pick_up b1's changes: holding b1 (right), on b1 b1 (wrong), ontable and clear deleted (right),
  // handempty kept (missed).
  EXPECT_EQ(pick.effects.tp, 3);
  EXPECT_EQ(pick.effects.fp, 1);
  EXPECT_EQ(pick.effects.fn, 1);
  EXPECT_EQ(*m.applicability.overall_precision, 1.0);
  EXPECT_EQ(*m.applicability.overall_recall, 2.0 / 3);
  EXPECT_EQ(*m.effects.avg_precision, 0.75);  // put_down's is undefined and left out
  // A trace that does not come from the reference is refused.
  c.trace = pddl::parse_trace("(:trajectory (:state) (:action (put_down b1)) (:state))", reference,
                              c.problem);
  EXPECT_THROW(predictive_metrics(learned, reference, std::span(&c, 1)), InputError);
}

TEST(SolvingMetrics, PlansOfTheLearnedDomainAreValidatedWithTheReference) {
  const pddl::Domain reference = pddl::parse_domain(kReference);
  // Too weak: pick-up without (ontable ?x), and a goal it reaches by a false plan.
  const pddl::Domain learned = pddl::parse_domain(
      "(define (domain bw) (:requirements :strips :typing) (:types block)\n"
      " (:predicates (on ?x - block ?y - block) (ontable ?x - block) (clear ?x - block)"
      " (handempty) (holding ?x - block))\n"
      " (:action pick_up :parameters (?x - block) :precondition (handempty)\n"
      "  :effect (and (not (handempty)) (holding ?x))))\n");
  const std::vector<std::string> names{"solvable", "false", "unsolvable"};
  const std::vector<std::string> texts{
      "(define (problem a) (:domain bw) (:objects b1 - block)"
      " (:init (ontable b1) (clear b1) (handempty)) (:goal (holding b1)))",
      "(define (problem b) (:domain bw) (:objects b1 b2 - block)"
      " (:init (on b1 b2) (clear b1) (ontable b2) (handempty)) (:goal (holding b2)))",
      "(define (problem c) (:domain bw) (:objects b1 - block)"
      " (:init (ontable b1) (clear b1) (handempty)) (:goal (on b1 b1)))"};
  const SolvingMetrics m = solving_metrics(learned, reference, names, texts, planner::Options{});
  EXPECT_EQ(m.problems, 3);
  EXPECT_EQ(m.solved, 1);
  EXPECT_EQ(m.false_plans, 1);
  EXPECT_EQ(m.unsolvable, 1);
  EXPECT_DOUBLE_EQ(m.solving_ratio, 1.0 / 3);
  EXPECT_DOUBLE_EQ(m.false_plans_ratio, 1.0 / 3);
  EXPECT_EQ(m.outcomes[1].status, "false plan");
  EXPECT_NE(m.outcomes[1].detail.find("precondition"), std::string::npos) << m.outcomes[1].detail;
}

std::string sample_dir() {
  return std::string(DI_SOURCE_DIR) + "/tests/data/amlgym";
}

// The sample (a few traces of two domains): preconditions safe where the traces show an action,
// effects exact where the traces show them, every plan of the learned domains valid in the
// reference.
TEST(AmlgymBenchmark, OnTheSample) {
  AmlgymOptions options;
  options.dir = sample_dir();
  const std::vector<AmlgymRow> rows = run_amlgym_benchmark(options);
  ASSERT_EQ(rows.size(), 4u);
  EXPECT_EQ(rows[0].domain, "blocksworld");
  EXPECT_EQ(rows[0].split, "learning");
  EXPECT_EQ(rows[1].split, "learning_hard");
  EXPECT_EQ(rows[2].domain, "satellite");
  for (const AmlgymRow& r : rows) {
    SCOPED_TRACE(r.domain + " " + r.split);
    ASSERT_EQ(r.error, "");
    EXPECT_TRUE(r.safe);
    EXPECT_EQ(r.predictive.traces, 3);
    EXPECT_EQ(r.solving.problems, 3);
    EXPECT_EQ(r.solving.false_plans, 0);
    // A safe model predicts nothing the reference does not allow.
    EXPECT_EQ(r.predictive.applicability.overall_precision, 1.0);
  }
  EXPECT_TRUE(rows[0].effects_exact);
  EXPECT_TRUE(rows[1].effects_exact);
  EXPECT_TRUE(rows[2].effects_exact);
  // satellite's one hard trace never switches on a calibrated instrument: switch_on's delete of
  // (calibrated ?i) cannot be seen; nor do switch_off and take_image occur.
  EXPECT_FALSE(rows[3].effects_exact);
  EXPECT_EQ(rows[3].unbuilt_actions, (std::vector<std::string>{"switch_off", "take_image"}));
  EXPECT_EQ(rows[0].traces, 3);
  EXPECT_EQ(rows[0].syntactic.recall[0], 1.0);
  // Three traces are enough for blocksworld and satellite to solve every solving problem.
  EXPECT_EQ(rows[0].solving.solved, 3);
  EXPECT_EQ(rows[2].solving.solved, 3);
  const Json j = to_json(options, rows);
  EXPECT_EQ(j["format"], "domain-infer/amlgym-results@1");
  EXPECT_EQ(j["rows"].size(), 4u);
  EXPECT_TRUE(j["rows"][0]["error"].is_null());
}

TEST(AmlgymBenchmark, RefusalsAreRowsAndABadFolderIsAnError) {
  namespace fs = std::filesystem;
  const fs::path dir = fs::path(::testing::TempDir()) / "amlgym-refusal";
  fs::remove_all(dir);
  fs::copy(sample_dir(), dir, fs::copy_options::recursive);
  // A reference with a conditional effect: both rows of the domain say where and what.
  {
    std::FILE* f = std::fopen((dir / "domains" / "blocksworld.pddl").c_str(), "w");
    std::fputs(
        "(define (domain blocksworld) (:predicates (p) (q))\n"
        " (:action a :parameters () :effect (when (p) (q))))\n",
        f);
    std::fclose(f);
  }
  AmlgymOptions options;
  options.dir = dir.string();
  options.predictive = options.solving = false;
  const std::vector<AmlgymRow> rows = run_amlgym_benchmark(options);
  ASSERT_EQ(rows.size(), 4u);
  EXPECT_NE(rows[0].error.find("blocksworld.pddl:2:"), std::string::npos) << rows[0].error;
  EXPECT_NE(rows[0].error.find("conditional effects"), std::string::npos) << rows[0].error;
  EXPECT_EQ(rows[2].error, "");
  options.dir = (dir / "domains").string();
  EXPECT_THROW(run_amlgym_benchmark(options), InputError);
  options.dir = dir.string();
  options.domains = {"gripper"};
  EXPECT_THROW(run_amlgym_benchmark(options), InputError);
}

}  // namespace
}  // namespace di::experiments
