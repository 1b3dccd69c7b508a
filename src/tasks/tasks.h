// The tasks: the twelve of the seed paper (Section V-C, nine basic and three composed) and any
// task defined by a task file (task@1, task_file.h). Each has a generator of TAMP problems (object
// count and seed -> scene, typed objects, goal atoms over P, rules) and, optionally, a reference
// (oracle) domain with the task's minimal predicates and actions: data/domains/<task>.pddl for
// the twelve. The nine basic tasks are compiled; the three composed ones are the shipped task
// files data/tasks/<task>.json; data/tasks/ holds further tasks the paper does not have.
//
// A task is named by a reference, which every function taking `task` resolves the same way: the
// name of one of the twelve or of a shipped task file (data/tasks/<name>.json), or the path of a
// task file (a reference with a '/' or ending in ".json"). A task file, once resolved, is known by
// its name for the rest of the process, so problems and demonstrations that name it (a task's
// name in a file is a label: only what needs a generator or a reference domain looks it up) find
// its rules and its reference domain.
#pragma once

#include <cstdint>
#include <string>
#include <string_view>
#include <vector>

#include "pddl/model.h"
#include "tamp/problem.h"

namespace di::tasks {

struct TaskInfo {
  std::string name;
  std::string kind;  // "basic" or "composed"
  int min_objects = 2;
  // The largest count the generator makes (20 for the twelve, or less for a task that cannot hold
  // 20 objects).
  int max_objects = 9;
  std::string description;
  // The paper's largest size: the range (min_objects to paper_max_objects) that the protocols,
  // benchmarks, demonstrations and shipped models use. Problems of up to this many objects are
  // generated exactly as they always were; larger ones get a denser layout.
  int paper_max_objects = 9;
  // Empty when max_objects is 20 or more; else one sentence saying why the task stops there.
  std::string limit_reason;
  bool paper = false;  // one of the paper's twelve
  std::string file;    // the task file that defines it; empty for a compiled one
  // The reference domain's path; empty when the task has none.
  std::string reference_domain;
  // For a task file: a digest of its definition (what a resumed evaluation must share); empty
  // for a compiled task.
  std::string fingerprint;
};

// The paper's twelve, in its order.
const std::vector<TaskInfo>& task_list();
// The shipped task files that are not among the twelve (data/tasks/*.json), by name.
std::vector<TaskInfo> shipped_tasks();

// Whether `task` is the path of a task file rather than a name: it has a '/' or ends in ".json".
bool is_task_file_reference(std::string_view task);

// Resolves a reference (see above). Throws InputError naming the known tasks for an unknown name,
// and for a task file that does not load, does not fit the world (task_file.h, file_generator.h)
// or takes the name of another task.
const TaskInfo& find_task(std::string_view task);
// The task a problem's or demonstration's label names, when one is known (one of the twelve, a
// shipped task file or a task file resolved before); nullptr otherwise. Never throws for an
// unknown name.
const TaskInfo* known_task(std::string_view name);

// A problem of the task with `objects` task objects (blocks, food items or discs; fixtures and
// fixed extras such as labeling's pen come on top). Deterministic for (task, objects, seed).
// Throws InputError for an unknown task, an object count outside the task's range, or a layout
// that cannot hold them.
tamp::TampProblem generate(std::string_view task, int objects, std::uint64_t seed);
// `count` problems with seeds first_seed, first_seed + 1, ...
std::vector<tamp::TampProblem> generate_many(std::string_view task, int objects, int count,
                                             std::uint64_t first_seed);

// How many objects the validation problems of `infer` have by default: 3 within the task's range.
int default_validation_objects(std::string_view task);

// The rules every scene of the task's executions must meet (Hanoi: never a larger disc on a
// smaller one); most tasks have none. Throws InputError for an unknown task.
std::vector<tamp::TaskRule> task_rules(std::string_view task);

// A tamp-problem@1 file with the rules of its task attached when the task is known (none when
// the file names no task or one not known here: the name is a label). Throws InputError naming
// the file and the field, also for a start configuration outside the Panda's joint limits.
tamp::TampProblem load_problem(const std::string& path);

// The task's reference domain (data/domains/<task>.pddl for the twelve), parsed once and kept.
// Throws InputError for a task without one ("give the domain yourself").
std::string oracle_domain_path(std::string_view task);
const pddl::Domain& oracle_domain(std::string_view task);

}  // namespace di::tasks
