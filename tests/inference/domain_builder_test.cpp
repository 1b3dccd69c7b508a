#include "inference/domain_builder.h"

#include <gtest/gtest.h>

#include <algorithm>

#include "core/error.h"
#include "pddl/parser.h"
#include "pddl/writer.h"
#include "tests/inference/inference_support.h"

namespace di::inference {
namespace {

using demo::LogicalStep;
using demo::LogicalTrajectory;
using tamp::LogicalState;
using tamp::NamedAtom;
using testing::action;
using testing::step;

tamp::Signature typed_blocks_signature() {
  tamp::Signature s;
  s.types.name = "types";
  s.types.types.push_back(pddl::Type{"item", pddl::kObjectType});
  s.types.types.push_back(pddl::Type{"block", 1});
  s.predicates = {{"on", {"block", "block"}},
                  {"clear", {"block"}},
                  {"handempty", {}},
                  {"holding", {"block"}},
                  {"red", {"item"}}};
  s.actions = {{"pick", {"block"}},
               {"stack", {"block", "block"}},
               {"swap", {"block", "block"}},
               {"wait", {}}};
  return s;
}

LogicalTrajectory trajectory(std::vector<LogicalStep> steps) {
  LogicalTrajectory t;
  t.objects = {{"a", "block"}, {"b", "block"}, {"c", "block"}};
  if (!steps.empty()) {
    t.initial = steps.front().pre_image;
    t.final = steps.back().post_image;
  }
  t.steps = std::move(steps);
  return t;
}

// pick(a) and pick(c) from different surroundings.
LogicalTrajectory two_picks() {
  return trajectory({
      step("pick", {"a"},
           {{"clear", {"a"}},
            {"handempty", {}},
            {"red", {"a"}},
            {"on", {"b", "c"}},
            {"clear", {"b"}}},
           {{"holding", {"a"}}, {"red", {"a"}}, {"on", {"b", "c"}}, {"clear", {"b"}}}),
      step("pick", {"c"}, {{"clear", {"c"}}, {"handempty", {}}, {"on", {"c", "b"}}},
           {{"holding", {"c"}}, {"clear", {"b"}}}),
  });
}

std::string text(const pddl::Domain& d) {
  return pddl::write_domain(d);
}

TEST(Lift, KeepsArgumentsAndNullaryDropsOthers) {
  tamp::Signature sig = typed_blocks_signature();
  LogicalState image{{"clear", {"a"}}, {"on", {"a", "b"}}, {"on", {"c", "b"}}, {"handempty", {}}};
  std::vector<std::string> args{"a", "b"};
  auto lifted = lift(sig, image, args);
  std::vector<LiftedAtom> want{{0, {0, 1}}, {1, {0}}, {2, {}}};  // on(?1 ?2), clear(?1), handempty
  EXPECT_EQ(lifted, want);
}

TEST(Lift, RepeatedObjectLiftsToEveryReading) {
  tamp::Signature sig = typed_blocks_signature();
  LogicalState image{{"clear", {"a"}}, {"on", {"a", "a"}}};
  std::vector<std::string> args{"a", "a"};
  auto lifted = lift(sig, image, args);
  std::vector<LiftedAtom> want{{0, {0, 0}}, {0, {0, 1}}, {0, {1, 0}},
                               {0, {1, 1}}, {1, {0}},    {1, {1}}};
  EXPECT_EQ(lifted, want);
}

TEST(DomainBuilder, PreconditionIsTheIntersectionOfLiftedPreImages) {
  tamp::Signature sig = typed_blocks_signature();
  DomainBuilder builder(sig, {two_picks()});
  BuiltDomain built = builder.build(DomainSet::full(sig));
  EXPECT_EQ(builder.instance_count(0), 2);
  const pddl::Action& pick = action(built.domain, "pick");
  // clear(?x1) and handempty hold in both; red(a) only in the first; on(b c) never mentions ?x1.
  EXPECT_NE(text(built.domain).find(":precondition (and (clear ?x1) (handempty))"),
            std::string::npos)
      << text(built.domain);
  ASSERT_EQ(pick.precondition.size(), 2u);
  EXPECT_EQ(pick.add_effects.size(), 1u);
  EXPECT_NE(
      text(built.domain).find(":effect (and (holding ?x1) (not (clear ?x1)) (not (handempty)))"),
      std::string::npos)
      << text(built.domain);
}

TEST(DomainBuilder, IntersectsAcrossTrajectories) {
  tamp::Signature sig = typed_blocks_signature();
  LogicalTrajectory t = two_picks();
  LogicalTrajectory first = t, second = t;
  first.steps.resize(1);
  second.steps.erase(second.steps.begin());
  DomainBuilder split(sig, {first, second});
  DomainBuilder joint(sig, {t});
  EXPECT_EQ(split.build(DomainSet::full(sig)).domain, joint.build(DomainSet::full(sig)).domain);
  // One instance alone keeps red(?x1) as a precondition, and as a post-image atom it is no effect.
  DomainBuilder one(sig, {first});
  BuiltDomain built = one.build(DomainSet::full(sig));
  const pddl::Action& pick = action(built.domain, "pick");
  EXPECT_EQ(pick.precondition.size(), 3u);
  EXPECT_EQ(pick.add_effects.size(), 1u);
  EXPECT_EQ(pick.delete_effects.size(), 2u);
}

TEST(DomainBuilder, EffectsAreChangesAgainstThePrecondition) {
  tamp::Signature sig = typed_blocks_signature();
  // stack(a b) twice: once b was red before and after (unchanged, not an effect), once not.
  LogicalTrajectory t = trajectory({
      step("stack", {"a", "b"}, {{"holding", {"a"}}, {"clear", {"b"}}, {"red", {"b"}}},
           {{"on", {"a", "b"}}, {"clear", {"a"}}, {"handempty", {}}, {"red", {"b"}}}),
      step("stack", {"c", "a"}, {{"holding", {"c"}}, {"clear", {"a"}}, {"red", {"b"}}},
           {{"on", {"c", "a"}}, {"clear", {"c"}}, {"handempty", {}}, {"red", {"b"}}}),
  });
  DomainBuilder builder(sig, {t});
  std::string pddl = text(builder.build(DomainSet::full(sig)).domain);
  EXPECT_NE(pddl.find(":precondition (and (clear ?x2) (holding ?x1))"), std::string::npos) << pddl;
  EXPECT_NE(pddl.find(":effect (and (on ?x1 ?x2) (clear ?x1) (handempty) (not (clear ?x2)) "
                      "(not (holding ?x1)))"),
            std::string::npos)
      << pddl;
}

TEST(DomainBuilder, RestrictsToTheDomainSet) {
  tamp::Signature sig = typed_blocks_signature();
  DomainBuilder builder(sig, {two_picks()});
  std::vector<std::string> preds{"clear", "holding"}, acts{"pick"};
  BuiltDomain built = builder.build(DomainSet::from_names(sig, preds, acts));
  ASSERT_EQ(built.domain.predicates.size(), 2u);
  EXPECT_EQ(built.domain.predicates[0].name, "clear");
  EXPECT_EQ(built.domain.predicates[1].name, "holding");
  EXPECT_NE(text(built.domain).find(":precondition (and (clear ?x1))"), std::string::npos)
      << text(built.domain);
  EXPECT_NE(text(built.domain).find(":effect (and (holding ?x1) (not (clear ?x1)))"),
            std::string::npos)
      << text(built.domain);
}

TEST(DomainBuilder, ActionWithoutInstanceIsReportedAndLeftOut) {
  tamp::Signature sig = typed_blocks_signature();
  DomainBuilder builder(sig, {two_picks()});
  BuiltDomain built = builder.build(DomainSet::full(sig));
  EXPECT_EQ(built.unbuilt_actions, (std::vector<std::string>{"stack", "swap", "wait"}));
  ASSERT_EQ(built.domain.actions.size(), 1u);
  EXPECT_EQ(built.domain.actions[0].name, "pick");
  EXPECT_EQ(builder.instance_count(1), 0);
}

// stack(a, b) and stack(c, a): both with (clear ?x2); only the first with (red ?x2).
TEST(DomainBuilder, ReportsParametersNoPreconditionMentionsWithWhatTheDemonstrationsBoundThemBy) {
  tamp::Signature sig = typed_blocks_signature();
  DomainBuilder builder(
      sig,
      {trajectory({step("stack", {"a", "b"}, {{"holding", {"a"}}, {"clear", {"b"}}, {"red", {"b"}}},
                        {{"on", {"a", "b"}}, {"handempty", {}}}),
                   step("stack", {"c", "a"}, {{"holding", {"c"}}, {"clear", {"a"}}},
                        {{"on", {"c", "a"}}, {"handempty", {}}})})});
  std::vector<std::string> acts{"stack"};
  std::vector<std::string> with_clear{"clear", "holding", "on", "handempty"};
  EXPECT_TRUE(builder.build(DomainSet::from_names(sig, with_clear, acts)).free_parameters.empty());
  std::vector<std::string> without_clear{"holding", "on", "handempty"};
  const BuiltDomain built = builder.build(DomainSet::from_names(sig, without_clear, acts));
  ASSERT_EQ(built.free_parameters.size(), 1u);
  EXPECT_EQ(built.free_parameters[0],
            (FreeParameter{"stack", 1, {"(clear ?x2)"}}));  // red held only once
  EXPECT_EQ(to_string(built.free_parameters[0]),
            "stack ?x2 (bound in the demonstrations by (clear ?x2))");
  // With no predicate at all, ?x1 is free too, and the demonstrations bound it by (holding ?x1).
  const BuiltDomain bare = builder.build(DomainSet::from_names(sig, {}, acts));
  ASSERT_EQ(bare.free_parameters.size(), 2u);
  EXPECT_EQ(to_string(bare.free_parameters[0]),
            "stack ?x1 (bound in the demonstrations by (holding ?x1))");
}

TEST(DomainBuilder, SameObjectInTwoParameters) {
  tamp::Signature sig = typed_blocks_signature();
  // swap(a a): clear(a) reads as clear(?x1) and clear(?x2); swap(b c) has only clear(b), so the
  // intersection keeps clear(?x1) alone; red likewise (red(c) is false, so red(?x2) goes).
  LogicalTrajectory t = trajectory({
      step("swap", {"a", "a"}, {{"clear", {"a"}}, {"red", {"a"}}}, {{"holding", {"a"}}}),
      step("swap", {"b", "c"}, {{"clear", {"b"}}, {"red", {"b"}}}, {{"holding", {"b"}}}),
  });
  DomainBuilder builder(sig, {t});
  std::string pddl = text(builder.build(DomainSet::full(sig)).domain);
  EXPECT_NE(pddl.find(":precondition (and (clear ?x1) (red ?x1))"), std::string::npos) << pddl;
  EXPECT_NE(pddl.find(":effect (and (holding ?x1) (not (clear ?x1)) (not (red ?x1)))"),
            std::string::npos)
      << pddl;
  // Alone, the repeated instance yields both readings.
  t.steps.resize(1);
  std::string alone = text(DomainBuilder(sig, {t}).build(DomainSet::full(sig)).domain);
  EXPECT_NE(alone.find(":precondition (and (clear ?x1) (clear ?x2) (red ?x1) (red ?x2))"),
            std::string::npos)
      << alone;
}

TEST(DomainBuilder, NullaryAction) {
  tamp::Signature sig = typed_blocks_signature();
  LogicalTrajectory t = trajectory({step("wait", {}, {{"handempty", {}}, {"clear", {"a"}}},
                                         {{"handempty", {}}, {"clear", {"a"}}})});
  std::string pddl = text(DomainBuilder(sig, {t}).build(DomainSet::full(sig)).domain);
  EXPECT_NE(pddl.find("(:action wait\n    :parameters ()\n    :precondition (and (handempty))\n"
                      "    :effect (and))"),
            std::string::npos)
      << pddl;
}

TEST(DomainBuilder, TypesAndParametersFromTheSignature) {
  tamp::Signature sig = typed_blocks_signature();
  pddl::Domain d = DomainBuilder(sig, {two_picks()}).build(DomainSet::full(sig)).domain;
  EXPECT_EQ(d.types, sig.types.types);
  EXPECT_EQ(d.predicates[4].parameters[0].types, std::vector<pddl::TypeId>{1});  // red ?x1 - item
  EXPECT_EQ(d.actions[0].parameters[0].types, std::vector<pddl::TypeId>{2});     // block
  EXPECT_EQ(d.name, "inferred");
}

TEST(DomainBuilder, DeterministicAndOrderIndependent) {
  tamp::Signature sig = typed_blocks_signature();
  LogicalTrajectory t = two_picks();
  LogicalTrajectory reversed = t;
  std::reverse(reversed.steps.begin(), reversed.steps.end());
  std::string a = text(DomainBuilder(sig, {t}).build(DomainSet::full(sig)).domain);
  std::string b = text(DomainBuilder(sig, {t}).build(DomainSet::full(sig)).domain);
  std::string c = text(DomainBuilder(sig, {reversed}).build(DomainSet::full(sig)).domain);
  EXPECT_EQ(a, b);
  EXPECT_EQ(a, c);
}

TEST(DomainBuilder, WriteParseRoundTrip) {
  tamp::Signature sig = typed_blocks_signature();
  LogicalTrajectory t = two_picks();
  t.steps.push_back(step("stack", {"a", "b"}, {{"holding", {"a"}}, {"clear", {"b"}}},
                         {{"on", {"a", "b"}}, {"clear", {"a"}}, {"handempty", {}}}));
  t.steps.push_back(step("wait", {}, {{"handempty", {}}}, {{"handempty", {}}}));
  t.final = t.steps.back().post_image;
  pddl::Domain d = build_domain(sig, DomainSet::full(sig), std::span(&t, 1)).domain;
  pddl::Domain parsed = pddl::parse_domain(pddl::write_domain(d), "round-trip");
  EXPECT_EQ(parsed, d) << pddl::write_domain(d);
}

TEST(DomainBuilder, RejectsMalformedTrajectories) {
  tamp::Signature sig = typed_blocks_signature();
  auto expect_error = [&](LogicalTrajectory t, const std::string& fragment) {
    try {
      DomainBuilder(sig, {t}, {}, "demo.json");
      ADD_FAILURE() << "no error for " << fragment;
    } catch (const InputError& e) {
      EXPECT_NE(std::string(e.what()).find(fragment), std::string::npos) << e.what();
      EXPECT_NE(std::string(e.what()).find("demo.json"), std::string::npos) << e.what();
    }
  };
  expect_error(trajectory({step("fly", {"a"}, {}, {})}), "unknown action 'fly'");
  expect_error(trajectory({step("pick", {"a", "b"}, {}, {})}), "takes 1 argument(s), got 2");
  expect_error(trajectory({step("pick", {"z"}, {}, {})}), "unknown object 'z'");
  expect_error(trajectory({step("pick", {"a"}, {{"shiny", {"a"}}}, {})}),
               "unknown predicate 'shiny'");
  expect_error(trajectory({step("pick", {"a"}, {}, {{"on", {"a"}}})}), "'on' takes 2 argument(s)");
  LogicalTrajectory bad_type = trajectory({step("pick", {"a"}, {}, {})});
  bad_type.objects[0].type = "item";
  expect_error(bad_type, "argument 1 of 'pick' must be of type");
  LogicalTrajectory unknown_type = trajectory({});
  unknown_type.objects[0].type = "gadget";
  expect_error(unknown_type, "unknown type 'gadget'");
  LogicalTrajectory twice = trajectory({});
  twice.objects.push_back({"a", "block"});
  expect_error(twice, "declared twice");
}

TEST(BuildProblem, SeesTheStateThroughTheDomainSet) {
  tamp::Signature sig = typed_blocks_signature();
  std::vector<std::string> preds{"clear", "on"}, acts{"pick"};
  pddl::Domain d =
      DomainBuilder(sig, {two_picks()}).build(DomainSet::from_names(sig, preds, acts)).domain;
  LogicalTrajectory t = two_picks();
  std::vector<NamedAtom> goal{{"on", {"a", "b"}}, {"holding", {"c"}}};
  BuiltProblem p = build_problem(d, t.objects, t.initial, goal, "p1");
  EXPECT_EQ(p.problem.objects.size(), 3u);
  EXPECT_EQ(p.problem.init.size(), 3u);  // clear a, on b c, clear b: handempty and red unseen
  ASSERT_EQ(p.problem.goal.size(), 1u);
  EXPECT_EQ(p.unexpressed_goal, (std::vector<NamedAtom>{{"holding", {"c"}}}));
  std::string written = pddl::write_problem(d, p.problem);
  EXPECT_EQ(pddl::parse_problem(written, d, "p1"), p.problem) << written;
  std::vector<NamedAtom> bad_goal{{"on", {"a", "zz"}}};
  EXPECT_THROW(build_problem(d, t.objects, t.initial, bad_goal), InputError);
}

}  // namespace
}  // namespace di::inference
