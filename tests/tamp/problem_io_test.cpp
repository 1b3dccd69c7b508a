#include "tamp/problem_io.h"

#include <gtest/gtest.h>
#include <unistd.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <functional>
#include <limits>
#include <string>
#include <vector>

#include "core/error.h"
#include "core/files.h"
#include "tamp/arguments.h"
#include "tasks/tasks.h"
#include "tests/support/json_mutations.h"
#include "world/scene_io.h"

namespace di::tamp {
namespace {

std::string temp_path(const std::string& name) {
  return (std::filesystem::temp_directory_path() /
          ("di-problem-" + std::to_string(::getpid()) + "-" + name))
      .string();
}

// What loading the file with this text throws ("" when it loads).
std::string load_error(const std::string& text, const std::string& path) {
  write_file_atomically(path, text);
  std::string what;
  try {
    load_problem_file(path);
  } catch (const InputError& e) {
    what = e.what();
  }
  std::filesystem::remove(path);
  return what;
}

// The same JSON but for the last bits of floating-point numbers: scene@1 stores rotations as
// quaternions, and quaternion -> matrix -> quaternion is exact only to about 1e-16.
::testing::AssertionResult same_json(const Json& a, const Json& b, const std::string& at = "") {
  if (a.is_number_float() && b.is_number_float()) {
    const double x = a.get<double>(), y = b.get<double>();
    if (std::abs(x - y) <= 1e-12 * std::max(1.0, std::abs(x)))
      return ::testing::AssertionSuccess();
    return ::testing::AssertionFailure() << at << ": " << x << " vs " << y;
  }
  if (a.type() != b.type() || a.size() != b.size())
    return ::testing::AssertionFailure() << at << ": " << a.dump() << " vs " << b.dump();
  if (a.is_object()) {
    for (const auto& [key, value] : a.items()) {
      if (!b.contains(key))
        return ::testing::AssertionFailure() << at << ": no '" << key << "'";
      if (auto r = same_json(value, b[key], at + "." + key); !r)
        return r;
    }
    return ::testing::AssertionSuccess();
  }
  if (a.is_array()) {
    for (std::size_t i = 0; i < a.size(); ++i)
      if (auto r = same_json(a[i], b[i], at + "[" + std::to_string(i) + "]"); !r)
        return r;
    return ::testing::AssertionSuccess();
  }
  if (a != b)
    return ::testing::AssertionFailure() << at << ": " << a.dump() << " vs " << b.dump();
  return ::testing::AssertionSuccess();
}

TEST(ProblemFile, SameJsonSeesEveryDifference) {
  const Json a = {{"x", {1.0, 2.0}}, {"k", "box"}, {"n", 3}};
  EXPECT_TRUE(same_json(a, Json{{"x", {1.0, 2.0 + 1e-15}}, {"k", "box"}, {"n", 3}}));
  EXPECT_FALSE(same_json(a, Json{{"x", {1.0, 2.001}}, {"k", "box"}, {"n", 3}}));
  EXPECT_FALSE(same_json(a, Json{{"x", {1.0, 2.0}}, {"k", "cylinder"}, {"n", 3}}));
  EXPECT_FALSE(same_json(a, Json{{"x", {1.0, 2.0}}, {"k", "box"}, {"n", 4}}));
  EXPECT_FALSE(same_json(a, Json{{"x", {1.0}}, {"k", "box"}, {"n", 3}}));
  EXPECT_FALSE(same_json(a, Json{{"y", {1.0, 2.0}}, {"k", "box"}, {"n", 3}}));
}

TEST(ProblemFile, GeneratedProblemsOfEveryTaskRoundTrip) {
  ASSERT_EQ(tasks::task_list().size(), 12u);
  for (const tasks::TaskInfo& t : tasks::task_list()) {
    const TampProblem p = tasks::generate(t.name, 4, 3);
    const std::string path = temp_path(t.name + ".json");
    save_problem_file(p, path);
    const TampProblem back = load_problem_file(path);
    EXPECT_EQ(back.name, p.name) << t.name;
    EXPECT_EQ(back.task, p.task) << t.name;
    EXPECT_EQ(back.objects, p.objects) << t.name;
    EXPECT_EQ(back.goal, p.goal) << t.name;
    EXPECT_TRUE(same_json(world::scene_to_json(back.scene), world::scene_to_json(p.scene)))
        << t.name;
    EXPECT_TRUE(back.rules.empty()) << t.name;  // rules come from the task, not the file
    EXPECT_TRUE(same_json(parse_json(read_file(path), path), problem_to_json(back))) << t.name;
    std::filesystem::remove(path);
  }
}

TEST(ProblemFile, TheFileHasTheDocumentedShape) {
  const TampProblem p = tasks::generate("stacking", 3, 0);
  const Json j = problem_to_json(p);
  EXPECT_EQ(j["format"], "domain-infer/tamp-problem@1");
  EXPECT_EQ(j["name"], "stacking-n3-s0");
  EXPECT_EQ(j["task"], "stacking");
  EXPECT_EQ(j["objects"][0], (Json{{"name", "b0"}, {"type", "block"}}));
  EXPECT_EQ(j["goal"], (Json{"(on b1 b0)", "(on b2 b1)"}));
  EXPECT_EQ(j["scene"]["format"], "domain-infer/scene@1");
  // A problem of no task is written without "task" and reads back so.
  TampProblem own = p;
  own.task.clear();
  const Json k = problem_to_json(own);
  EXPECT_FALSE(k.contains("task"));
  EXPECT_EQ(problem_from_json(k, "own.json").task, "");
}

TEST(ProblemFile, AtomsReadBackFromTheirText) {
  const NamedAtom on{"on", {"b1", "b0"}};
  EXPECT_EQ(atom_to_text(on), "(on b1 b0)");
  EXPECT_EQ(atom_from_text("(on b1 b0)", "x"), on);
  EXPECT_EQ(atom_from_text("  ( on\tb1   b0 ) ", "x"), on);
  EXPECT_EQ(atom_from_text("(hand-empty)", "x"), (NamedAtom{"hand-empty", {}}));
  for (const char* bad : {"", "(", ")", "()", "( )", "on b1 b0", "(on b1 b0", "((on b1 b0))",
                          "(on (b1) b0)", "(on b1) b0)"}) {
    EXPECT_THROW(atom_from_text(bad, "x"), InputError) << bad;
  }
}

// Every predicate refuses a goal argument of the wrong type, naming the argument and its type.
TEST(ProblemFile, EveryPredicateRefusesAWronglyTypedGoalArgument) {
  const Json good = problem_to_json(tasks::generate("washing", 2, 0));  // sink, f0, f1
  const std::string path = temp_path("typed.json");
  const Signature& sig = standard_signature();
  int refused = 0;
  for (const ElementSignature& p : sig.predicates) {
    for (std::size_t k = 0; k < p.parameter_types.size(); ++k) {
      if (scene_kind(sig, p.parameter_types[k]) == SceneKind::Either)
        continue;
      // The sink where a fixture is asked for, f0 where a body is, but the other way at k.
      std::string text = "(" + p.name;
      for (std::size_t i = 0; i < p.parameter_types.size(); ++i) {
        const bool fixture = scene_kind(sig, p.parameter_types[i]) == SceneKind::Fixture;
        text += (i == k) != fixture ? " sink" : " f0";
      }
      text += ")";
      Json j = good;
      j["goal"][0] = text;
      const std::string e = load_error(j.dump(), path);
      const std::string expected = ": goal[0]: argument " + std::to_string(k + 1) + " of '" +
                                   p.name + "' must be of type " + p.parameter_types[k];
      EXPECT_NE(e.find(expected), std::string::npos) << text << ": " << e;
      ++refused;
    }
  }
  EXPECT_GE(refused, 17);
}

// Each malformed file gets its own message, naming the file and the field.
TEST(ProblemFile, MalformedFilesEachGetTheirMessage) {
  const Json good = problem_to_json(tasks::generate("washing", 2, 0));  // sink, f0, f1
  const std::string path = temp_path("bad.json");
  ASSERT_EQ(load_error(good.dump(), path), "");
  struct Case {
    std::string name;
    std::string expected;
    std::function<void(Json&)> damage;
  };
  const std::vector<Case> cases = {
      {"missing field", ": missing field 'goal'", [](Json& j) { j.erase("goal"); }},
      {"missing scene", ": missing field 'scene'", [](Json& j) { j.erase("scene"); }},
      {"wrong format tag",
       ": format is \"domain-infer/scene@1\", expected \"domain-infer/tamp-problem@1\"",
       [](Json& j) { j["format"] = "domain-infer/scene@1"; }},
      {"no format tag", ": missing \"format\": \"domain-infer/tamp-problem@1\"",
       [](Json& j) { j.erase("format"); }},
      {"unknown object in goal", ": goal[1]: unknown object 'ghost' (not in objects)",
       [](Json& j) { j["goal"][1] = "(clean ghost)"; }},
      {"unknown type", ": objects[0].type: 'unicorn' is not a type of the vocabulary",
       [](Json& j) { j["objects"][0]["type"] = "unicorn"; }},
      {"wrong arity", ": goal[0]: 'clean' takes 1 argument(s), got 2",
       [](Json& j) { j["goal"][0] = "(clean f0 f1)"; }},
      {"unknown predicate", ": goal[0]: unknown predicate 'levitating' (not in the vocabulary)",
       [](Json& j) { j["goal"][0] = "(levitating f0)"; }},
      {"argument of the wrong type",
       ": goal[0]: argument 1 of 'clean' must be of type item, and 'sink' is a sink",
       [](Json& j) { j["goal"][0] = "(clean sink)"; }},
      {"not an atom", ": goal[0]: 'clean f0' is not an atom like \"(on b1 b0)\"",
       [](Json& j) { j["goal"][0] = "clean f0"; }},
      {"goal not an array", ": goal: expected an array", [](Json& j) { j["goal"] = "(clean f0)"; }},
      {"object naming no body or fixture",
       ": objects[0].name: 'ghost' names no body or fixture of the scene",
       [](Json& j) { j["objects"][0]["name"] = "ghost"; }},
      {"duplicate object", ": objects[2].name: object 'f0' is declared twice",
       [](Json& j) { j["objects"][2]["name"] = "f0"; }},
      {"body typed as a place",
       ": objects[1].type: 'f0' is a body of the scene, so its type must be a kind of item, not "
       "'sink'",
       [](Json& j) { j["objects"][1]["type"] = "sink"; }},
      {"fixture typed as an item",
       ": objects[0].type: 'sink' is a fixture of the scene, so its type must be a kind of place",
       [](Json& j) { j["objects"][0]["type"] = "food"; }},
      {"name with a space", ": objects[1].name: object 'f 0' is not a PDDL name",
       [](Json& j) { j["objects"][1]["name"] = "f 0"; }},
      {"empty task", ": task: task name '' is not a PDDL name", [](Json& j) { j["task"] = ""; }},
      {"scene error", ": scene: missing field 'robot'", [](Json& j) { j["scene"].erase("robot"); }},
      {"non-string task", ": task: expected a string, got 7", [](Json& j) { j["task"] = 7; }},
  };
  for (const Case& c : cases) {
    Json j = good;
    c.damage(j);
    const std::string e = load_error(j.dump(1), path);
    EXPECT_EQ(e.rfind(path + ":", 0), 0u) << c.name << ": " << e;
    EXPECT_NE(e.find(c.expected), std::string::npos)
        << c.name << ": expected '" << c.expected << "', got '" << e << "'";
  }
  // Texts no JSON writer makes.
  EXPECT_NE(
      load_error("{\"format\": \"domain-infer/tamp-problem@1\", ", path).find(": invalid JSON"),
      std::string::npos);
  EXPECT_NE(load_error("", path).find(": invalid JSON"), std::string::npos);
  // A pose out of range: JSON text has no infinity, and a number beyond double is invalid JSON.
  std::string text = good.dump(1);
  const std::string x = "\"position\": [\n";
  const std::size_t at = text.find(x, text.find("\"bodies\""));
  ASSERT_NE(at, std::string::npos);
  const std::size_t number = at + x.size();
  text.replace(number, text.find(',', number) - number, "1e999");
  const std::string e = load_error(text, path);
  EXPECT_NE(e.find(": invalid JSON"), std::string::npos) << e;
  EXPECT_NE(e.find("number overflow"), std::string::npos) << e;
  // In memory a pose can be non-finite.
  Json nan = good;
  nan["scene"]["bodies"][0]["pose"]["position"][0] = std::numeric_limits<double>::quiet_NaN();
  try {
    problem_from_json(nan, "nan.json");
    ADD_FAILURE() << "expected an InputError";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find(
                  "nan.json: scene.bodies[0].pose.position[0]: not a finite number"),
              std::string::npos)
        << e.what();
  }
}

// Every field is read through the checked readers: a value of any other kind anywhere is an
// InputError naming the file, never a library exception.
TEST(ProblemFile, AValueOfAnyKindAnywhereIsAnInputError) {
  const Json j = problem_to_json(tasks::generate("washing", 2, 0));
  const int refused = di::testing::expect_only_input_errors(
      j, [](const Json& v, const std::string& source) { return problem_from_json(v, source); });
  EXPECT_GT(refused, 500);
}

// tasks::load_problem checks the start configuration against the Panda's joint limits at load,
// naming the joint and its limits; the task's name is a label.
TEST(ProblemFile, StartOutsideTheJointLimitsIsRefusedAndAnyTaskNameLoads) {
  const std::string path = temp_path("limits.json");
  Json j = problem_to_json(tasks::generate("stacking", 2, 0));
  j["scene"]["robot"]["joints"][5] = -1.0;  // panda_joint6 is within [-0.0175, 3.7525]
  write_json_file(path, j);
  try {
    tasks::load_problem(path);
    ADD_FAILURE() << "expected an InputError";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find(path + ": scene.robot: joint 6 (panda_joint6) is -1 rad, "
                                                "outside the limits of panda [-0.0175, 3.7525]"),
              std::string::npos)
        << e.what();
  }
  // A task's name is a label (issue 21): a problem of a task nobody compiled loads.
  j = problem_to_json(tasks::generate("stacking", 2, 0));
  j["task"] = "juggling";
  write_json_file(path, j);
  EXPECT_EQ(tasks::load_problem(path).task, "juggling");
  std::filesystem::remove(path);
}

// Cut or damaged files never crash the reader: they load or throw an InputError.
TEST(ProblemFile, DamagedTextsLoadOrThrowInputErrors) {
  const std::string text = problem_to_json(tasks::generate("hanoi", 3, 0)).dump(1);
  const std::string path = temp_path("damaged.json");
  std::uint64_t state = 12345;
  auto next = [&] {
    state = state * 6364136223846793005ull + 1442695040888963407ull;
    return state >> 33;
  };
  int refused = 0;
  for (int k = 0; k < 300; ++k) {
    std::string t = text;
    if (k % 3 == 0) {
      t.resize(next() % t.size());
    } else {
      for (int m = 0; m < 1 + k % 4; ++m) {
        const char pool[] = "{}[]\":,0-9e.x ";
        t[next() % t.size()] = pool[next() % (sizeof(pool) - 1)];
      }
    }
    write_file_atomically(path, t);
    try {
      load_problem_file(path);
    } catch (const InputError&) {
      ++refused;
    } catch (const std::exception& e) {
      ADD_FAILURE() << "not an InputError: " << e.what() << "\n" << t;
    }
  }
  std::filesystem::remove(path);
  EXPECT_GT(refused, 200);
}

}  // namespace
}  // namespace di::tamp
