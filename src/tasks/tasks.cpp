#include "tasks/tasks.h"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <map>
#include <mutex>
#include <numeric>
#include <optional>
#include <stdexcept>

#include "core/data_dir.h"
#include "core/error.h"
#include "core/rng.h"
#include "pddl/parser.h"
#include "tamp/problem_io.h"
#include "world/robot.h"

namespace di::tasks {

using tamp::NamedAtom;
using tamp::ObjectDecl;
using tamp::TampProblem;
using world::Body;
using world::Fixture;
using world::make_pose;
using world::Scene;

namespace {

std::uint64_t fnv(std::string_view s) {
  std::uint64_t h = 1469598103934665603ull;
  for (const char c : s)
    h = (h ^ static_cast<unsigned char>(c)) * 1099511628211ull;
  return h;
}

// Clearance from a body's centre that keeps a tall neighbour out of the way of the hand, which
// reaches 10 cm to either side of the fingers (plus the collision margin and some slack).
constexpr double kHandReach = 0.115;

// The paper's largest problem. Problems of up to this many objects keep the paper-sized layout
// below exactly (the shipped data, demonstrations, models and measured figures depend on them);
// larger ones get a denser layout over a wider region.
constexpr int kPaperMaxObjects = 9;

// Where free spots for bodies on the table are drawn: radius and bearing from the robot base, and
// the clearance between a new body's edge and a neighbour's centre.
struct Layout {
  double r_min = 0.36;
  double r_max = 0.64;
  double bearing = 0.6;
  double clearance = 0.075;
  double tower_clearance = kHandReach;
};

// Beyond the paper's sizes: a wider band in front of the robot, still within comfortable reach of
// a top grasp, and less room between bodies (the fingers still fit beside a neighbour at some
// yaw). A tower's neighbours keep the hand's reach.
Layout layout_for(int n) {
  if (n <= kPaperMaxObjects)
    return {};
  return {0.32, 0.68, 0.95, 0.06, kHandReach};
}

struct Builder {
  TampProblem p;
  Rng rng;
  Layout layout;
  // A spot new bodies keep clear of (where a tall tower will grow).
  std::optional<Eigen::Vector2d> keep_away;
  double keep_distance = 0.0;
  Builder(std::string_view task, int n, std::uint64_t seed)
      : rng(fnv(task) ^ (seed * 0x9E3779B97F4A7C15ull) ^ (static_cast<std::uint64_t>(n) << 40)),
        layout(layout_for(n)) {
    p.task = std::string(task);
    p.name = fmt::format("{}-n{}-s{}", task, n, seed);
    p.scene = world::make_empty_scene(world::Robot::panda().home());
  }

  void fixture(const std::string& name, Fixture::Kind kind, Eigen::Vector3d size, double x,
               double y, const std::string& type) {
    p.scene.fixtures.push_back({name, kind, size, make_pose(x, y, p.scene.table.top()), {}});
    p.objects.push_back({name, type});
  }

  Body block(const std::string& name) {
    Body b;
    b.name = name;
    const double s = rng.uniform(0.04, 0.046);
    b.extents = {s, s, s};
    b.properties = {{"mass", rng.uniform(0.1, 0.5)}};
    return b;
  }
  Body food(const std::string& name) {
    Body b;
    b.name = name;
    b.kind = Body::Kind::Cylinder;
    const double r = rng.uniform(0.019, 0.023);
    b.extents = {2 * r, 2 * r, rng.uniform(0.035, 0.042)};
    b.properties = {{"dirt", rng.uniform(0.5, 1.0)},
                    {"temperature", 20.0},
                    {"doneness", 0.0},
                    {"mass", rng.uniform(0.05, 0.4)}};
    return b;
  }

  // A free spot for a body's footprint in front of the robot, away from bodies and fixtures, at
  // least `clearance` from a neighbour's centre beyond the body's radius (the layout's when
  // negative). Throws when there is none (never seen on the shipped tasks' object ranges).
  Eigen::Vector2d spot(double radius, double clearance = -1.0) {
    if (clearance < 0.0)
      clearance = layout.clearance;
    for (int attempt = 0; attempt < 4000; ++attempt) {
      const double r = rng.uniform(layout.r_min, layout.r_max);
      const double a = rng.uniform(-layout.bearing, layout.bearing);
      const Eigen::Vector2d q(r * std::cos(a), r * std::sin(a));
      bool free = true;
      for (const Body& o : p.scene.bodies) {
        free = free && (o.pose.translation().head<2>() - q).norm() > radius + clearance;
      }
      if (keep_away)
        free = free && (*keep_away - q).norm() > keep_distance;
      for (const Fixture& f : p.scene.fixtures) {
        // The hand reaches 10 cm to either side of the fingers, low enough to hit a tall fixture.
        const double keep = std::max(radius + 0.04, f.extents.z() > 0.04 ? kHandReach : 0.0);
        const Eigen::Vector3d local = f.pose.inverse() * Eigen::Vector3d(q.x(), q.y(), 0.0);
        free = free && (std::abs(local.x()) > f.extents.x() / 2 + keep ||
                        std::abs(local.y()) > f.extents.y() / 2 + keep);
      }
      if (free)
        return q;
    }
    throw std::runtime_error(fmt::format(
        "{}: no free spot on the table for another body of radius {:.3f} m", p.name, radius));
  }

  // Puts a body on the table at a free spot, or on top of `below` when given.
  void place(Body b, const std::string& type, const Body* below = nullptr,
             double clearance = -1.0) {
    const double yaw = rng.uniform(-0.6, 0.6);
    if (below) {
      const Eigen::Vector3d c = below->pose.translation();
      b.pose = make_pose(c.x(), c.y(), world::top_z(*below) + b.height() / 2,
                         world::yaw_of(below->pose));
    } else {
      const Eigen::Vector2d q = spot(std::max(b.extents.x(), b.extents.y()) / 2, clearance);
      b.pose = make_pose(q.x(), q.y(), p.scene.table.top() + b.height() / 2, yaw);
    }
    p.objects.push_back({b.name, type});
    p.scene.bodies.push_back(std::move(b));
  }

  // Bodies in towers of at most `height`, far enough apart for the hand to reach between them;
  // returns the towers bottom first.
  std::vector<std::vector<int>> towers(std::vector<Body> bodies, const std::string& type,
                                       int height) {
    std::vector<std::vector<int>> out;
    const int n = static_cast<int>(bodies.size());
    const int count = (n + height - 1) / height;
    for (int t = 0; t < count; ++t)
      out.emplace_back();
    for (int i = 0; i < n; ++i)
      out[static_cast<std::size_t>(i % count)].push_back(i);
    for (const auto& tower : out) {
      const Body* below = nullptr;
      for (const int i : tower) {
        place(bodies[static_cast<std::size_t>(i)], type, below, layout.tower_clearance);
        below = &p.scene.bodies.back();
      }
    }
    return out;
  }

  void goal(std::string predicate, std::vector<std::string> args) {
    p.goal.push_back({std::move(predicate), std::move(args)});
  }

  // Beyond the paper's sizes the sink holds up to 20 food items side by side: it is larger, and
  // moved in from the table's edge.
  void sink(int n) {
    if (n > kPaperMaxObjects)
      fixture("sink", Fixture::Kind::Sink, {0.48, 0.48, 0.035}, 0.28, 0.44, "sink");
    else
      fixture("sink", Fixture::Kind::Sink, {0.40, 0.40, 0.035}, 0.3, 0.46, "sink");
  }
  void stove() { fixture("stove", Fixture::Kind::Stove, {0.40, 0.40, 0.02}, 0.3, -0.46, "stove"); }
};

std::string item_name(const char* prefix, int i) {
  return fmt::format("{}{}", prefix, i);
}

// The tasks that cannot hold 20 objects, where they stop and why (measured with the oracle domain
// and the strict solver under `bench tasks`' 30 s limit).
constexpr int kStackingMax = 17;
constexpr const char* kStackingReason =
    "a tower of more than 17 blocks (about 0.75 m) puts the next block above the Panda's reach "
    "from above, even with the tower at 0.30-0.33 m from the base where the arm reaches highest";
constexpr int kHanoiMax = 12;
constexpr const char* kHanoiReason =
    "the shortest plan has 2^n - 1 moves (4,095 at 12 discs; the oracle's solves take about 12 s "
    "at 12 and 27 s at 13 against the 30 s limit), and the discs must stay between 2.8 and 6.8 cm, "
    "what the gripper grasps, so beyond 9 they differ by less and less";
constexpr int kCookingMax = 17;
constexpr const char* kCookingReason =
    "the oracle's plans wash the items in the sink before any is cooked, and beyond 17 the sink "
    "(48 cm, all the room beside the stove) is so crowded that the fingers can no longer reach in "
    "around an item to take it out";
constexpr int kPlateMax = 18;
constexpr const char* kPlateReason =
    "a pile of more than 18 food items on the plate (about 0.72 m) puts the next one above the "
    "Panda's reach from above, even with the plate near the base where the arm reaches highest";

TampProblem stacking(Builder& b, int n) {
  // The tower grows on b0: the others start well away from it, so that the arm can reach them
  // beside a tall tower.
  if (n > kPaperMaxObjects) {
    // A tall tower grows where the arm reaches highest from above: near the base, ahead of it.
    const Layout wide = b.layout;
    b.layout = {0.30, 0.33, 0.3, wide.clearance, wide.tower_clearance};
    b.place(b.block("b0"), "block");
    b.layout = wide;
  } else {
    b.place(b.block("b0"), "block");
  }
  b.keep_away = b.p.scene.bodies.back().pose.translation().head<2>();
  b.keep_distance = 0.2;
  for (int i = 1; i < n; ++i)
    b.place(b.block(item_name("b", i)), "block");
  for (int i = 1; i < n; ++i)
    b.goal("on", {item_name("b", i), item_name("b", i - 1)});
  return b.p;
}

TampProblem unstacking(Builder& b, int n) {
  std::vector<Body> blocks;
  for (int i = 0; i < n; ++i)
    blocks.push_back(b.block(item_name("b", i)));
  b.towers(blocks, "block", n <= 5 ? 5 : 4);
  for (int i = 0; i < n; ++i)
    b.goal("on-table", {item_name("b", i)});
  return b.p;
}

TampProblem sorting(Builder& b, int n) {
  if (n > kPaperMaxObjects) {
    // Room for up to ten blocks in each zone.
    b.fixture("zone-red", Fixture::Kind::Zone, {0.36, 0.36, 0.0}, 0.24, 0.44, "zone");
    b.fixture("zone-blue", Fixture::Kind::Zone, {0.36, 0.36, 0.0}, 0.24, -0.44, "zone");
  } else {
    b.fixture("zone-red", Fixture::Kind::Zone, {0.26, 0.26, 0.0}, 0.22, 0.46, "zone");
    b.fixture("zone-blue", Fixture::Kind::Zone, {0.26, 0.26, 0.0}, 0.22, -0.46, "zone");
  }
  std::vector<int> colour(static_cast<std::size_t>(n));
  for (int i = 0; i < n; ++i)
    colour[static_cast<std::size_t>(i)] = i % 2;
  std::shuffle(colour.begin(), colour.end(), b.rng.engine());
  for (int i = 0; i < n; ++i) {
    Body blk = b.block(item_name("b", i));
    blk.properties["color"] = colour[static_cast<std::size_t>(i)];
    b.place(blk, "block");
    b.goal("in", {blk.name, colour[static_cast<std::size_t>(i)] == 0 ? "zone-red" : "zone-blue"});
  }
  return b.p;
}

TampProblem washing(Builder& b, int n) {
  b.sink(n);
  for (int i = 0; i < n; ++i) {
    b.place(b.food(item_name("f", i)), "food");
    b.goal("clean", {item_name("f", i)});
  }
  return b.p;
}

TampProblem grilling(Builder& b, int n) {
  b.stove();
  for (int i = 0; i < n; ++i) {
    b.place(b.food(item_name("f", i)), "food");
    b.goal("cooked", {item_name("f", i)});
  }
  return b.p;
}

TampProblem cooking(Builder& b, int n) {
  b.sink(n);
  b.stove();
  if (n > kPaperMaxObjects) {
    // The sink and the stove take much of the band: a wider one, with less room between items.
    b.layout.r_min = 0.30;
    b.layout.r_max = 0.70;
    b.layout.clearance = 0.055;
  }
  for (int i = 0; i < n; ++i) {
    b.place(b.food(item_name("f", i)), "food");
    b.goal("clean", {item_name("f", i)});
    b.goal("cooked", {item_name("f", i)});
  }
  return b.p;
}

TampProblem table_cleaning(Builder& b, int n) {
  b.fixture("bin", Fixture::Kind::Bin, {0.36, 0.36, 0.06}, 0.2, 0.48, "bin");
  // One bin holds about ten items: beyond the paper's sizes a second one, on the other side,
  // takes every other item.
  const bool two_bins = n > kPaperMaxObjects;
  if (two_bins)
    b.fixture("bin2", Fixture::Kind::Bin, {0.36, 0.36, 0.06}, 0.2, -0.48, "bin");
  for (int i = 0; i < n; ++i) {
    const bool is_food = b.rng.bernoulli(0.5);
    const std::string name = item_name(is_food ? "f" : "b", i);
    b.place(is_food ? b.food(name) : b.block(name), is_food ? "food" : "block");
    b.goal("in", {name, two_bins && i % 2 == 1 ? "bin2" : "bin"});
  }
  return b.p;
}

TampProblem painting(Builder& b, int n) {
  for (int i = 0; i < n; ++i) {
    b.place(b.block(item_name("b", i)), "block");
    b.goal("painted", {item_name("b", i)});
  }
  return b.p;
}

TampProblem hanoi(Builder& b, int n) {
  const double ys[3] = {-0.2, 0.0, 0.2};
  for (int k = 0; k < 3; ++k) {
    b.fixture(fmt::format("peg{}", k + 1), Fixture::Kind::Peg, {0.1, 0.1, 0.01}, 0.48, ys[k],
              "peg");
  }
  // d1 is the smallest; the tower starts on peg1, largest at the bottom.
  const Fixture& peg = b.p.scene.fixtures[0];
  double bottom = b.p.scene.table.top() + world::placement_region(peg).floor;
  for (int i = n; i >= 1; --i) {
    Body d;
    d.name = item_name("d", i);
    d.kind = Body::Kind::Disc;
    // Beyond the paper's sizes the discs grow by less from one to the next, so that the largest
    // is d9's 6.8 cm, which the gripper still opens around.
    const double r =
        n <= kPaperMaxObjects ? 0.014 + 0.0025 * (i - 1) : 0.014 + 0.02 * (i - 1) / (n - 1);
    d.extents = {2 * r, 2 * r, 0.02};
    d.pose = make_pose(peg.pose.translation().x(), peg.pose.translation().y(), bottom + 0.01);
    bottom += 0.02;
    b.p.objects.push_back({d.name, "disc"});
    b.p.scene.bodies.push_back(d);
  }
  for (int i = 1; i < n; ++i)
    b.goal("on", {item_name("d", i), item_name("d", i + 1)});
  b.goal("on", {item_name("d", n), "peg3"});
  return b.p;
}

std::vector<tamp::TaskRule> hanoi_rules() {
  return {{"no disc on a smaller disc", [](const Scene& s) -> std::optional<std::string> {
             for (std::size_t i = 0; i < s.bodies.size(); ++i) {
               for (const int j : world::bodies_on(s, static_cast<int>(i))) {
                 const Body& top = s.bodies[static_cast<std::size_t>(j)];
                 if (top.extents.x() > s.bodies[i].extents.x() + 1e-6) {
                   return fmt::format("{} rests on the smaller {}", top.name, s.bodies[i].name);
                 }
               }
             }
             return std::nullopt;
           }}};
}

TampProblem unpack_and_cook(Builder& b, int n) {
  b.stove();
  std::vector<Body> food;
  for (int i = 0; i < n; ++i)
    food.push_back(b.food(item_name("f", i)));
  b.towers(food, "food", 3);
  for (int i = 0; i < n; ++i)
    b.goal("cooked", {item_name("f", i)});
  return b.p;
}

TampProblem cook_and_plate(Builder& b, int n) {
  b.stove();
  if (n > kPaperMaxObjects) {
    // The tall pile on the plate needs it where the arm reaches highest from above (near the base,
    // ahead of it), with the food kept away from it like stacking's blocks.
    b.fixture("plate", Fixture::Kind::Plate, {0.12, 0.12, 0.015}, 0.27, 0.14, "plate");
    b.keep_away = Eigen::Vector2d(0.27, 0.14);
    b.keep_distance = 0.2;
  } else {
    b.fixture("plate", Fixture::Kind::Plate, {0.12, 0.12, 0.015}, 0.22, 0.42, "plate");
  }
  for (int i = 0; i < n; ++i) {
    b.place(b.food(item_name("f", i)), "food");
    b.goal("cooked", {item_name("f", i)});
  }
  b.goal("in", {"f0", "plate"});
  for (int i = 1; i < n; ++i)
    b.goal("on", {item_name("f", i), item_name("f", i - 1)});
  return b.p;
}

TampProblem labeling(Builder& b, int n) {
  std::vector<Body> blocks;
  for (int i = 0; i < n; ++i)
    blocks.push_back(b.block(item_name("b", i)));
  b.towers(blocks, "block", 3);
  Body pen;
  pen.name = "pen";
  pen.kind = Body::Kind::Cylinder;
  pen.extents = {0.014, 0.014, 0.1};
  b.place(pen, "pen", nullptr, kHandReach);
  for (int i = 0; i < n; ++i)
    b.goal("labeled", {item_name("b", i)});
  return b.p;
}

using Generator = TampProblem (*)(Builder&, int);
using Rules = std::vector<tamp::TaskRule> (*)();

struct Entry {
  TaskInfo info;
  Generator generate;
  Rules rules = nullptr;  // none when null
};

// A task of the paper's range 2-9 whose generator goes on to `max_objects`, with the reason it
// stops there when that is below 20.
TaskInfo info(std::string name, std::string kind, std::string description, int max_objects = 20,
              std::string limit_reason = {}) {
  TaskInfo t;
  t.name = std::move(name);
  t.kind = std::move(kind);
  t.min_objects = 2;
  t.max_objects = max_objects;
  t.description = std::move(description);
  t.paper_max_objects = kPaperMaxObjects;
  t.limit_reason = std::move(limit_reason);
  return t;
}

const std::vector<Entry>& entries() {
  static const std::vector<Entry> e = {
      {info("stacking", "basic", "stack the blocks into one tower in a given order", kStackingMax,
            kStackingReason),
       stacking},
      {info("unstacking", "basic", "take the towers apart: every block on the table"), unstacking},
      {info("sorting", "basic", "put red blocks in the red zone and blue ones in the blue zone"),
       sorting},
      {info("washing", "basic", "wash every food item in the sink"), washing},
      {info("grilling", "basic", "cook every food item on the stove"), grilling},
      {info("cooking", "basic", "wash and cook every food item", kCookingMax, kCookingReason),
       cooking},
      {info("table-cleaning", "basic", "put every item on the table into the bin"), table_cleaning},
      {info("painting", "basic", "paint every block"), painting},
      {info("hanoi", "basic", "move the tower of discs from peg1 to peg3, one disc at a time",
            kHanoiMax, kHanoiReason),
       hanoi, hanoi_rules},
      {info("unpack-and-cook", "composed", "unstack the piles of food and cook every item"),
       unpack_and_cook},
      {info("cook-and-plate", "composed",
            "cook every food item and stack them in order on the plate", kPlateMax, kPlateReason),
       cook_and_plate},
      {info("labeling", "composed", "unstack the piles and label every block with the pen"),
       labeling},
  };
  return e;
}

const Entry& find_entry(std::string_view name) {
  for (const Entry& e : entries())
    if (e.info.name == name)
      return e;
  std::string known;
  for (const Entry& e : entries())
    known += (known.empty() ? "" : ", ") + e.info.name;
  throw InputError(fmt::format("unknown task '{}' (known: {})", name, known));
}

}  // namespace

const std::vector<TaskInfo>& task_list() {
  static const std::vector<TaskInfo> list = [] {
    std::vector<TaskInfo> out;
    for (const Entry& e : entries())
      out.push_back(e.info);
    return out;
  }();
  return list;
}

const TaskInfo& find_task(std::string_view name) {
  return find_entry(name).info;
}

TampProblem generate(std::string_view task, int objects, std::uint64_t seed) {
  const Entry& e = find_entry(task);
  if (objects < e.info.min_objects || objects > e.info.max_objects) {
    throw InputError(fmt::format("task '{}' takes {} to {} objects, not {}", task,
                                 e.info.min_objects, e.info.max_objects, objects));
  }
  Builder b(task, objects, seed);
  TampProblem p = e.generate(b, objects);
  p.rules = task_rules(e.info.name);
  return p;
}

std::vector<TampProblem> generate_many(std::string_view task, int objects, int count,
                                       std::uint64_t first_seed) {
  std::vector<TampProblem> out;
  for (int i = 0; i < count; ++i)
    out.push_back(generate(task, objects, first_seed + static_cast<std::uint64_t>(i)));
  return out;
}

int default_validation_objects(std::string_view task) {
  const TaskInfo& info = find_task(task);
  return std::clamp(3, info.min_objects, info.max_objects);
}

std::vector<tamp::TaskRule> task_rules(std::string_view task) {
  const Entry& e = find_entry(task);
  return e.rules ? e.rules() : std::vector<tamp::TaskRule>{};
}

void check_task(std::string_view task, const std::string& file) {
  if (task.empty())
    return;
  try {
    (void)find_entry(task);
  } catch (const InputError& e) {
    throw InputError(SourceLocation{file, 0, 0}, std::string("task: ") + e.what());
  }
}

TampProblem load_problem(const std::string& path) {
  TampProblem p = tamp::load_problem_file(path);
  check_task(p.task, path);
  if (!p.task.empty())
    p.rules = task_rules(p.task);
  world::Robot::panda().check_configuration(p.scene.robot.joints, p.scene.robot.gripper,
                                            path + ": scene.robot");
  return p;
}

std::string oracle_domain_path(std::string_view task) {
  return data_path(fmt::format("domains/{}.pddl", find_task(task).name));
}

const pddl::Domain& oracle_domain(std::string_view task) {
  static std::mutex mutex;
  static std::map<std::string, pddl::Domain, std::less<>> cache;
  const std::lock_guard lock(mutex);
  const auto it = cache.find(task);
  if (it != cache.end())
    return it->second;
  pddl::Domain d = pddl::load_domain(oracle_domain_path(task));
  return cache.emplace(std::string(task), std::move(d)).first->second;
}

}  // namespace di::tasks
