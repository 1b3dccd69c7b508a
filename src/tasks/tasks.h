// The twelve task families of the seed paper (Section V-C): nine basic tasks and three composed
// ones. Each has a generator of TAMP problems (object count and seed -> scene, typed objects, goal
// atoms over P, rules) and a hand-written oracle domain data/domains/<task>.pddl with the task's
// minimal predicates and actions.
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
  // The largest count the generator makes (20, or less for a task that cannot hold 20 objects).
  int max_objects = 9;
  std::string description;
  // The paper's largest size: the range (min_objects to paper_max_objects) that the protocols,
  // benchmarks, demonstrations and shipped models use. Problems of up to this many objects are
  // generated exactly as they always were; larger ones get a denser layout.
  int paper_max_objects = 9;
  // Empty when max_objects is 20 or more; else one sentence saying why the task stops there.
  std::string limit_reason;
};

// In the paper's order.
const std::vector<TaskInfo>& task_list();
// Throws InputError naming the known tasks when `name` is not one.
const TaskInfo& find_task(std::string_view name);

// A problem of the task with `objects` task objects (blocks, food items or discs; fixtures and the
// pen of labeling come on top). Deterministic for (task, objects, seed). Throws InputError for an
// unknown task or an object count outside the task's range.
tamp::TampProblem generate(std::string_view task, int objects, std::uint64_t seed);
// `count` problems with seeds first_seed, first_seed + 1, ...
std::vector<tamp::TampProblem> generate_many(std::string_view task, int objects, int count,
                                             std::uint64_t first_seed);

// How many objects the validation problems of `infer` have by default: 3 within the task's range.
int default_validation_objects(std::string_view task);

// The rules every scene of the task's executions must meet (Hanoi: never a larger disc on a
// smaller one); most tasks have none. Throws InputError naming the known tasks for an unknown one.
std::vector<tamp::TaskRule> task_rules(std::string_view task);

// Throws InputError "<file>: task: unknown task '...' (known: ...)" unless `task` is empty (a
// file of no task, such as a real recording) or one of task_list().
void check_task(std::string_view task, const std::string& file);

// A tamp-problem@1 file with the rules of its task attached (none when the file names no task).
// Throws InputError naming the file and the field, also for a task that is not one of task_list()
// and for a start configuration outside the Panda's joint limits.
tamp::TampProblem load_problem(const std::string& path);

// The shipped oracle domain, domains/<task>.pddl of the data directory (core/data_dir.h), parsed
// once and kept.
std::string oracle_domain_path(std::string_view task);
const pddl::Domain& oracle_domain(std::string_view task);

}  // namespace di::tasks
