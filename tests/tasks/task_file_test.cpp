// Task files (task@1): the loader's errors name the field, the resolver takes names, shipped
// files and paths alike, and a file task's generator places what the file says where the hand can
// grasp it, or refuses a layout that cannot hold the objects with the reason.
#include "tasks/task_file.h"

#include <gtest/gtest.h>
#include <unistd.h>

#include <algorithm>
#include <filesystem>
#include <map>
#include <string>

#include "core/error.h"
#include "core/files.h"
#include "core/rng.h"
#include "motion/grasp.h"
#include "motion/planner.h"
#include "motion/skills.h"
#include "tamp/problem_io.h"
#include "tamp/solver.h"
#include "tamp/vocabulary.h"
#include "tasks/file_generator.h"
#include "tasks/tasks.h"
#include "world/robot.h"

namespace di::tasks {
namespace {

namespace fs = std::filesystem;

fs::path temp_dir() {
  const fs::path d = fs::temp_directory_path() / ("di-task-file-" + std::to_string(::getpid()));
  fs::create_directories(d);
  return d;
}

// A task with every kind of arrangement and goal template: food scattered, blocks in towers of 2
// with a colour each (balanced), food inside the bin, one pen; goals per kind, a tower, a
// colour-to-zone mapping.
Json example_task(const std::string& name) {
  return parse_json(R"({
    "format": "domain-infer/task@1",
    "name": ")" + name + R"(",
    "description": "a test of every part of the format",
    "objects": {"min": 2, "max": 8},
    "reference_domain": "dom.pddl",
    "rules": ["no-larger-on-smaller"],
    "fixtures": [
      {"name": "bin", "kind": "bin", "type": "bin", "position": [0.2, -0.48],
       "size": [0.36, 0.36, 0.06]},
      {"name": "zone-red", "kind": "zone", "type": "zone", "position": [0.22, 0.46],
       "size": [0.26, 0.26, 0.0]},
      {"name": "zone-blue", "kind": "zone", "type": "zone", "position": [0.5, 0.3],
       "size": [0.16, 0.16, 0.0], "objects": [5, 8]}
    ],
    "kinds": [
      {"name": "block", "type": "block", "prefix": "b", "shape": "box", "side": [0.04, 0.046],
       "properties": {"color": {"values": [0, 1], "assign": "balanced"}, "mass": [0.1, 0.5]},
       "count": "objects", "arrangement": {"towers": {"height": 2}}},
      {"name": "food", "type": "food", "prefix": "f", "shape": "cylinder",
       "radius": [0.019, 0.023], "height": [0.035, 0.042], "properties": {"dirt": 0.8},
       "count": [1, 2], "arrangement": {"inside": {"fixture": "bin"}}},
      {"name": "snack", "type": "food", "prefix": "s", "shape": "cylinder", "radius": 0.02,
       "height": 0.04, "count": 2, "arrangement": {"scattered": {"radius": [0.4, 0.6]}}},
      {"name": "pen", "type": "pen", "shape": "cylinder", "radius": 0.007, "height": 0.1,
       "count": 1, "arrangement": {"scattered": {"clearance": 0.115}}}
    ],
    "goal": [
      {"each": "food", "atom": ["clean", "?"]},
      {"tower": "snack", "base": ["in", "?", "zone-red"]},
      {"each": "block", "property": "color", "cases": [
        {"value": 0, "atom": ["in", "?", "zone-red"]},
        {"value": 1, "atom": ["labeled", "?"]}]}
    ]
  })",
                    "example");
}

TEST(TaskFile, LoadsWhatItSaysAndRoundTrips) {
  const TaskDefinition d = task_definition_from_json(example_task("example"), "dir/example.json");
  EXPECT_EQ(d.name, "example");
  EXPECT_EQ(d.kind, "composed");
  EXPECT_EQ(d.min_objects, 2);
  EXPECT_EQ(d.max_objects, 8);
  EXPECT_EQ(d.reference_domain_path, (fs::path("dir") / "dom.pddl").string());
  ASSERT_EQ(d.kinds.size(), 4u);
  EXPECT_TRUE(d.kinds[0].counted);
  EXPECT_TRUE(d.kinds[0].cube);
  EXPECT_EQ(d.kinds[0].arrangement.kind, Arrangement::Kind::kTowers);
  EXPECT_FALSE(d.kinds[1].counted);
  EXPECT_EQ(d.kinds[1].extra.min, 1);
  EXPECT_EQ(d.kinds[1].extra.max, 2);
  EXPECT_EQ(d.kinds[3].single_name(), std::optional<std::string>("pen"));
  ASSERT_EQ(d.goal.size(), 3u);
  EXPECT_EQ(d.goal[2].kind, GoalTemplate::Kind::kByProperty);
  // Properties in alphabetical order: the order they are drawn in.
  EXPECT_EQ(d.kinds[0].properties[0].name, "color");
  const Json written = task_definition_to_json(d);
  EXPECT_EQ(task_definition_to_json(task_definition_from_json(written, "dir/example.json")).dump(),
            written.dump());
}

TEST(TaskFile, ShippedFilesLoadAndRoundTrip) {
  int files = 0;
  for (const auto& entry : fs::directory_iterator(fs::path(DI_SOURCE_DIR) / "data/tasks")) {
    const TaskDefinition d = load_task_file(entry.path().string());
    EXPECT_EQ(d.name, entry.path().stem().string());
    EXPECT_NO_THROW(check_definition(d)) << entry.path();
    const Json j = task_definition_to_json(d);
    EXPECT_EQ(task_definition_to_json(task_definition_from_json(j, entry.path().string())).dump(),
              j.dump());
    ++files;
  }
  EXPECT_GE(files, 7);  // the paper's three composed tasks and at least four new ones
}

// Each bad field is refused with the file and the field's path in the message.
TEST(TaskFile, BadFieldsAreRefusedNamingTheirPath) {
  struct Case {
    const char* what;
    std::function<void(Json&)> edit;
    const char* message;
  };
  const std::vector<Case> cases = {
      {"tag", [](Json& j) { j["format"] = "domain-infer/task@2"; }, "t.json: "},
      {"no name", [](Json& j) { j.erase("name"); }, "t.json: missing field 'name'"},
      {"name", [](Json& j) { j["name"] = "a b"; }, "t.json: name: 'a b' is not a name"},
      {"range", [](Json& j) { j["objects"]["min"] = 9; }, "t.json: objects: min 9 is above max 8"},
      {"count", [](Json& j) { j["objects"]["max"] = 1.5; }, "t.json: objects.max: "},
      {"rule", [](Json& j) { j["rules"][0] = "gravity"; },
       "t.json: rules[0]: unknown rule 'gravity'"},
      {"fixture kind", [](Json& j) { j["fixtures"][0]["kind"] = "oven"; },
       "t.json: fixtures[0].kind: unknown fixture kind 'oven'"},
      {"fixture type", [](Json& j) { j["fixtures"][0]["type"] = "block"; },
       "t.json: fixtures[0].type: 'block' is not a kind of place"},
      {"fixture twice", [](Json& j) { j["fixtures"][2]["name"] = "bin"; },
       "t.json: fixtures[2].name: fixture 'bin' is declared twice"},
      {"position", [](Json& j) { j["fixtures"][1]["position"] = Json::array({0.1}); },
       "t.json: fixtures[1].position: "},
      {"kind type", [](Json& j) { j["kinds"][0]["type"] = "sink"; },
       "t.json: kinds[0].type: 'sink' is not a kind of item"},
      {"shape", [](Json& j) { j["kinds"][0]["shape"] = "sphere"; },
       "t.json: kinds[0].shape: unknown shape 'sphere'"},
      {"side and size",
       [](Json& j) {
         j["kinds"][0]["size"] = Json::array({0.04, 0.04, 0.04});
       },
       "t.json: kinds[0]: a box takes \"side\""},
      {"empty range",
       [](Json& j) {
         j["kinds"][0]["side"] = Json::array({0.05, 0.04});
       },
       "t.json: kinds[0].side: the range [0.05, 0.04] is empty"},
      {"property", [](Json& j) { j["kinds"][0]["properties"]["color"]["assign"] = "fair"; },
       "t.json: kinds[0].properties.color.assign: expected \"random\" or \"balanced\""},
      {"count word", [](Json& j) { j["kinds"][1]["count"] = "lots"; },
       "t.json: kinds[1].count: expected \"objects\""},
      {"no counted kind", [](Json& j) { j["kinds"][0]["count"] = 3; },
       "t.json: kinds: no kind has \"count\": \"objects\""},
      {"arrangement",
       [](Json& j) {
         j["kinds"][0]["arrangement"] = {{"heaped", Json::object()}};
       },
       "t.json: kinds[0].arrangement: unknown arrangement 'heaped'"},
      {"inside what", [](Json& j) { j["kinds"][1]["arrangement"]["inside"]["fixture"] = "oven"; },
       "t.json: kinds[1].arrangement.inside.fixture: 'oven' is no fixture of the task"},
      {"tower height", [](Json& j) { j["kinds"][0]["arrangement"]["towers"]["height"] = 0; },
       "t.json: kinds[0].arrangement.towers.height: "},
      {"prefix", [](Json& j) { j["kinds"][2]["prefix"] = "b"; },
       "t.json: kinds[2].prefix: prefix 'b' is another kind's too"},
      {"no prefix", [](Json& j) { j["kinds"][2].erase("prefix"); },
       "t.json: kinds[2]: a kind of more than one object needs a \"prefix\""},
      {"goal kind", [](Json& j) { j["goal"][0]["each"] = "cake"; },
       "t.json: goal[0].each: 'cake' is no kind of the task"},
      {"predicate", [](Json& j) { j["goal"][0]["atom"][0] = "tasty"; },
       "t.json: goal[0].atom[0]: unknown predicate 'tasty'"},
      {"arity",
       [](Json& j) {
         j["goal"][0]["atom"] = Json::array({"clean", "?", "bin"});
       },
       "t.json: goal[0].atom: 'clean' takes 1 argument(s), got 2"},
      {"argument", [](Json& j) { j["goal"][1]["base"][2] = "nowhere"; },
       "t.json: goal[1].base[2]: 'nowhere' is neither \"?\""},
      {"argument type",
       [](Json& j) {
         j["goal"][1]["base"] = Json::array({"in", "?", "pen"});
       },
       "t.json: goal[1].base[2]: argument 2 of 'in' must be of type place, and 'pen' is a pen"},
      {"no object",
       [](Json& j) {
         j["goal"][0]["atom"] = Json::array({"in", "pen", "bin"});
       },
       "t.json: goal[0].atom: the atom names no \"?\""},
      {"case", [](Json& j) { j["goal"][2]["cases"].erase(1); },
       "t.json: goal[2].cases: no case for color = 1"},
      {"property goal", [](Json& j) { j["goal"][2]["property"] = "mass"; },
       "t.json: goal[2].property: kind 'block' has no property 'mass' with a list of values"},
  };
  for (const Case& c : cases) {
    Json j = example_task("example");
    c.edit(j);
    try {
      (void)task_definition_from_json(j, "t.json");
      ADD_FAILURE() << c.what << ": loaded";
    } catch (const InputError& e) {
      EXPECT_NE(std::string(e.what()).find(c.message), std::string::npos)
          << c.what << ": " << e.what();
    }
  }
}

// What needs the world is checked when the task is resolved.
TEST(TaskFile, WhatTheWorldCannotDoIsRefusedWhenResolved) {
  const fs::path dir = temp_dir();
  write_file_atomically((dir / "dom.pddl").string(), "(define (domain d))");
  const auto refused = [&](const std::function<void(Json&)>& edit, const std::string& message) {
    Json j = example_task("refused");
    edit(j);
    const std::string path = (dir / "refused.json").string();
    write_file_atomically(path, j.dump());
    TaskDefinition d = load_task_file(path);
    try {
      check_definition(d);
      ADD_FAILURE() << message << ": accepted";
    } catch (const InputError& e) {
      EXPECT_NE(std::string(e.what()).find(path + ": " + message), std::string::npos) << e.what();
    }
  };
  refused([](Json& j) { j["kinds"][2]["radius"] = 0.05; },
          "kinds[2] (snack): up to 0.100 m across, wider than the gripper grasps");
  refused(
      [](Json& j) {
        j["fixtures"][0]["position"] = Json::array({0.2, -0.9});
      },
      "fixtures[0] (bin): it does not stand on the table");
  refused(
      [](Json& j) {
        j["fixtures"][1]["position"] = Json::array({0.1, 0.0});
      },
      "fixtures[1] (zone-red): its centre is 0.10 m from the robot base");
  refused(
      [](Json& j) {
        j["fixtures"][2]["position"] = Json::array({0.22, 0.46});
      },
      "fixtures[2] (zone-blue): it overlaps zone-red");
  refused(
      [](Json& j) {
        j["kinds"][2]["arrangement"]["scattered"]["radius"] = {0.5, 0.84};
      },
      "kinds[2].arrangement.scattered.radius: [0.5, 0.84] m from the base");
  refused([](Json& j) { j["reference_domain"] = "missing.pddl"; },
          "reference_domain: no such file");
}

// Every problem of the example task, at every count, holds what the file says, and every clear
// body in it can be grasped from above (the hand meets nothing on the way down).
TEST(TaskFile, GeneratesWhatTheFileSaysWhereTheHandCanGraspIt) {
  const TaskDefinition d = task_definition_from_json(example_task("example"), "example.json");
  const world::Robot robot = world::Robot::panda();
  motion::MotionPlanner planner;
  Rng rng(0);
  motion::SkillContext context(robot, planner, rng);
  const tamp::Vocabulary& v = tamp::Vocabulary::standard();
  for (int n = d.min_objects; n <= d.max_objects; ++n) {
    for (std::uint64_t seed = 0; seed < 3; ++seed) {
      const std::string id = "n=" + std::to_string(n) + " seed=" + std::to_string(seed);
      const tamp::TampProblem p = generate_from_definition(d, n, seed);
      EXPECT_EQ(p.name, "example-n" + std::to_string(n) + "-s" + std::to_string(seed));
      EXPECT_EQ(p.scene.find_fixture("zone-blue") >= 0, n >= 5) << id;
      int blocks = 0, red = 0, food = 0;
      for (const world::Body& b : p.scene.bodies) {
        if (b.name[0] == 'b') {
          ++blocks;
          red += b.properties.at("color") == 0.0;
          EXPECT_GE(b.extents.x(), 0.04);
          EXPECT_LE(b.extents.x(), 0.046);
        }
        if (b.name[0] == 'f') {
          ++food;
          EXPECT_TRUE(v.holds(p.scene, {"in", {b.name, "bin"}})) << id << ": " << b.name;
          EXPECT_EQ(b.properties.at("dirt"), 0.8);
        }
      }
      EXPECT_EQ(blocks, n) << id;
      EXPECT_LE(std::abs(2 * red - n), 1) << id << ": balanced colours";
      EXPECT_GE(food, 1);
      EXPECT_LE(food, 2);
      EXPECT_GE(p.scene.find_body("pen"), 0) << id;
      EXPECT_GE(p.scene.find_body("s1"), 0) << id;
      // Towers of at most two: nothing rests on a block that rests on another.
      for (std::size_t i = 0; i < p.scene.bodies.size(); ++i)
        for (const int j : world::bodies_on(p.scene, static_cast<int>(i)))
          EXPECT_TRUE(world::bodies_on(p.scene, j).empty()) << id;
      // The goal: clean food, the snack tower on the red zone, each block by its colour.
      EXPECT_TRUE(
          std::count(p.goal.begin(), p.goal.end(), tamp::NamedAtom{"in", {"s0", "zone-red"}}) == 1)
          << id;
      EXPECT_TRUE(std::count(p.goal.begin(), p.goal.end(), tamp::NamedAtom{"on", {"s1", "s0"}}) ==
                  1)
          << id;
      EXPECT_EQ(static_cast<int>(p.goal.size()), food + 2 + n) << id;
      for (std::size_t i = 0; i < p.scene.bodies.size(); ++i) {
        const auto blocker = motion::grasp_blocker(context, p.scene, static_cast<int>(i));
        EXPECT_FALSE(blocker) << id << ": " << p.scene.bodies[i].name << " blocked by "
                              << blocker.value_or("");
      }
      // It reads back as a problem file (objects of the right kinds, goals typed).
      EXPECT_NO_THROW(tamp::problem_from_json(tamp::problem_to_json(p), id));
      EXPECT_FALSE(tamp::goal_holds(v, p, p.scene)) << id;
    }
  }
  EXPECT_THROW(generate_from_definition(d, 9, 0), InputError);
  EXPECT_THROW(generate_from_definition(d, 1, 0), InputError);
}

TEST(TaskFile, ALayoutThatCannotHoldTheObjectsIsRefusedWithTheReason) {
  Json j = example_task("crowded");
  j["objects"]["max"] = 30;
  j["kinds"][2]["count"] = "objects";
  j["kinds"][2]["arrangement"] = {{"scattered", {{"radius", {0.4, 0.45}}, {"bearing", 0.2}}}};
  const TaskDefinition d = task_definition_from_json(j, "crowded.json");
  try {
    (void)generate_from_definition(d, 30, 0);
    FAIL() << "30 snacks fit in a small band";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("crowded-n30-s0: no free spot on the table"),
              std::string::npos)
        << e.what();
    EXPECT_NE(std::string(e.what()).find("the layout cannot hold 30 objects"), std::string::npos)
        << e.what();
  }
}

// Names, shipped files and paths resolve through one resolver; a task file's name is then known
// to every lookup, and may not take another task's name.
TEST(TaskFile, TheResolverTakesNamesShippedFilesAndPaths) {
  const fs::path dir = temp_dir();
  write_file_atomically((dir / "dom.pddl").string(),
                        read_file(std::string(DI_SOURCE_DIR) + "/data/domains/labeling.pddl"));
  EXPECT_TRUE(is_task_file_reference("a/b"));
  EXPECT_TRUE(is_task_file_reference("t.json"));
  EXPECT_FALSE(is_task_file_reference("wash-then-bin"));

  const TaskInfo& shipped = find_task("wash-then-bin");
  EXPECT_FALSE(shipped.paper);
  EXPECT_NE(shipped.file.find("data/tasks/wash-then-bin.json"), std::string::npos);
  EXPECT_NE(shipped.reference_domain.find("wash-then-bin.pddl"), std::string::npos);
  EXPECT_EQ(&find_task(shipped.file), &shipped);  // the same file by its path
  const std::vector<TaskInfo> listed = shipped_tasks();
  EXPECT_TRUE(std::any_of(listed.begin(), listed.end(),
                          [](const TaskInfo& t) { return t.name == "wash-then-bin"; }));
  EXPECT_TRUE(
      std::none_of(listed.begin(), listed.end(), [](const TaskInfo& t) { return t.paper; }));
  // The paper's composed tasks are shipped task files too.
  EXPECT_NE(find_task("labeling").file.find("data/tasks/labeling.json"), std::string::npos);
  EXPECT_TRUE(find_task("labeling").paper);

  EXPECT_EQ(known_task("my-task"), nullptr);
  const std::string path = (dir / "my-task.json").string();
  write_file_atomically(path, example_task("my-task").dump());
  const TaskInfo& mine = find_task(path);
  EXPECT_EQ(mine.name, "my-task");
  EXPECT_EQ(mine.file, path);
  EXPECT_FALSE(mine.fingerprint.empty());
  ASSERT_NE(known_task("my-task"), nullptr);
  EXPECT_EQ(generate("my-task", 3, 0).rules.size(), 1u);  // its rule
  EXPECT_EQ(oracle_domain("my-task").name, "labeling");
  EXPECT_EQ(default_validation_objects(path), 3);
  // A problem file naming it gets its rule; one naming a task nobody knows is a label.
  tamp::TampProblem p = generate(path, 2, 1);
  EXPECT_EQ(p.task, "my-task");
  tamp::save_problem_file(p, (dir / "p.json").string());
  EXPECT_EQ(load_problem((dir / "p.json").string()).rules.size(), 1u);
  p.task = "juggling";
  tamp::save_problem_file(p, (dir / "p.json").string());
  const tamp::TampProblem labelled = load_problem((dir / "p.json").string());
  EXPECT_EQ(labelled.task, "juggling");
  EXPECT_TRUE(labelled.rules.empty());
  EXPECT_THROW(oracle_domain("juggling"), InputError);

  // Another definition under a name already taken is refused, naming both.
  Json other = example_task("my-task");
  other["description"] = "another one";
  write_file_atomically((dir / "other.json").string(), other.dump());
  try {
    (void)find_task((dir / "other.json").string());
    FAIL() << "two definitions of my-task";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("name: 'my-task' is already the task of " + path),
              std::string::npos)
        << e.what();
  }
  // The same definition under another path is that task.
  write_file_atomically((dir / "copy.json").string(), example_task("my-task").dump());
  EXPECT_EQ(&find_task((dir / "copy.json").string()), &mine);
  write_file_atomically((dir / "stacking.json").string(), example_task("stacking").dump());
  try {
    (void)find_task((dir / "stacking.json").string());
    FAIL() << "a task file named stacking";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("'stacking' is already the task compiled into"),
              std::string::npos)
        << e.what();
  }
  try {
    (void)find_task("juggling");
    FAIL() << "juggling";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("unknown task 'juggling' (known: stacking"),
              std::string::npos)
        << e.what();
    EXPECT_NE(std::string(e.what()).find("task files: "), std::string::npos) << e.what();
  }
  EXPECT_THROW(find_task((dir / "absent.json").string()), InputError);
  fs::remove_all(dir);
}

}  // namespace
}  // namespace di::tasks
