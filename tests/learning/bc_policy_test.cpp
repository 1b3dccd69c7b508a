#include "learning/bc_policy.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <filesystem>

#include "core/data_dir.h"
#include "core/error.h"
#include "core/files.h"
#include "tamp/vocabulary.h"
#include "tasks/tasks.h"
#include "tests/learning/learning_support.h"

namespace di::learning {
namespace {

using testing::vocabulary;

// Eight stacking problems with 2 and 3 blocks, solved by the oracle.
const Dataset& stacking_dataset() {
  static const Dataset d = [] {
    DatasetOptions o;
    o.tasks = {"stacking"};
    o.per_task = 8;
    o.min_objects = 2;
    o.max_objects = 3;
    o.threads = 1;
    return generate_dataset(vocabulary(), o);
  }();
  return d;
}

BcTrainOptions options(PolicyFeatures kind, std::uint64_t seed = 0) {
  BcTrainOptions o;
  o.task = "stacking";
  o.features = kind;
  o.seed = seed;
  o.hyperparameters.held_out = 0.25;
  return o;
}

const BcPolicy& logical_policy() {
  static const BcPolicy p = BcPolicy::train(stacking_dataset(), vocabulary().signature(),
                                            options(PolicyFeatures::kLogical));
  return p;
}

StepDistribution distribution_at_start(const BcPolicy& policy, const tamp::TampProblem& p) {
  const tamp::LogicalState state = vocabulary().abstract(p.scene, p.objects);
  return policy.distribution({p.scene, p.objects, state, p.goal});
}

TEST(BcPolicy, HeadsGiveDistributionsOverActionsAndEachSlotsObjects) {
  const tamp::TampProblem p = tasks::generate("stacking", 3, 100);
  const StepDistribution d = distribution_at_start(logical_policy(), p);
  ASSERT_EQ(d.action.size(), vocabulary().signature().actions.size());
  double sum = 0;
  for (double v : d.action)
    sum += v;
  EXPECT_NEAR(sum, 1.0, 1e-5);
  ASSERT_FALSE(d.argument.empty());
  for (const auto& slot : d.argument) {
    ASSERT_EQ(slot.size(), p.objects.size());
    double s = 0;
    for (double v : slot)
      s += v;
    EXPECT_NEAR(s, 1.0, 1e-5);
  }
}

TEST(BcPolicy, ReproducesItsTrainingDemonstrationsClosedLoop) {
  const BcPolicy& policy = logical_policy();
  EXPECT_GT(policy.summary().train_problems, 0);
  int solved = 0, tried = 0;
  for (const DatasetProblem& dp : stacking_dataset().problems) {
    const tamp::TampProblem p =
        tasks::generate(dp.task, static_cast<int>(dp.objects.size()), dp.seed);
    RolloutOptions ro;
    ro.step_budget = static_cast<int>(3 * dp.steps.size());
    ro.seed = dp.seed;
    const RolloutResult r = rollout(vocabulary(), world::Robot::panda(), p, policy, ro);
    ++tried;
    solved += r.solve.success;
  }
  EXPECT_GE(solved, tried - 1) << solved << " of " << tried << " training problems";
}

TEST(BcPolicy, SaveAndLoadGiveIdenticalDistributions) {
  const auto path = std::filesystem::temp_directory_path() / "di_bc_policy_test.pt";
  logical_policy().save(path.string());
  const BcPolicy loaded = BcPolicy::load(path.string(), vocabulary().signature(), "stacking");
  const tamp::TampProblem p = tasks::generate("stacking", 4, 7);
  const StepDistribution a = distribution_at_start(logical_policy(), p);
  const StepDistribution b = distribution_at_start(loaded, p);
  EXPECT_EQ(a.action, b.action);
  EXPECT_EQ(a.argument, b.argument);
  EXPECT_EQ(loaded.summary(), logical_policy().summary());
  EXPECT_EQ(loaded.to_bytes(), logical_policy().to_bytes());
  std::filesystem::remove(path);
}

TEST(BcPolicy, TrainingIsDeterministicPerSeed) {
  const BcPolicy again = BcPolicy::train(stacking_dataset(), vocabulary().signature(),
                                         options(PolicyFeatures::kLogical));
  EXPECT_EQ(again.to_bytes(), logical_policy().to_bytes());
  const BcPolicy other = BcPolicy::train(stacking_dataset(), vocabulary().signature(),
                                         options(PolicyFeatures::kLogical, 1));
  EXPECT_NE(other.to_bytes(), logical_policy().to_bytes());
}

TEST(BcPolicy, ContinuousAndHybridPoliciesTrainAndRun) {
  for (auto kind : {PolicyFeatures::kContinuous, PolicyFeatures::kHybrid}) {
    BcTrainOptions o = options(kind);
    o.hyperparameters.epochs = 5;
    const BcPolicy policy = BcPolicy::train(stacking_dataset(), vocabulary().signature(), o);
    EXPECT_EQ(policy.features(), kind);
    const tamp::TampProblem p = tasks::generate("stacking", 3, 100);
    const StepDistribution d = distribution_at_start(policy, p);
    EXPECT_EQ(d.action.size(), vocabulary().signature().actions.size());
    const BcPolicy loaded =
        BcPolicy::from_bytes(policy.to_bytes(), vocabulary().signature(), "mem");
    EXPECT_EQ(loaded.features(), kind);
    EXPECT_EQ(distribution_at_start(loaded, p).argument, d.argument);
  }
}

TEST(BcPolicy, CorruptTruncatedAndMismatchedFilesAreRefused) {
  const std::string bytes = logical_policy().to_bytes();
  const auto& sig = vocabulary().signature();
  EXPECT_THROW(BcPolicy::from_bytes(bytes.substr(0, bytes.size() / 2), sig, "half"), InputError);
  EXPECT_THROW(BcPolicy::from_bytes("not a policy", sig, "text"), InputError);
  EXPECT_THROW(BcPolicy::from_bytes(bytes, sig, "other task", "sorting"), InputError);
  // A program whose vocabulary differs (one predicate fewer) refuses the archive.
  tamp::Signature fewer = sig;
  fewer.predicates.pop_back();
  try {
    BcPolicy::from_bytes(bytes, fewer, "other vocabulary");
    FAIL() << "a policy of another vocabulary was read";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("another vocabulary"), std::string::npos) << e.what();
  }
  // The estimators' model file is no policy.
  try {
    BcPolicy::load(data_path("models/relevance.pt"), sig);
    FAIL() << "a relevance model was read as a policy";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("bc-policy"), std::string::npos) << e.what();
  }
}

// Data that overflows the network (a position of 1e38, within float's range, whose square is not)
// makes the loss no number: training stops with an InputError at that epoch instead of keeping no
// epoch and crashing when restoring it.
TEST(BcPolicy, ALossThatIsNoNumberStopsTrainingWithAClearError) {
  Dataset overflowing = stacking_dataset();
  for (DatasetProblem& p : overflowing.problems)
    for (DatasetStep& step : p.steps)
      for (ObjectState& o : step.objects)
        o.position = {1e38, -1e38, 1e38};
  for (auto kind : {PolicyFeatures::kContinuous, PolicyFeatures::kHybrid}) {
    try {
      BcPolicy::train(overflowing, vocabulary().signature(), options(kind));
      ADD_FAILURE() << to_string(kind) << ": trained on overflowing data";
    } catch (const InputError& e) {
      EXPECT_NE(std::string(e.what()).find("not a finite number"), std::string::npos) << e.what();
    }
  }
}

// A policy file damaged where it still parses (bytes flipped in its weights) is refused by its
// content hash; no flip anywhere gives a policy that answers differently.
TEST(BcPolicy, AFlippedByteIsRefusedOrChangesNothing) {
  const std::string bytes = logical_policy().to_bytes();
  const tamp::TampProblem p = tasks::generate("stacking", 3, 100);
  const StepDistribution original = distribution_at_start(logical_policy(), p);
  int refused = 0;
  for (std::size_t at = 0; at < bytes.size(); at += bytes.size() / 61 + 1) {
    std::string bad = bytes;
    bad[at] = static_cast<char>(bad[at] ^ 0x10);
    try {
      const BcPolicy loaded = BcPolicy::from_bytes(bad, vocabulary().signature(), "flipped");
      EXPECT_EQ(distribution_at_start(loaded, p).action, original.action) << "flip at " << at;
    } catch (const InputError&) {
      ++refused;
    }
  }
  EXPECT_GT(refused, 30);
}

// The shipped policies (scripts/train-bc-policies.sh) are this vocabulary's: one per basic task
// and feature kind.
TEST(BcPolicy, EveryShippedPolicyLoads) {
  int loaded = 0;
  for (const auto& task : tasks::task_list()) {
    if (task.kind != "basic")
      continue;
    for (auto kind :
         {PolicyFeatures::kLogical, PolicyFeatures::kContinuous, PolicyFeatures::kHybrid}) {
      const std::string path = data_path("models/bc/" + task.name + "-" + to_string(kind) + ".pt");
      const BcPolicy p = BcPolicy::load(path, vocabulary().signature(), task.name);
      EXPECT_EQ(p.features(), kind) << path;
      EXPECT_EQ(p.task(), task.name);
      ++loaded;
    }
  }
  EXPECT_EQ(loaded, 27);
}

TEST(PolicyMetadata, RoundTripsAndRefusesOtherFormatsAndLayouts) {
  const auto& sig = vocabulary().signature();
  PolicyMetadata m{"washing", PolicyFeatures::kHybrid, {}};
  m.training.seed = 5;
  const Json j = policy_metadata_json(sig, m);
  EXPECT_EQ(read_policy_metadata(j, sig, "meta"), m);
  Json other_format = j;
  other_format["format"] = "domain-infer/relevance-model@1";
  EXPECT_THROW(read_policy_metadata(other_format, sig, "meta"), InputError);
  Json other_layout = j;
  other_layout["features"] = "logical";  // the hybrid layout no longer matches
  EXPECT_THROW(read_policy_metadata(other_layout, sig, "meta"), InputError);
  Json no_task = j;
  no_task.erase("task");
  EXPECT_THROW(read_policy_metadata(no_task, sig, "meta"), InputError);
}

TEST(BcPolicy, TheSearchKeepsTheCandidateWithTheLowestHeldOutLoss) {
  BcTrainOptions o = options(PolicyFeatures::kLogical);
  o.hyperparameters.epochs = 20;
  o.candidates = bc_search_grid(o.hyperparameters);
  std::vector<std::pair<int, double>> seen;  // layers, held-out loss
  o.on_candidate = [&](const Hyperparameters& h, const EpochReport& best) {
    seen.emplace_back(h.layers * 1000 + h.hidden * 10 + h.heads, best.held_out_loss);
  };
  const BcPolicy p = BcPolicy::train(stacking_dataset(), vocabulary().signature(), o);
  ASSERT_EQ(seen.size(), o.candidates.size());
  const auto best = std::min_element(
      seen.begin(), seen.end(), [](const auto& a, const auto& b) { return a.second < b.second; });
  const Hyperparameters& kept = p.hyperparameters();
  EXPECT_EQ(kept.layers * 1000 + kept.hidden * 10 + kept.heads, best->first);
  EXPECT_DOUBLE_EQ(p.summary().best.held_out_loss, best->second);
  // The one candidate alone gives the same policy as without a search.
  BcTrainOptions alone = options(PolicyFeatures::kLogical);
  alone.hyperparameters = kept;
  alone.hyperparameters.held_out = o.hyperparameters.held_out;
  EXPECT_EQ(BcPolicy::train(stacking_dataset(), vocabulary().signature(), alone).to_bytes(),
            p.to_bytes());
}

TEST(BcPolicy, TooFewProblemsOfTheTaskAreAnInputError) {
  BcTrainOptions o = options(PolicyFeatures::kLogical);
  o.task = "hanoi";
  EXPECT_THROW(BcPolicy::train(stacking_dataset(), vocabulary().signature(), o), InputError);
}

}  // namespace
}  // namespace di::learning
