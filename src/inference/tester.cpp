#include "inference/tester.h"

#include <algorithm>

#include "tamp/execution.h"

namespace di::inference {

Json to_json(const TestOutcome& outcome) {
  Json j = Json::object();
  j["solved"] = outcome.solved;
  j["problems_solved"] = outcome.problems_solved;
  j["problems_tried"] = outcome.problems_tried;
  j["motion_queries"] = outcome.motion_queries;
  j["memoized_motion_queries"] = outcome.memoized_motion_queries;
  j["planner_calls"] = outcome.planner_calls;
  j["repeated_plans"] = outcome.repeated_plans;
  j["failure"] = outcome.failure;
  j["timed_out"] = outcome.timed_out;
  j["limit_hit"] = outcome.limit_hit;
  j["failed_problem"] = outcome.failed_problem;
  j["no_plan"] = outcome.no_plan;
  j["refused_step"] = nullptr;
  if (outcome.refused)
    j["refused_step"] = tamp::step_text(outcome.refused->action, outcome.refused->args);
  return j;
}

std::vector<std::string> predicate_names_of(std::span<const tamp::NamedAtom> goal) {
  std::vector<std::string> names;
  for (const tamp::NamedAtom& atom : goal)
    names.push_back(atom.predicate);
  std::sort(names.begin(), names.end());
  names.erase(std::unique(names.begin(), names.end()), names.end());
  return names;
}

}  // namespace di::inference
