// Learning from symbolic traces: the domain builder's rules beyond the robot's demonstrations
// (deletes seen outside the precondition, constants, negative preconditions, equality), each off
// unless asked (the TAMP pipeline's domains are unchanged), and the trace path on the AMLGym sample
// in tests/data/amlgym.
#include "inference/traces.h"

#include <gtest/gtest.h>

#include <filesystem>
#include <set>

#include <fmt/format.h>

#include "core/error.h"
#include "inference/domain_set.h"
#include "pddl/parser.h"
#include "pddl/writer.h"
#include "tests/inference/inference_support.h"

namespace di::inference {
namespace {

using demo::LogicalStep;
using demo::LogicalTrajectory;
using tamp::LogicalState;
using testing::action;
using testing::step;

LogicalTrajectory trajectory(std::vector<tamp::ObjectDecl> objects,
                             std::vector<LogicalStep> steps) {
  LogicalTrajectory t;
  t.objects = std::move(objects);
  t.initial = steps.front().pre_image;
  t.final = steps.back().post_image;
  t.steps = std::move(steps);
  return t;
}

std::string text(const DomainBuilder& builder) {
  return pddl::write_domain(builder.build(DomainSet::full(builder.signature())).domain);
}

bool contains(const std::string& haystack, const std::string& needle) {
  return haystack.find(needle) != std::string::npos;
}

tamp::Signature satellite_signature() {
  tamp::Signature s;
  s.types.types.push_back({"instrument", pddl::kObjectType});
  s.types.types.push_back({"satellite", pddl::kObjectType});
  s.predicates = {{"on_board", {"instrument", "satellite"}},
                  {"power_avail", {"satellite"}},
                  {"power_on", {"instrument"}},
                  {"calibrated", {"instrument"}}};
  s.actions = {{"switch_on", {"instrument", "satellite"}}};
  return s;
}

// switch_on deletes calibrated whether or not it held: one instance found it true, one false.
TEST(TraceRules, ADeleteSeenOutsideThePreconditionIsAnEffect) {
  const LogicalTrajectory t = trajectory(
      {{"i1", "instrument"}, {"i2", "instrument"}, {"s", "satellite"}},
      {step("switch_on", {"i1", "s"},
            {{"on_board", {"i1", "s"}}, {"power_avail", {"s"}}, {"calibrated", {"i1"}}},
            {{"on_board", {"i1", "s"}}, {"power_on", {"i1"}}}),
       step("switch_on", {"i2", "s"}, {{"on_board", {"i2", "s"}}, {"power_avail", {"s"}}},
            {{"on_board", {"i2", "s"}}, {"power_on", {"i2"}}})});
  BuildOptions options;
  options.observed_deletes = true;
  const DomainBuilder builder(satellite_signature(), {t}, options);
  const std::string pddl = text(builder);
  EXPECT_TRUE(contains(pddl, ":precondition (and (on_board ?x1 ?x2) (power_avail ?x2))")) << pddl;
  EXPECT_TRUE(contains(pddl,
                       ":effect (and (power_on ?x1) (not (power_avail ?x2)) (not "
                       "(calibrated ?x1)))"))
      << pddl;
  // Only the first instance: calibrated is then in the precondition and deleted as before.
  LogicalTrajectory first = t;
  first.steps.resize(1);
  const std::string one = text(DomainBuilder(satellite_signature(), {first}, options));
  EXPECT_TRUE(contains(one,
                       "(calibrated ?x1))\n    :effect (and (power_on ?x1) (not (power_avail "
                       "?x2)) (not (calibrated ?x1)))"))
      << one;
  // Without the option (a robot's demonstrations), the paper's rule: no delete outside the
  // precondition.
  const std::string paper = text(DomainBuilder(satellite_signature(), {t}));
  EXPECT_TRUE(contains(paper, ":effect (and (power_on ?x1) (not (power_avail ?x2))))")) << paper;
}

tamp::Signature elevator_signature() {
  tamp::Signature s;
  s.types.types.push_back({"passenger", pddl::kObjectType});
  s.types.types.push_back({"count", pddl::kObjectType});
  s.predicates = {{"lift_at", {"count"}},
                  {"at", {"passenger", "count"}},
                  {"passengers", {"count"}},
                  {"next", {"count", "count"}},
                  {"boarded", {"passenger"}}};
  s.actions = {{"board", {"passenger", "count", "count", "count"}}};  // ?p ?floor ?n1 ?n2
  return s;
}

// Floors and passenger counts are the same objects (elevators): board(p1 n0 n0 n1) reads the
// deleted (at p1 n0) as (at ?x1 ?x2) and (at ?x1 ?x3). Another instance tells them apart, so no
// reading is kept that no change needs.
TEST(TraceRules, RepeatedArgumentsKeepOnlyTheDeletesTheChangesNeed) {
  const std::vector<tamp::ObjectDecl> objects = {
      {"p1", "passenger"}, {"p2", "passenger"}, {"n0", "count"}, {"n1", "count"}, {"n2", "count"}};
  const LogicalTrajectory t = trajectory(objects, {step("board", {"p1", "n0", "n0", "n1"},
                                                        {{"lift_at", {"n0"}},
                                                         {"at", {"p1", "n0"}},
                                                         {"passengers", {"n0"}},
                                                         {"next", {"n0", "n1"}}},
                                                        {{"lift_at", {"n0"}},
                                                         {"boarded", {"p1"}},
                                                         {"passengers", {"n1"}},
                                                         {"next", {"n0", "n1"}}}),
                                                   step("board", {"p2", "n2", "n1", "n2"},
                                                        {{"lift_at", {"n2"}},
                                                         {"at", {"p2", "n2"}},
                                                         {"passengers", {"n1"}},
                                                         {"next", {"n1", "n2"}}},
                                                        {{"lift_at", {"n2"}},
                                                         {"boarded", {"p2"}},
                                                         {"passengers", {"n2"}},
                                                         {"next", {"n1", "n2"}}})});
  BuildOptions options;
  options.observed_deletes = true;
  const DomainBuilder builder(elevator_signature(), {t}, options);
  const std::string pddl = text(builder);
  EXPECT_TRUE(contains(pddl,
                       ":effect (and (passengers ?x4) (boarded ?x1) (not (at ?x1 ?x2)) (not "
                       "(passengers ?x3)))"))
      << pddl;
  // Alone, the repeated instance cannot tell the readings apart: all are kept (safe).
  LogicalTrajectory first = t;
  first.steps.resize(1);
  const std::string one = text(DomainBuilder(elevator_signature(), {first}, options));
  EXPECT_TRUE(contains(one,
                       "(not (at ?x1 ?x2)) (not (at ?x1 ?x3)) (not (passengers ?x2)) (not "
                       "(passengers ?x3))"))
      << one;
}

tamp::Signature counter_signature() {
  tamp::Signature s;
  s.types.types.push_back({"counter", pddl::kObjectType});
  s.predicates = {{"flag", {"counter"}}};
  s.actions = {{"reset", {"counter", "counter"}}};
  return s;
}

// reset(?a ?b) lowers ?a's flag whether it was up or not. reset(c1 c1) cannot tell which reading
// of (flag c1) changed; reset(c2 c3) can, so only (flag ?x1) is deleted. The paper's rule deletes
// nothing here (reset(c4 c5) found the flag down), and a plain union of the changes would delete
// (flag ?x2) too.
TEST(TraceRules, AChangeWithSeveralReadingsIsExplainedByAnotherInstance) {
  const std::vector<tamp::ObjectDecl> objects = {{"c1", "counter"},
                                                 {"c2", "counter"},
                                                 {"c3", "counter"},
                                                 {"c4", "counter"},
                                                 {"c5", "counter"}};
  const LogicalTrajectory t =
      trajectory(objects, {step("reset", {"c1", "c1"}, {{"flag", {"c1"}}}, {}),
                           step("reset", {"c2", "c3"}, {{"flag", {"c2"}}}, {}),
                           step("reset", {"c4", "c5"}, {}, {})});
  BuildOptions options;
  options.observed_deletes = true;
  const std::string pddl = text(DomainBuilder(counter_signature(), {t}, options));
  EXPECT_TRUE(contains(pddl, ":precondition (and)\n    :effect (and (not (flag ?x1))))")) << pddl;
  EXPECT_TRUE(contains(text(DomainBuilder(counter_signature(), {t})), ":effect (and))"));
  // Without reset(c2 c3), both readings stay: the model cannot know, and a delete too many is safe.
  LogicalTrajectory ambiguous = t;
  ambiguous.steps.erase(ambiguous.steps.begin() + 1);
  const std::string both = text(DomainBuilder(counter_signature(), {ambiguous}, options));
  EXPECT_TRUE(contains(both, ":effect (and (not (flag ?x1)) (not (flag ?x2))))")) << both;
}

tamp::Signature kitchen_signature() {
  tamp::Signature s;
  s.types.types.push_back({"tray", pddl::kObjectType});
  s.types.types.push_back({"place", pddl::kObjectType});
  s.types.constants.push_back({"kitchen", 2});
  s.predicates = {{"at", {"tray", "place"}}};
  s.actions = {{"load", {"tray"}}, {"move_tray", {"tray", "place", "place"}}};
  return s;
}

// A constant lifts to itself (and to every parameter it fills); the domain declares it.
TEST(TraceRules, ConstantsLiftToThemselves) {
  const std::vector<tamp::ObjectDecl> objects = {{"t1", "tray"}, {"hall", "place"}};
  const LogicalTrajectory t = trajectory(
      objects, {step("load", {"t1"}, {{"at", {"t1", "kitchen"}}}, {{"at", {"t1", "kitchen"}}}),
                step("move_tray", {"t1", "kitchen", "hall"}, {{"at", {"t1", "kitchen"}}},
                     {{"at", {"t1", "hall"}}}),
                step("move_tray", {"t1", "hall", "kitchen"}, {{"at", {"t1", "hall"}}},
                     {{"at", {"t1", "kitchen"}}})});
  const DomainBuilder builder(kitchen_signature(), {t});
  const std::string pddl = text(builder);
  EXPECT_TRUE(contains(pddl, "(:constants kitchen - place)")) << pddl;
  EXPECT_TRUE(contains(pddl,
                       "(:action load\n    :parameters (?x1 - tray)\n    :precondition (and "
                       "(at ?x1 kitchen))"))
      << pddl;
  EXPECT_TRUE(contains(pddl,
                       ":precondition (and (at ?x1 ?x2))\n    :effect (and (at ?x1 ?x3) (not "
                       "(at ?x1 ?x2)))"))
      << pddl;
  const pddl::Domain parsed = pddl::parse_domain(pddl, "round trip");
  EXPECT_EQ(pddl::write_domain(parsed), pddl);
}

tamp::Signature blocks_signature() {
  tamp::Signature s;
  s.types.types.push_back({"block", pddl::kObjectType});
  s.predicates = {{"on", {"block", "block"}}, {"clear", {"block"}}, {"holding", {"block"}}};
  s.actions = {{"stack", {"block", "block"}}};
  return s;
}

LogicalTrajectory two_stacks() {
  return trajectory({{"a", "block"}, {"b", "block"}, {"c", "block"}},
                    {step("stack", {"a", "b"}, {{"holding", {"a"}}, {"clear", {"b"}}},
                          {{"on", {"a", "b"}}, {"clear", {"a"}}}),
                     step("stack", {"c", "a"}, {{"holding", {"c"}}, {"clear", {"a"}}},
                          {{"on", {"c", "a"}}, {"clear", {"c"}}})});
}

// With negative preconditions: every typed atom over distinct parameters false in each pre-image.
// With equality: the parameters were never the same block.
TEST(TraceRules, NegativePreconditionsAndEqualityOnlyWhenAsked) {
  const std::string plain = text(DomainBuilder(blocks_signature(), {two_stacks()}));
  EXPECT_FALSE(contains(plain, "(not (on")) << plain;
  EXPECT_FALSE(contains(plain, "=")) << plain;
  EXPECT_TRUE(contains(plain, "(:requirements :strips :typing)")) << plain;

  BuildOptions options;
  options.negative_preconditions = true;
  options.equality = true;
  const std::string full = text(DomainBuilder(blocks_signature(), {two_stacks()}, options));
  EXPECT_TRUE(contains(full, "(:requirements :strips :typing :negative-preconditions :equality)"))
      << full;
  EXPECT_TRUE(contains(full,
                       ":precondition (and (clear ?x2) (holding ?x1) (not (on ?x1 ?x2)) (not "
                       "(on ?x2 ?x1)) (not (clear ?x1)) (not (holding ?x2)) (not (= ?x1 "
                       "?x2)))"))
      << full;
  // The add effect keeps its place; (on ?x1 ?x1) is no candidate (a parameter twice).
  EXPECT_FALSE(contains(full, "?x1 ?x1")) << full;
  const pddl::Domain parsed = pddl::parse_domain(full, "round trip");
  EXPECT_EQ(pddl::write_domain(parsed), full);
}

TEST(TraceRules, EqualityWhenTheInstancesAlwaysRepeatAnObject) {
  BuildOptions options;
  options.equality = true;
  const LogicalTrajectory t = trajectory(
      {{"a", "block"}},
      {step("stack", {"a", "a"}, {{"holding", {"a"}}, {"clear", {"a"}}}, {{"on", {"a", "a"}}})});
  const std::string pddl = text(DomainBuilder(blocks_signature(), {t}, options));
  EXPECT_TRUE(contains(pddl, "(= ?x1 ?x2))")) << pddl;
}

TEST(Traces, RequirementsDecideWhatTheModelMaySay) {
  const pddl::Domain strips =
      pddl::parse_domain("(define (domain d) (:requirements :strips :typing))");
  EXPECT_FALSE(trace_build_options(strips).negative_preconditions);
  EXPECT_FALSE(trace_build_options(strips).equality);
  EXPECT_EQ(trace_build_options(strips).domain_name, "d");
  EXPECT_TRUE(trace_build_options(strips).observed_deletes);
  const pddl::Domain both = pddl::parse_domain(
      "(define (domain e) (:requirements :typing :negative-preconditions :equality))");
  EXPECT_TRUE(trace_build_options(both).negative_preconditions);
  EXPECT_TRUE(trace_build_options(both).equality);
}

std::string sample(const std::string& rest) {
  return std::string(DI_SOURCE_DIR) + "/tests/data/amlgym/" + rest;
}

TraceSet sample_traces(const std::string& domain, const std::vector<int>& indices) {
  std::vector<std::string> traces, problems;
  for (const int k : indices) {
    traces.push_back(sample(fmt::format("trajectories/learning/{}/{}_{}_traj", domain, k, domain)));
    problems.push_back(
        sample(fmt::format("problems/learning/{}/{}_{}_prob.pddl", domain, k, domain)));
  }
  return load_traces(sample("domains/" + domain + ".pddl"), traces, problems);
}

// The effects are the reference's wherever an action occurs, and its preconditions contain the
// reference's: the model is safe. The traces alone decide it (the reference's actions are read
// for their parameters only).
TEST(Traces, TheSampleGivesExactEffectsAndSafePreconditions) {
  for (const auto& [domain, indices] : std::vector<std::pair<std::string, std::vector<int>>>{
           {"blocksworld", {0, 1, 2}}, {"satellite", {0, 5, 8}}}) {
    SCOPED_TRACE(domain);
    const TraceSet traces = sample_traces(domain, indices);
    EXPECT_EQ(traces.trajectories.size(), 3u);
    const BuiltDomain built = learn_from_traces(traces);
    const pddl::Domain& learned = built.domain;
    const pddl::Domain reference = pddl::load_domain(sample("domains/" + domain + ".pddl"));
    EXPECT_EQ(learned.name, reference.name);
    EXPECT_TRUE(built.unbuilt_actions.empty());
    for (const pddl::Action& mine : learned.actions) {
      SCOPED_TRACE(mine.name);
      const pddl::Action& real = action(reference, mine.name);
      EXPECT_EQ(mine.parameters.size(), real.parameters.size());
      auto as_set = [](const std::vector<pddl::Atom>& v) {
        std::set<std::pair<int, std::vector<int>>> out;
        for (const pddl::Atom& a : v) {
          std::vector<int> terms;
          for (const pddl::Term& t : a.args)
            terms.push_back(t.is_parameter() ? t.index : -1 - t.index);
          out.emplace(a.predicate, std::move(terms));
        }
        return out;
      };
      EXPECT_EQ(as_set(mine.add_effects), as_set(real.add_effects));
      EXPECT_EQ(as_set(mine.delete_effects), as_set(real.delete_effects));
      for (const pddl::Literal& l : real.precondition)
        EXPECT_NE(std::find(mine.precondition.begin(), mine.precondition.end(), l),
                  mine.precondition.end())
            << pddl::write_domain(learned);
    }
  }
}

TEST(Traces, ErrorsNameTheFileAndTheFeature) {
  const std::string dir = ::testing::TempDir();
  EXPECT_THROW(load_traces(sample("domains/blocksworld.pddl"), std::vector<std::string>{"a", "b"},
                           std::vector<std::string>{"c"}),
               InputError);
  const std::string either = dir + "/either.pddl";
  {
    std::FILE* f = std::fopen(either.c_str(), "w");
    std::fputs("(define (domain e) (:types a b)\n (:predicates (p ?x - (either a b))))\n", f);
    std::fclose(f);
  }
  try {
    load_traces(either, {}, {});
    ADD_FAILURE();
  } catch (const InputError& e) {
    EXPECT_EQ(e.where().file, either);
    EXPECT_EQ(e.where().line, 2);
    EXPECT_NE(std::string(e.what()).find("(either ...)"), std::string::npos) << e.what();
  }
  const std::string conditional = dir + "/conditional.pddl";
  {
    std::FILE* f = std::fopen(conditional.c_str(), "w");
    std::fputs(
        "(define (domain c) (:predicates (p) (q))\n (:action a :parameters ()\n  :effect (when (p) "
        "(q))))\n",
        f);
    std::fclose(f);
  }
  try {
    load_traces(conditional, {}, {});
    ADD_FAILURE();
  } catch (const InputError& e) {
    EXPECT_EQ(e.where().line, 3);
    EXPECT_NE(std::string(e.what()).find("conditional effects"), std::string::npos) << e.what();
  }
}

}  // namespace
}  // namespace di::inference
