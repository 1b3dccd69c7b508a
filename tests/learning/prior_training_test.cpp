#include "learning/prior_training.h"

#include <gtest/gtest.h>

#include "core/error.h"
#include "inference/domain_builder.h"
#include "tamp/vocabulary.h"
#include "tasks/tasks.h"
#include "tests/learning/learning_support.h"

namespace di::learning {
namespace {

using testing::standard;

inference::PreconditionAtom atom(const std::string& action, const std::string& predicate,
                                 std::vector<int> params) {
  return {*standard().find_action(action),
          {*standard().find_predicate(predicate), std::move(params)}};
}

const Dataset& two_task_dataset() {
  static const Dataset d = [] {
    DatasetOptions o;
    o.tasks = {"unstacking", "washing"};
    o.per_task = 3;
    o.min_objects = 2;
    o.max_objects = 2;
    o.seed = 40;
    return generate_dataset(tamp::Vocabulary::standard(), o);
  }();
  return d;
}

// Each problem's intersected precondition, as the domain builder makes it from a demonstration:
// an atom the action keeps true is one observation, needed when the task's oracle requires it.
TEST(PriorTraining, CountsTheAtomsEachActionKeepsTrueAgainstItsTasksOracle) {
  const Dataset& d = two_task_dataset();
  const inference::PreconditionPrior prior = count_precondition_prior(d, standard());
  std::int64_t expected = 0;
  for (const DatasetProblem& p : d.problems) {
    const inference::DomainBuilder builder(standard(), {training_trajectory(p)});
    for (std::size_t a = 0; a < standard().actions.size(); ++a)
      for (const inference::LiftedAtom& l : builder.precondition(static_cast<int>(a)))
        expected += builder.deletes({static_cast<int>(a), l}) ? 0 : 1;
  }
  std::int64_t seen = 0;
  for (const auto& [a, c] : prior.counts()) {
    seen += c.seen;
    EXPECT_LE(c.needed, c.seen);
  }
  EXPECT_EQ(seen, expected);
  EXPECT_GT(seen, 0);
  // Towers of two: every unstack took a block off one on the table, which the oracle's unstack
  // does not require; washing needs the item in the sink.
  const auto on_table = prior.counts().find(atom("unstack", "on-table", {1}));
  ASSERT_NE(on_table, prior.counts().end());
  EXPECT_EQ(on_table->second.seen, 3);
  EXPECT_EQ(on_table->second.needed, 0);
  const auto in_sink = prior.counts().find(atom("wash", "in", {0, 1}));
  ASSERT_NE(in_sink, prior.counts().end());
  EXPECT_EQ(in_sink->second.needed, in_sink->second.seen);
  EXPECT_GT(prior.plausibility(atom("wash", "in", {0, 1})),
            prior.plausibility(atom("unstack", "on-table", {1})));
  EXPECT_EQ(prior.training.problems, 6);
  EXPECT_EQ(prior.training.tasks, (std::vector<std::string>{"unstacking", "washing"}));
}

TEST(PriorTraining, TheTrajectoryOfATrainingProblemChainsItsStates) {
  const DatasetProblem& p = two_task_dataset().problems.front();
  const demo::LogicalTrajectory t = training_trajectory(p);
  ASSERT_EQ(t.steps.size(), p.steps.size());
  for (std::size_t i = 0; i + 1 < t.steps.size(); ++i)
    EXPECT_EQ(t.steps[i].post_image, t.steps[i + 1].pre_image);
  EXPECT_EQ(t.steps.back().post_image, p.final);
}

TEST(PriorTraining, RefusesAComposedTask) {
  Dataset d = two_task_dataset();
  d.problems.front().task = "labeling";
  EXPECT_THROW(count_precondition_prior(d, standard()), InputError);
}

}  // namespace
}  // namespace di::learning
