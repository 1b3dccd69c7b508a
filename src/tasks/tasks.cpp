#include "tasks/tasks.h"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <deque>
#include <filesystem>
#include <map>
#include <memory>
#include <mutex>
#include <optional>
#include <stdexcept>

#include "core/data_dir.h"
#include "core/error.h"
#include "pddl/parser.h"
#include "tamp/problem_io.h"
#include "tasks/builder.h"
#include "tasks/file_generator.h"
#include "tasks/task_file.h"
#include "world/robot.h"

namespace di::tasks {

using tamp::TampProblem;
using world::Body;
using world::Fixture;
using world::make_pose;
using world::Scene;

namespace {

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
  b.keep_away.push_back({b.p.scene.bodies.back().pose.translation().head<2>(), 0.2});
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

// The rules a task may have, by the name task files give them (task_file.h known_rule_names).
tamp::TaskRule named_rule(std::string_view name) {
  if (name != "no-larger-on-smaller")
    throw std::logic_error(fmt::format("no rule '{}'", name));
  return {"no disc on a smaller disc", [](const Scene& s) -> std::optional<std::string> {
            for (std::size_t i = 0; i < s.bodies.size(); ++i) {
              for (const int j : world::bodies_on(s, static_cast<int>(i))) {
                const Body& top = s.bodies[static_cast<std::size_t>(j)];
                if (top.extents.x() > s.bodies[i].extents.x() + 1e-6) {
                  return fmt::format("{} rests on the smaller {}", top.name, s.bodies[i].name);
                }
              }
            }
            return std::nullopt;
          }};
}

using Generator = TampProblem (*)(Builder&, int);

// A task: compiled (a generator) or defined by a task file.
struct Entry {
  TaskInfo info;
  Generator generate = nullptr;
  std::shared_ptr<const TaskDefinition> definition;
  std::vector<std::string> rules;
};

// A compiled task of the paper's range 2-9 whose generator goes on to `max_objects`, with the
// reason it stops there when that is below 20.
Entry compiled(std::string name, std::string description, Generator generate, int max_objects = 20,
               std::string limit_reason = {}, std::vector<std::string> rules = {}) {
  Entry e;
  e.info.name = std::move(name);
  e.info.kind = "basic";
  e.info.min_objects = 2;
  e.info.max_objects = max_objects;
  e.info.description = std::move(description);
  e.info.paper_max_objects = kPaperMaxObjects;
  e.info.limit_reason = std::move(limit_reason);
  e.info.paper = true;
  e.info.reference_domain = data_path(fmt::format("domains/{}.pddl", e.info.name));
  e.generate = generate;
  e.rules = std::move(rules);
  return e;
}

// The paper's composed tasks, defined by their shipped task files (data/tasks/<name>.json).
constexpr const char* kComposedTasks[] = {"unpack-and-cook", "cook-and-plate", "labeling"};

std::string hex(std::uint64_t v) {
  return fmt::format("{:016x}", v);
}

std::uint64_t fnv_text(std::string_view s) {
  std::uint64_t h = 1469598103934665603ull;
  for (const char c : s)
    h = (h ^ static_cast<unsigned char>(c)) * 1099511628211ull;
  return h;
}

Entry from_file(const std::string& path, bool paper) {
  auto definition = std::make_shared<TaskDefinition>(load_task_file(path));
  check_definition(*definition);
  Entry e;
  e.info.name = definition->name;
  e.info.kind = definition->kind;
  e.info.min_objects = definition->min_objects;
  e.info.max_objects = definition->max_objects;
  e.info.description = definition->description;
  e.info.paper_max_objects = std::min(kPaperMaxObjects, definition->max_objects);
  e.info.limit_reason = definition->limit_reason;
  e.info.paper = paper;
  e.info.file = path;
  e.info.reference_domain = definition->reference_domain_path;
  e.info.fingerprint = hex(fnv_text(task_definition_to_json(*definition).dump()));
  e.rules = definition->rules;
  e.definition = std::move(definition);
  return e;
}

std::string shipped_file(std::string_view name) {
  return data_path(fmt::format("tasks/{}.json", name));
}

// Every task of the process: the twelve from the start, task files as they are resolved. Entries
// never move (a deque), so the TaskInfo references handed out stay valid.
class Registry {
 public:
  static Registry& get() {
    static Registry r;
    return r;
  }

  const std::vector<TaskInfo>& paper() const { return paper_; }

  const Entry* by_name(std::string_view name) {
    const std::lock_guard lock(mutex_);
    return by_name_locked(name);
  }

  const Entry& resolve(std::string_view task) {
    if (is_task_file_reference(task))
      return by_file(std::string(task));
    if (const Entry* e = by_name(task))
      return *e;
    std::string known;
    for (const TaskInfo& t : paper_)
      known += (known.empty() ? "" : ", ") + t.name;
    std::vector<std::string> files;
    for (const TaskInfo& t : shipped_tasks())
      files.push_back(t.name);
    throw InputError(fmt::format(
        "unknown task '{}' (known: {}; task files: {}; or the path of a "
        "task file, FILE.json)",
        task, known, files.empty() ? "none" : fmt::format("{}", fmt::join(files, ", "))));
  }

 private:
  Registry() {
    add(compiled("stacking", "stack the blocks into one tower in a given order", stacking,
                 kStackingMax, kStackingReason));
    add(compiled("unstacking", "take the towers apart: every block on the table", unstacking));
    add(compiled("sorting", "put red blocks in the red zone and blue ones in the blue zone",
                 sorting));
    add(compiled("washing", "wash every food item in the sink", washing));
    add(compiled("grilling", "cook every food item on the stove", grilling));
    add(compiled("cooking", "wash and cook every food item", cooking, kCookingMax, kCookingReason));
    add(compiled("table-cleaning", "put every item on the table into the bin", table_cleaning));
    add(compiled("painting", "paint every block", painting));
    add(compiled("hanoi", "move the tower of discs from peg1 to peg3, one disc at a time", hanoi,
                 kHanoiMax, kHanoiReason, {"no-larger-on-smaller"}));
    for (const char* name : kComposedTasks) {
      const std::string path = shipped_file(name);
      Entry e = from_file(path, true);
      if (e.info.name != name)
        throw InputError(fmt::format("{}: name: expected '{}'", path, name));
      e.info.kind = "composed";
      add(std::move(e));
      files_[std::filesystem::weakly_canonical(path).string()] = &entries_.back();
    }
    for (const Entry& e : entries_)
      paper_.push_back(e.info);
  }

  void add(Entry e) {
    entries_.push_back(std::move(e));
    names_[entries_.back().info.name] = &entries_.back();
  }

  const Entry* by_name_locked(std::string_view name) {
    if (const auto it = names_.find(name); it != names_.end())
      return it->second;
    // A shipped task file of that name, loaded on first use.
    if (name.empty() || is_task_file_reference(name) ||
        name.find_first_of(" \t\n()") != std::string_view::npos)
      return nullptr;
    const std::string path = shipped_file(name);
    if (!std::filesystem::is_regular_file(path))
      return nullptr;
    const Entry& e = by_file_locked(path);
    if (e.info.name != name)
      throw InputError(
          fmt::format("{}: name: a shipped task file is named after its file ('{}')", path, name));
    return &e;
  }

  const Entry& by_file(const std::string& path) {
    const std::lock_guard lock(mutex_);
    return by_file_locked(path);
  }

  const Entry& by_file_locked(const std::string& path) {
    std::error_code ec;
    const std::string canonical = std::filesystem::weakly_canonical(path, ec).string();
    if (const auto it = files_.find(canonical); !ec && it != files_.end())
      return *it->second;
    Entry e = from_file(path, false);
    if (const auto it = names_.find(e.info.name); it != names_.end()) {
      const Entry& other = *it->second;
      // The same definition under another path (a copy of a shipped file) is that task.
      if (other.info.fingerprint == e.info.fingerprint && !other.info.fingerprint.empty()) {
        files_[canonical] = it->second;
        return other;
      }
      throw InputError(fmt::format(
          "{}: name: '{}' is already the task {}; give this one another name", path, e.info.name,
          other.info.file.empty() ? "compiled into domain-infer" : "of " + other.info.file));
    }
    add(std::move(e));
    files_[canonical] = &entries_.back();
    return entries_.back();
  }

  std::mutex mutex_;
  std::deque<Entry> entries_;
  std::map<std::string, const Entry*, std::less<>> names_;
  std::map<std::string, const Entry*> files_;  // canonical path -> entry
  std::vector<TaskInfo> paper_;
};

}  // namespace

bool is_task_file_reference(std::string_view task) {
  return task.find('/') != std::string_view::npos ||
         (task.size() > 5 && task.substr(task.size() - 5) == ".json");
}

const std::vector<TaskInfo>& task_list() {
  return Registry::get().paper();
}

std::vector<TaskInfo> shipped_tasks() {
  std::vector<std::string> names;
  std::error_code ec;
  for (const auto& entry : std::filesystem::directory_iterator(data_path("tasks"), ec)) {
    const std::filesystem::path p = entry.path();
    if (p.extension() == ".json")
      names.push_back(p.stem().string());
  }
  std::sort(names.begin(), names.end());
  std::vector<TaskInfo> out;
  for (const std::string& name : names) {
    const Entry& e = Registry::get().resolve(name);
    if (!e.info.paper)
      out.push_back(e.info);
  }
  return out;
}

const TaskInfo& find_task(std::string_view task) {
  return Registry::get().resolve(task).info;
}

const TaskInfo* known_task(std::string_view name) {
  try {
    const Entry* e = Registry::get().by_name(name);
    return e ? &e->info : nullptr;
  } catch (const InputError&) {
    return nullptr;  // a broken shipped file of that name: the label stays a label
  }
}

TampProblem generate(std::string_view task, int objects, std::uint64_t seed) {
  const Entry& e = Registry::get().resolve(task);
  TampProblem p;
  if (e.definition) {
    p = generate_from_definition(*e.definition, objects, seed);
  } else {
    if (objects < e.info.min_objects || objects > e.info.max_objects) {
      throw InputError(fmt::format("task '{}' takes {} to {} objects, not {}", e.info.name,
                                   e.info.min_objects, e.info.max_objects, objects));
    }
    Builder b(e.info.name, objects, seed);
    p = e.generate(b, objects);
  }
  for (const std::string& rule : e.rules)
    p.rules.push_back(named_rule(rule));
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
  std::vector<tamp::TaskRule> out;
  for (const std::string& rule : Registry::get().resolve(task).rules)
    out.push_back(named_rule(rule));
  return out;
}

TampProblem load_problem(const std::string& path) {
  TampProblem p = tamp::load_problem_file(path);
  if (!p.task.empty())
    if (const TaskInfo* known = known_task(p.task))
      p.rules = task_rules(known->name);
  world::Robot::panda().check_configuration(p.scene.robot.joints, p.scene.robot.gripper,
                                            path + ": scene.robot");
  return p;
}

std::string oracle_domain_path(std::string_view task) {
  const TaskInfo& info = find_task(task);
  if (info.reference_domain.empty()) {
    throw InputError(fmt::format(
        "task '{}' has no reference domain (its task file gives no \"reference_domain\"): give "
        "a domain file",
        info.name));
  }
  return info.reference_domain;
}

const pddl::Domain& oracle_domain(std::string_view task) {
  const std::string path = oracle_domain_path(task);
  static std::mutex mutex;
  static std::map<std::string, pddl::Domain, std::less<>> cache;
  const std::lock_guard lock(mutex);
  const auto it = cache.find(path);
  if (it != cache.end())
    return it->second;
  pddl::Domain d = pddl::load_domain(path);
  return cache.emplace(path, std::move(d)).first->second;
}

}  // namespace di::tasks
