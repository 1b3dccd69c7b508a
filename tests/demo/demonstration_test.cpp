#include "demo/demonstration.h"

#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <limits>

#include "core/data_dir.h"
#include "core/error.h"
#include "tamp/solver.h"
#include "tamp/vocabulary.h"
#include "tasks/tasks.h"
#include "tests/support/json_mutations.h"

namespace di::demo {
namespace {

const tamp::Vocabulary& vocabulary() {
  return tamp::Vocabulary::standard();
}

struct Recorded {
  tamp::TampProblem problem;
  tamp::SolveResult solved;
  Demonstration demo;
};

Recorded record(const std::string& task, int n, std::uint64_t seed) {
  Recorded r;
  r.problem = tasks::generate(task, n, seed);
  tamp::SolveOptions o;
  o.keep_trajectory = true;
  r.solved = tamp::solve(tasks::oracle_domain(task), r.problem, o);
  EXPECT_TRUE(r.solved.success) << r.solved.reason;
  r.demo = record_demonstration(r.problem, r.solved, world::Robot::panda());
  return r;
}

TEST(Demonstration, ReloadsIdentically) {
  const Recorded r = record("stacking", 3, 0);
  const std::string path = std::string(DI_BINARY_DIR) + "/demo_test_stacking.json";
  save_demonstration(r.demo, path);
  const Demonstration back = load_demonstration(path);
  ASSERT_EQ(back.frames.size(), r.demo.frames.size());
  for (std::size_t k = 0; k < back.frames.size(); ++k) {
    for (std::size_t i = 0; i < back.frames[k].poses.size(); ++i) {
      EXPECT_TRUE(back.frames[k].poses[i].isApprox(r.demo.frames[k].poses[i], 1e-12));
      EXPECT_EQ(back.frames[k].properties[i], r.demo.frames[k].properties[i]);
    }
    EXPECT_EQ(back.frames[k].joints, r.demo.frames[k].joints);
    EXPECT_EQ(back.frames[k].gripper, r.demo.frames[k].gripper);
  }
  EXPECT_EQ(back.actions, r.demo.actions);
  EXPECT_EQ(back.declarations(), r.demo.declarations());
  // Saving what was loaded gives the same demonstration again (poses to the last bits of a
  // quaternion round trip).
  save_demonstration(back, path);
  const Demonstration again = load_demonstration(path);
  EXPECT_EQ(again.actions, back.actions);
  EXPECT_EQ(logical_trajectory(vocabulary(), again), logical_trajectory(vocabulary(), back));
  EXPECT_EQ(logical_trajectory(vocabulary(), back), logical_trajectory(vocabulary(), r.demo));
  std::filesystem::remove(path);
}

TEST(Demonstration, AbstractsToTheExpectedAtoms) {
  const Recorded r = record("stacking", 3, 0);
  const LogicalTrajectory t = logical_trajectory(vocabulary(), r.demo);
  ASSERT_EQ(t.steps.size(), 4u);
  // The frames alone give the same atoms as the simulator's scenes.
  const tamp::Vocabulary& v = tamp::Vocabulary::standard();
  for (std::size_t k = 0; k < t.steps.size(); ++k) {
    EXPECT_EQ(t.steps[k].pre_image, v.abstract(r.solved.steps[k].before, r.problem.objects)) << k;
  }
  const LogicalStep& pick = t.steps[0];
  EXPECT_EQ(pick.action, "pick");
  const std::string x = pick.args[0];
  EXPECT_TRUE(pick.pre_image.contains({"hand-empty", {}}));
  EXPECT_TRUE(pick.pre_image.contains({"clear", {x}}));
  EXPECT_TRUE(pick.pre_image.contains({"on-table", {x}}));
  EXPECT_TRUE(pick.post_image.contains({"holding", {x}}));
  EXPECT_FALSE(pick.post_image.contains({"hand-empty", {}}));
  EXPECT_FALSE(pick.post_image.contains({"on-table", {x}}));
  const LogicalStep& stack = t.steps[1];
  EXPECT_EQ(stack.action, "stack");
  EXPECT_TRUE(stack.post_image.contains({"on", {stack.args[0], stack.args[1]}}));
  EXPECT_TRUE(stack.post_image.contains({"hand-empty", {}}));
  EXPECT_TRUE(t.final.contains({"on", {"b2", "b1"}}));
  EXPECT_EQ(t.initial, v.abstract(r.problem.scene, r.problem.objects));
}

// The images are read with the classifiers of the vocabulary given.
TEST(Demonstration, AbstractsWithTheVocabularyGiven) {
  const Recorded r = record("stacking", 3, 0);
  tamp::VocabularyDefinition definition = tamp::standard_definition();
  for (tamp::PredicateDefinition& p : definition.predicates) {
    if (p.signature.name == "hand-empty")
      p.classifier = [](const world::Scene&, std::span<const tamp::ObjectRef>, const tamp::Slack&) {
        return false;
      };
  }
  const tamp::Vocabulary handless(std::move(definition));
  const LogicalTrajectory standard = logical_trajectory(vocabulary(), r.demo);
  const LogicalTrajectory other = logical_trajectory(handless, r.demo);
  ASSERT_EQ(other.steps.size(), standard.steps.size());
  EXPECT_TRUE(standard.initial.contains({"hand-empty", {}}));
  EXPECT_FALSE(other.initial.contains({"hand-empty", {}}));
  for (std::size_t k = 0; k < other.steps.size(); ++k) {
    EXPECT_FALSE(other.steps[k].pre_image.contains({"hand-empty", {}})) << k;
    // Everything else is read as the standard vocabulary reads it.
    tamp::LogicalState expected = standard.steps[k].pre_image;
    expected.erase(tamp::NamedAtom{"hand-empty", {}});
    EXPECT_EQ(other.steps[k].pre_image, expected) << k;
  }
}

TEST(Demonstration, PropertiesChangeInTheImages) {
  const Recorded r = record("washing", 2, 1);
  const LogicalTrajectory t = logical_trajectory(vocabulary(), r.demo);
  bool washed = false;
  for (const LogicalStep& s : t.steps) {
    if (s.action != "wash")
      continue;
    washed = true;
    EXPECT_FALSE(s.pre_image.contains({"clean", {s.args[0]}}));
    EXPECT_TRUE(s.post_image.contains({"clean", {s.args[0]}}));
    EXPECT_TRUE(s.post_image.contains({"wet", {s.args[0]}}));
  }
  EXPECT_TRUE(washed);
}

// Each broken demonstration gets its own clear error.
class BadDemonstration : public ::testing::Test {
 protected:
  static Json good() {
    static const Json j = demonstration_to_json(record("stacking", 2, 0).demo);
    return j;
  }
  static std::string error_of(const Json& j) {
    try {
      demonstration_from_json(j, "bad.json");
    } catch (const InputError& e) {
      return e.what();
    }
    return "";
  }
};

TEST_F(BadDemonstration, EachGetsAClearError) {
  EXPECT_EQ(error_of(good()), "");
  struct Case {
    std::string expected;
    std::function<void(Json&)> damage;
  };
  const std::vector<Case> cases = {
      {"unknown action 'fly'", [](Json& j) { j["actions"][0]["name"] = "fly"; }},
      {"unknown object 'ghost'", [](Json& j) { j["actions"][0]["args"][0] = "ghost"; }},
      {"takes 1 argument(s), got 2", [](Json& j) { j["actions"][0]["args"].push_back("b0"); }},
      {"actions[1].last: expected an integer from 0 to",
       [](Json& j) { j["actions"][1]["last"] = 100000; }},
      // Once read as 28 (wrapped to 32 bits) and as 1215752191.
      {"actions[0].last: expected an integer from 0 to",
       [](Json& j) { j["actions"][0]["last"] = 4294967324u; }},
      {"actions[0].first: expected an integer from 0 to",
       [](Json& j) { j["actions"][0]["first"] = 99999999999; }},
      {"actions[0].first: expected an integer from 0 to",
       [](Json& j) { j["actions"][0]["first"] = -1; }},
      // Once an uncaught json.exception.type_error.302.
      {"objects[0].fixture: expected true or false, got \"yes\"",
       [](Json& j) { j["objects"][0]["fixture"] = "yes"; }},
      {"task: expected a string, got 3", [](Json& j) { j["task"] = 3; }},
      {"ends before it starts",
       [](Json& j) {
         j["actions"][1]["first"] = j["actions"][1]["last"];
         j["actions"][1]["last"] = j["actions"][1]["last"].get<int>() - 1;
       }},
      {"starts before the previous one ends", [](Json& j) { j["actions"][1]["first"] = 0; }},
      {"not a finite number",
       [](Json& j) {
         j["frames"][1]["objects"]["b0"]["position"][0] = std::numeric_limits<double>::quiet_NaN();
       }},
      {"expected a number", [](Json& j) { j["frames"][1]["objects"]["b0"]["position"][0] = "x"; }},
      {"frames[2].objects: missing the pose of 'b1'",
       [](Json& j) { j["frames"][2]["objects"].erase("b1"); }},
      {"missing field 'frames'", [](Json& j) { j.erase("frames"); }},
      {"missing field 'first'", [](Json& j) { j["actions"][0].erase("first"); }},
      {"is not a type of the vocabulary", [](Json& j) { j["objects"][0]["type"] = "unicorn"; }},
      {"frames[0].robot.joints: expected an array of 7 element(s), got 6",
       [](Json& j) { j["frames"][0]["robot"]["joints"].erase(0); }},
      {"demonstration@1", [](Json& j) { j["format"] = "domain-infer/scene@1"; }},
      {"actions[0].args[1]: argument 2 of 'label' must be of type pen, and 'b0' is a block",
       [](Json& j) {
         j["actions"][0]["name"] = "label";
         j["actions"][0]["args"] = {"b1", "b0"};
       }},
  };
  for (const Case& c : cases) {
    Json j = good();
    c.damage(j);
    const std::string e = error_of(j);
    EXPECT_NE(e.find(c.expected), std::string::npos)
        << "expected '" << c.expected << "', got '" << e << "'";
    EXPECT_NE(e.find("bad.json"), std::string::npos) << e;
  }
}

// Every field is read through the checked readers: a value of any other kind anywhere is an
// InputError naming the file, never a library exception.
TEST_F(BadDemonstration, AValueOfAnyKindAnywhereIsAnInputError) {
  Json j = good();
  // Two frames and one action keep the test short; every kind of field is still there.
  j["frames"] = Json::array({j["frames"][0], j["frames"][1]});
  j["actions"] = Json::array({j["actions"][0]});
  j["actions"][0]["first"] = 0;
  j["actions"][0]["last"] = 1;
  ASSERT_EQ(error_of(j), "");
  const int refused = di::testing::expect_only_input_errors(
      j, [](const Json& v, const std::string& s) { return demonstration_from_json(v, s); });
  EXPECT_GT(refused, 500);
}

// A start configuration outside the joint limits is refused at load with the joint and its
// limits, not later as "start configuration in collision: joint limits".
TEST_F(BadDemonstration, ConfigurationsOutsideTheJointLimitsAreRefusedAtLoad) {
  const std::string path = std::string(DI_BINARY_DIR) + "/demo_test_limits.json";
  Json j = good();
  j["frames"][1]["robot"]["joints"][3] = 0.5;  // panda_joint4 is within [-3.0718, -0.0698]
  write_json_file(path, j);
  try {
    load_demonstration(path);
    ADD_FAILURE() << "expected an InputError";
  } catch (const InputError& e) {
    EXPECT_NE(
        std::string(e.what()).find(path + ": frames[1].robot: joint 4 (panda_joint4) is 0.5 "
                                          "rad, outside the limits of panda [-3.0718, -0.0698]"),
        std::string::npos)
        << e.what();
  }
  j = good();
  j["frames"][0]["robot"]["gripper"] = 0.5;
  write_json_file(path, j);
  EXPECT_THROW(load_demonstration(path), InputError);
  std::filesystem::remove(path);
}

TEST(Demonstration, ShippedExamplesLoad) {
  for (const char* name : {"stacking-n3-s0.json", "hanoi-n3-s0.json"}) {
    const Demonstration d = load_demonstration(data_path("demos/" + std::string(name)));
    EXPECT_FALSE(d.actions.empty()) << name;
    EXPECT_EQ(logical_trajectory(vocabulary(), d).steps.size(), d.actions.size());
  }
}

}  // namespace
}  // namespace di::demo
