// The generator of a task file's problems (task_file.h), on the placement machinery the compiled
// tasks use (builder.h).
#pragma once

#include <cstdint>

#include "tamp/problem.h"
#include "tasks/task_file.h"

namespace di::tasks {

// What the loader cannot check without the world: the gripper opens around every kind, the
// fixtures stand on the table within the Panda's reach, scattered regions are within reach, and
// the reference domain's file is there. Throws InputError naming the file and the field.
void check_definition(const TaskDefinition& definition);

// The problem "<name>-n<objects>-s<seed>" (deterministic for the three): the fixtures present at
// that count, the kinds' objects placed as their arrangements say, the goal templates' atoms in
// order. Throws InputError when `objects` is outside the file's range or the layout cannot hold
// them (naming what did not fit). The rules are not attached (tasks.cpp does).
tamp::TampProblem generate_from_definition(const TaskDefinition& definition, int objects,
                                           std::uint64_t seed);

}  // namespace di::tasks
