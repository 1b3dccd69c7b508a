// The precondition prior of the refinement (inference/precondition_prior.h), counted on a training
// set: the learning side of the prior, as train_relevance_model is of the estimators. For each
// problem of the set (one oracle demonstration of a basic task), the domain builder intersects its
// steps' pre-images per action, as it does for a user's demonstration; every atom of such an
// intersection that the action does not delete is one observation, needed when the problem's task
// has it in the action's precondition of its oracle domain. Only the training tasks' oracle
// domains enter: a set that holds a composed task is refused.
#pragma once

#include "inference/precondition_prior.h"
#include "learning/dataset.h"
#include "tamp/signature.h"

namespace di::learning {

// Throws InputError for a problem of a composed task or a step the signature does not know.
inference::PreconditionPrior count_precondition_prior(
    const Dataset& dataset, const tamp::Signature& signature,
    double strength = inference::PreconditionPrior::kDefaultStrength);

// The logical trajectory of a training problem's oracle solve: each step's pre-image is the state
// it was triggered in, its post-image the next step's (the final state after the last).
demo::LogicalTrajectory training_trajectory(const DatasetProblem& problem);

}  // namespace di::learning
