#include "tamp/vocabulary.h"

#include <fmt/format.h>
#include <gtest/gtest.h>

#include "motion/skills.h"
#include "tamp/arguments.h"
#include "world/robot.h"

namespace di::tamp {
namespace {

using world::Body;
using world::Fixture;
using world::make_pose;

Body cube(const std::string& name, double x, double y, double bottom = 0.0, double size = 0.04) {
  Body b;
  b.name = name;
  b.extents = {size, size, size};
  b.pose = make_pose(x, y, bottom + size / 2);
  return b;
}

struct VocabularyTest : ::testing::Test {
  const Vocabulary& v = Vocabulary::standard();
  world::Scene scene = world::make_empty_scene(world::Robot::panda().home());
  std::vector<ObjectDecl> objects;
  void SetUp() override {
    scene.bodies.push_back(cube("a", 0.5, 0.0));
    scene.bodies.push_back(cube("b", 0.5, 0.0, 0.04, 0.03));  // on a
    scene.bodies.push_back(cube("c", 0.45, 0.25));
    scene.fixtures.push_back(
        {"sink", Fixture::Kind::Sink, {0.3, 0.3, 0.04}, make_pose(0.2, 0.45, 0), {}});
    Body food = cube("f", 0.2, 0.45, 0.01);  // on the sink's floor
    food.kind = Body::Kind::Cylinder;
    food.properties = {{"dirt", 0.05}, {"doneness", 1.0}, {"temperature", 80.0}};
    scene.bodies.push_back(food);
    objects = {{"a", "block"}, {"b", "block"}, {"c", "block"}, {"f", "food"}, {"sink", "sink"}};
  }
  bool holds(const std::string& p, std::vector<std::string> args) {
    return v.holds(scene, {p, std::move(args)});
  }
};

TEST_F(VocabularyTest, HasEnoughPredicatesAndActionsEachWithASkill) {
  EXPECT_GE(v.signature().predicates.size(), 15u);
  EXPECT_GE(v.signature().actions.size(), 10u);
  for (const auto& a : v.signature().actions)
    EXPECT_TRUE(v.skills().contains(a.name)) << a.name;
  EXPECT_TRUE(v.is_a("block", "item"));
  EXPECT_TRUE(v.is_a("sink", "place"));
  EXPECT_FALSE(v.is_a("sink", "item"));
}

TEST_F(VocabularyTest, ClassifiersAgreeWithAHandBuiltScene) {
  EXPECT_TRUE(holds("on", {"b", "a"}));
  EXPECT_FALSE(holds("on", {"a", "b"}));
  EXPECT_TRUE(holds("on-table", {"a"}));
  EXPECT_FALSE(holds("on-table", {"b"}));
  EXPECT_FALSE(holds("on-table", {"f"}));  // in the sink, above the table
  EXPECT_TRUE(holds("clear", {"b"}));
  EXPECT_FALSE(holds("clear", {"a"}));
  EXPECT_TRUE(holds("hand-empty", {}));
  EXPECT_TRUE(holds("in", {"f", "sink"}));
  EXPECT_TRUE(holds("on", {"f", "sink"}));
  EXPECT_FALSE(holds("in", {"a", "sink"}));
  EXPECT_TRUE(holds("clean", {"f"}));
  EXPECT_TRUE(holds("cooked", {"f"}));
  EXPECT_TRUE(holds("hot", {"f"}));
  EXPECT_FALSE(holds("wet", {"f"}));
  EXPECT_TRUE(holds("smaller", {"b", "a"}));
  EXPECT_FALSE(holds("smaller", {"a", "b"}));
  EXPECT_TRUE(holds("near", {"a", "b"}));
  EXPECT_FALSE(holds("near", {"a", "c"}));
  EXPECT_TRUE(holds("left-of", {"c", "a"}));
  EXPECT_TRUE(holds("upright", {"a"}));
  EXPECT_FALSE(holds("painted", {"a"}));
  EXPECT_FALSE(holds("nonsense", {"a"}));
  scene.bodies[3].properties["dirt"] = 0.8;
  EXPECT_FALSE(holds("clean", {"f"}));
}

// An argument of the wrong kind (a fixture where P reads a body, a body where it reads a fixture)
// never holds: the classifiers index bodies and fixtures apart, and near(b, sink) used to read the
// sink's index as body 0's, which is a, so it held like near(b, a).
TEST_F(VocabularyTest, ArgumentsOfTheWrongKindNeverHold) {
  EXPECT_TRUE(holds("near", {"b", "a"}));
  EXPECT_FALSE(holds("near", {"b", "sink"}));
  EXPECT_TRUE(holds("left-of", {"c", "a"}));
  EXPECT_FALSE(holds("left-of", {"c", "sink"}));
  EXPECT_FALSE(holds("clean", {"sink"}));  // a, body 0, has no dirt
  EXPECT_TRUE(holds("in", {"f", "sink"}));
  EXPECT_FALSE(holds("in", {"f", "a"}));
  // Every predicate, every parameter that names a kind, with every choice of the other arguments.
  const Signature& sig = v.signature();
  const std::vector<std::string> names = {"a", "b", "c", "f", "sink"};
  int checked = 0;
  for (const ElementSignature& p : sig.predicates) {
    const std::size_t n = p.parameter_types.size();
    ASSERT_LE(n, 2u) << p.name << ": the loop below tries the other argument only";
    for (std::size_t k = 0; k < n; ++k) {
      const SceneKind kind = scene_kind(sig, p.parameter_types[k]);
      if (kind == SceneKind::Either)
        continue;
      const std::string wrong = kind == SceneKind::Body ? "sink" : "a";
      for (const std::string& other : names) {
        std::vector<std::string> args(n, other);
        args[k] = wrong;
        EXPECT_FALSE(holds(p.name, args))
            << p.name << " with " << wrong << " as argument " << k + 1 << " and " << other;
        ++checked;
      }
    }
  }
  EXPECT_GE(checked, 5 * 17);
}

TEST(ArgumentError, NamesTheArgumentAndWhatItShouldBe) {
  const Signature& sig = standard_signature();
  const ElementSignature& near =
      sig.predicates[static_cast<std::size_t>(*sig.find_predicate("near"))];
  auto arg = [](std::string_view name, std::optional<std::string_view> type,
                std::optional<bool> fixture, bool known = true) {
    return ArgumentInfo{.name = name, .type = type, .fixture = fixture, .known = known};
  };
  const ArgumentInfo fixture[] = {arg("b1", std::nullopt, false), arg("sink", std::nullopt, true)};
  const auto e = argument_error(sig, near, fixture);
  ASSERT_TRUE(e);
  ASSERT_TRUE(e->argument);
  EXPECT_EQ(*e->argument, 1u);
  EXPECT_EQ(
      e->message,
      "argument 2 of 'near' must be a body of the scene (type item), and 'sink' is a fixture");
  const ArgumentInfo typed[] = {arg("b1", "block", std::nullopt),
                                arg("sink", "sink", std::nullopt)};
  EXPECT_EQ(argument_error(sig, near, typed)->message,
            "argument 2 of 'near' must be of type item, and 'sink' is a sink");
  const ArgumentInfo unknown[] = {arg("b1", "block", std::nullopt),
                                  arg("ghost", std::nullopt, std::nullopt, false)};
  EXPECT_EQ(argument_error(sig, near, unknown)->message, "unknown object 'ghost'");
  EXPECT_EQ(argument_error(sig, near, std::span(typed, 1))->message,
            "'near' takes 2 argument(s), got 1");
  const ArgumentInfo fine[] = {arg("b1", "block", false), arg("b0", "block", false)};
  EXPECT_FALSE(argument_error(sig, near, fine));
}

TEST_F(VocabularyTest, AbstractionListsExactlyTheTrueAtoms) {
  const LogicalState s = v.abstract(scene, objects);
  EXPECT_TRUE(s.contains({"on", {"b", "a"}}));
  EXPECT_TRUE(s.contains({"hand-empty", {}}));
  EXPECT_FALSE(s.contains({"clear", {"a"}}));
  for (const NamedAtom& atom : s)
    EXPECT_TRUE(v.holds(scene, atom)) << atom.predicate;
  const std::vector<std::string> only = {"on", "clear"};
  for (const NamedAtom& atom : v.abstract(scene, objects, only)) {
    EXPECT_TRUE(atom.predicate == "on" || atom.predicate == "clear");
  }
}

TEST_F(VocabularyTest, HoldingFollowsTheGripper) {
  world::Robot robot = world::Robot::panda();
  motion::MotionPlanner planner;
  Rng rng(3);
  motion::SkillContext context(robot, planner, rng);
  const std::string args[] = {"c"};
  const motion::SkillResult r = v.skills().run("pick", scene, args, context);
  ASSERT_TRUE(r.ok()) << r.reason;
  EXPECT_TRUE(v.holds(r.scene, {"holding", {"c"}}));
  EXPECT_FALSE(v.holds(r.scene, {"hand-empty", {}}));
  EXPECT_FALSE(v.holds(r.scene, {"on-table", {"c"}}));
  // Skills check their situation: b is not on the table.
  const std::string covered[] = {"a"};
  EXPECT_FALSE(v.skills().run("pick", scene, covered, context).ok());
}

// Every action's skill begins with the checks its declaration implies (standard_actions()): the
// arity, a body for each item-typed argument, the hand requirement; each refusal says why.
TEST_F(VocabularyTest, EveryDeclaredActionChecksItsArityBodiesAndHand) {
  world::Robot robot = world::Robot::panda();
  motion::MotionPlanner planner;
  Rng rng(3);
  motion::SkillContext context(robot, planner, rng);
  const std::string c[] = {"c"};
  const world::Scene holding_c = v.skills().run("pick", scene, c, context).scene;
  ASSERT_TRUE(holding_c.robot.attached);
  ASSERT_EQ(standard_actions().size(), v.signature().actions.size());
  for (std::size_t i = 0; i < standard_actions().size(); ++i) {
    const ActionDeclaration& declared = standard_actions()[i];
    SCOPED_TRACE(declared.name);
    EXPECT_EQ(v.signature().actions[i].name, declared.name);
    EXPECT_EQ(v.signature().actions[i].parameter_types, declared.parameter_types);
    // Arguments of the right arity: the held block for items, the sink for places, a otherwise.
    std::vector<std::string> args;
    for (const std::string& type : declared.parameter_types)
      args.push_back(v.is_a(type, "item") ? "c" : v.is_a(type, "place") ? "sink" : "a");
    auto run = [&](const world::Scene& in, const std::vector<std::string>& a) {
      return v.skills().run(declared.name, in, a, context);
    };
    std::vector<std::string> longer = args;
    longer.push_back("a");
    const motion::SkillResult too_many = run(scene, longer);
    EXPECT_EQ(too_many.failure, motion::Failure::BadRequest);
    EXPECT_NE(too_many.reason.find(fmt::format("{} takes {} argument(s), got {}", declared.name,
                                               args.size(), longer.size())),
              std::string::npos)
        << too_many.reason;
    std::vector<std::string> unknown = args;
    unknown[0] = "nobody";
    EXPECT_NE(run(scene, unknown).reason.find("no body named 'nobody'"), std::string::npos);
    switch (declared.hand) {
      case HandRequirement::kEmpty: {
        std::vector<std::string> other = args;
        other[0] = "a";
        const motion::SkillResult r = run(holding_c, other);
        EXPECT_EQ(r.failure, motion::Failure::AlreadyHolding) << r.reason;
        EXPECT_NE(r.reason.find("the gripper holds c"), std::string::npos) << r.reason;
        break;
      }
      case HandRequirement::kHoldsFirst: {
        const motion::SkillResult r = run(scene, args);
        EXPECT_EQ(r.failure, motion::Failure::NotHolding) << r.reason;
        EXPECT_NE(r.reason.find("c: it is not in the gripper"), std::string::npos) << r.reason;
        break;
      }
      case HandRequirement::kHoldsLast: {
        const motion::SkillResult r = run(scene, args);
        EXPECT_EQ(r.failure, motion::Failure::NotHolding) << r.reason;
        EXPECT_NE(r.reason.find("c is not in the gripper"), std::string::npos) << r.reason;
        break;
      }
    }
  }
}

// The definition with the named predicate's classifier (or action's skill) replaced.
VocabularyDefinition with_classifier(std::string_view predicate, Classifier classifier) {
  VocabularyDefinition d = standard_definition();
  for (PredicateDefinition& p : d.predicates)
    if (p.signature.name == predicate)
      p.classifier = classifier;
  return d;
}

std::string construction_error(VocabularyDefinition d) {
  try {
    const Vocabulary v(std::move(d));
  } catch (const std::invalid_argument& e) {
    return e.what();
  }
  return "";
}

TEST_F(VocabularyTest, TheStandardDefinitionBuildsTheStandardVocabulary) {
  const Vocabulary built(standard_definition());
  EXPECT_EQ(built.signature().predicates, v.signature().predicates);
  EXPECT_EQ(built.signature().actions, v.signature().actions);
  EXPECT_EQ(built.skills().names(), v.skills().names());
  EXPECT_TRUE(built.is_a("block", "item"));
  EXPECT_FALSE(built.is_a("sink", "item"));
  EXPECT_EQ(built.abstract(scene, objects), v.abstract(scene, objects));
}

TEST_F(VocabularyTest, AVocabularyAnswersWithItsOwnClassifiers) {
  const Vocabulary never_on_table(with_classifier(
      "on-table",
      [](const world::Scene&, std::span<const ObjectRef>, const Slack&) { return false; }));
  EXPECT_TRUE(v.holds(scene, {"on-table", {"a"}}));
  EXPECT_FALSE(never_on_table.holds(scene, {"on-table", {"a"}}));
  const LogicalState state = never_on_table.abstract(scene, objects);
  EXPECT_FALSE(state.contains({"on-table", {"a"}}));
  EXPECT_TRUE(state.contains({"on", {"b", "a"}}));  // the other classifiers are the standard ones
}

TEST_F(VocabularyTest, ADefinitionIsCheckedElementByElement) {
  EXPECT_EQ(construction_error(with_classifier("clean", nullptr)),
            "vocabulary: predicate 'clean' has no classifier");

  VocabularyDefinition no_skill = standard_definition();
  no_skill.actions[2].skill = nullptr;
  EXPECT_EQ(construction_error(std::move(no_skill)),
            fmt::format("vocabulary: action '{}' has no skill", standard_actions()[2].name));

  VocabularyDefinition twice = standard_definition();
  twice.predicates.push_back(twice.predicates.front());
  EXPECT_EQ(construction_error(std::move(twice)), "vocabulary: predicate 'on' is defined twice");

  VocabularyDefinition same_action = standard_definition();
  same_action.actions.push_back(same_action.actions.front());
  EXPECT_EQ(construction_error(std::move(same_action)),
            "vocabulary: action 'pick' is defined twice");

  VocabularyDefinition untyped = standard_definition();
  untyped.actions.front().declaration.parameter_types = {"spoon"};
  EXPECT_EQ(construction_error(std::move(untyped)),
            "vocabulary: action 'pick' takes an argument of type 'spoon', which is not a type "
            "of the vocabulary");

  VocabularyDefinition unnamed = standard_definition();
  unnamed.predicates.back().signature.name.clear();
  EXPECT_EQ(construction_error(std::move(unnamed)), "vocabulary: a predicate has no name");

  EXPECT_EQ(construction_error(standard_definition()), "");
}

}  // namespace
}  // namespace di::tamp
