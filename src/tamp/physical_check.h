// Whether a step executed in the physical world did what it was meant to: the settled scene is
// abstracted with P's classifiers and compared with the scene the step's skill planned (its
// kinematic result). A step fails when the settled state lacks one of the step's expected effects
// (an atom the skill makes true is false, or one it makes false still holds) or breaks a goal atom
// that was reached before it and that the step did not mean to undo. The reason names the body
// and what happened to it: it fell, slipped (out of or within the fingers), toppled, or another
// body was pushed.
#pragma once

#include <optional>
#include <string>

#include "physics/world.h"
#include "tamp/problem.h"
#include "tamp/vocabulary.h"

namespace di::tamp {

// The classifiers' slack when the settled state is compared: an expected atom counts as there
// when it holds this leniently, an expected deletion as done when the atom fails this strictly, so
// that a body that settles a few millimetres from where it was placed does not fail a step.
inline constexpr Slack kSettledSlack{.distance = 0.004, .angle = 0.09, .fraction = 0.0};

enum class PhysicalFailure { kNone, kFell, kSlipped, kToppled, kPushed, kOther };
// "fell", "slipped", "toppled", "pushed another body", "other".
std::string_view to_string(PhysicalFailure f);

struct PhysicalVerdict {
  PhysicalFailure failure = PhysicalFailure::kNone;
  std::string reason;  // "b3 toppled (tilted 88 degrees, 3.1 cm from where it was placed): ..."
  bool ok() const { return failure == PhysicalFailure::kNone; }
};

struct PhysicalStep {
  const world::Scene& before;   // the settled scene the step started from
  const world::Scene& planned;  // where the skill's own (kinematic) execution leaves it
  const world::Scene& settled;  // the physical scene after the step, settled
  const physics::ExecutionReport& report;
};

PhysicalVerdict check_physical_step(const Vocabulary& vocabulary, const TampProblem& problem,
                                    const PhysicalStep& step);

}  // namespace di::tamp
