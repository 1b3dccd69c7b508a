#include "tamp/physical_check.h"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <numbers>
#include <vector>

#include "tamp/execution.h"

namespace di::tamp {

namespace {

// A moved body: this far from where the skill meant it to be, or tilted this much.
constexpr double kMovedDistance = 0.01;  // metres
constexpr double kToppledAngle = 20.0 * std::numbers::pi / 180.0;
// A grasped body that moved this far within the fingers slipped, even when it is still held.
constexpr double kSlipDistance = 0.01;

double tilt(const world::Pose& a, const world::Pose& b) {
  return std::acos(std::clamp(a.linear().col(2).dot(b.linear().col(2)), -1.0, 1.0));
}

// The bodies the hand acted on in the step: held before or after it, or closed on.
bool handled(const PhysicalStep& s, int body) {
  return s.before.holding(body) || s.planned.holding(body) || s.report.grasped == body;
}

// The body an atom is about first: its first argument that is a body; for the hand's atoms, the
// body the hand holds or was meant to.
int subject(const world::Scene& planned, const world::Scene& before, const NamedAtom& atom) {
  for (const std::string& a : atom.args)
    if (const int b = planned.find_body(a); b >= 0)
      return b;
  if (planned.robot.attached)
    return planned.robot.attached->body;
  if (before.robot.attached)
    return before.robot.attached->body;
  return -1;
}

PhysicalVerdict explain(const PhysicalStep& s, int body, const std::string& what) {
  if (body < 0)
    return {PhysicalFailure::kOther, what};
  const auto index = static_cast<std::size_t>(body);
  const world::Body& planned = s.planned.bodies[index];
  const world::Body& settled = s.settled.bodies[index];
  const std::string& name = planned.name;
  const double distance = (settled.pose.translation() - planned.pose.translation()).norm();
  const double angle = tilt(settled.pose, planned.pose);
  const auto where = [&] {
    return fmt::format("{:.1f} cm from where the skill put it", 100 * distance);
  };
  if (s.planned.holding(body) && !s.settled.holding(body))
    return {PhysicalFailure::kSlipped,
            fmt::format("{} slipped out of the fingers (it ended {}): {}", name, where(), what)};
  if (s.report.lost == body)
    return {PhysicalFailure::kSlipped,
            fmt::format("{} slipped out of the fingers before it was released (it ended {}): {}",
                        name, where(), what)};
  if (s.report.slip > kSlipDistance && handled(s, body))
    return {PhysicalFailure::kSlipped, fmt::format("{} slipped {:.1f} cm in the fingers: {}", name,
                                                   100 * s.report.slip, what)};
  const bool other = !handled(s, body);
  if (angle > kToppledAngle)
    return {PhysicalFailure::kToppled, fmt::format("{}{} toppled (tilted {:.0f} degrees, {}): {}",
                                                   other ? "another body was pushed: " : "", name,
                                                   angle * 180 / std::numbers::pi, where(), what)};
  if (other && distance > kMovedDistance)
    return {PhysicalFailure::kPushed,
            fmt::format("pushed another body: {} moved {:.1f} cm: {}", name, 100 * distance, what)};
  if (settled.pose.translation().z() < planned.pose.translation().z() - kMovedDistance)
    return {PhysicalFailure::kFell,
            fmt::format("{} fell (it ended {:.1f} cm lower, {}): {}", name,
                        100 * (planned.pose.translation().z() - settled.pose.translation().z()),
                        where(), what)};
  if (distance > kMovedDistance)
    return {PhysicalFailure::kFell,
            fmt::format("{} did not stay where it was put (it ended {}): {}", name, where(), what)};
  return {PhysicalFailure::kOther, fmt::format("{}: {}", name, what)};
}

}  // namespace

std::string_view to_string(PhysicalFailure f) {
  switch (f) {
    case PhysicalFailure::kNone:
      return "none";
    case PhysicalFailure::kFell:
      return "fell";
    case PhysicalFailure::kSlipped:
      return "slipped";
    case PhysicalFailure::kToppled:
      return "toppled";
    case PhysicalFailure::kPushed:
      return "pushed another body";
    case PhysicalFailure::kOther:
      return "other";
  }
  return "?";
}

PhysicalVerdict check_physical_step(const Vocabulary& v, const TampProblem& problem,
                                    const PhysicalStep& s) {
  const LogicalState before = v.abstract(s.before, problem.objects);
  const LogicalState planned = v.abstract(s.planned, problem.objects);
  const LogicalState lenient = v.abstract(s.settled, problem.objects, {}, kSettledSlack);
  const LogicalState strict = v.abstract(s.settled, problem.objects, {}, -kSettledSlack);
  // The first atom that is wrong, in this order: an effect that is a goal atom missing, another
  // effect missing, a deletion not done, a goal atom broken.
  const auto goal = [&](const NamedAtom& a) {
    return std::find(problem.goal.begin(), problem.goal.end(), a) != problem.goal.end();
  };
  for (const bool goal_atoms : {true, false}) {
    for (const NamedAtom& a : planned) {
      if (goal(a) == goal_atoms && !before.contains(a) && !lenient.contains(a))
        return explain(s, subject(s.planned, s.before, a),
                       fmt::format("{} is false", step_text(a.predicate, a.args)));
    }
  }
  for (const NamedAtom& a : before) {
    if (!planned.contains(a) && strict.contains(a))
      return explain(s, subject(s.planned, s.before, a),
                     fmt::format("{} still holds", step_text(a.predicate, a.args)));
  }
  for (const NamedAtom& g : problem.goal) {
    if (before.contains(g) && planned.contains(g) && !lenient.contains(g))
      return explain(s, subject(s.planned, s.before, g),
                     fmt::format("the goal atom {}, reached before, is false",
                                 step_text(g.predicate, g.args)));
  }
  return {};
}

}  // namespace di::tamp
