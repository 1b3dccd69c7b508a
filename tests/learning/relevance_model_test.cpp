#include "learning/relevance_model.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

#include "core/data_dir.h"
#include "core/error.h"
#include "inference/domain_set.h"
#include "tamp/vocabulary.h"
#include "tasks/tasks.h"
#include "tests/learning/learning_support.h"
#include "tests/support/json_mutations.h"

namespace di::learning {
namespace {

using testing::standard;

Hyperparameters small() {
  Hyperparameters h;
  h.hidden = 8;
  h.heads = 2;
  h.mlp_hidden = 16;
  h.epochs = 60;
  h.patience = 60;
  h.batch_size = 8;
  h.learning_rate = 1e-2;
  h.held_out = 0.25;
  return h;
}

const Dataset& dataset() {
  static const Dataset d = [] {
    DatasetOptions o;
    o.tasks = {"stacking", "painting", "washing"};
    o.per_task = 4;
    o.min_objects = 2;
    o.max_objects = 3;
    o.seed = 70;
    return generate_dataset(tamp::Vocabulary::standard(), o);
  }();
  return d;
}

const RelevanceModel& trained() {
  static const RelevanceModel m = [] {
    TrainOptions o;
    o.hyperparameters = small();
    o.seed = 3;
    return train_relevance_model(dataset(), standard(), o);
  }();
  return m;
}

TEST(RelevanceModel, TrainingReachesLowLossAndFitsItsProblems) {
  const RelevanceModel& m = trained();
  const TrainingSummary& s = m.summary();
  EXPECT_EQ(s.train_problems + s.held_out_problems, 12);
  EXPECT_EQ(s.held_out_problems, 3);
  EXPECT_LT(s.best.train_loss, 0.1);
  EXPECT_GT(s.best.held_out_accuracy, 0.95);
  // ω_top of every training problem is its oracle domain.
  for (const DatasetProblem& p : dataset().problems) {
    const tamp::LogicalState goal(p.goal.begin(), p.goal.end());
    const inference::Scores scores = m.predict(p.objects, p.initial, goal);
    EXPECT_EQ(inference::top_domain_set(standard(), scores),
              inference::domain_set_of(standard(), tasks::oracle_domain(p.task)))
        << p.name;
  }
}

TEST(RelevanceModel, ATrainedModelRecordsItsDatasetsOptionsAndKeepsThemThroughItsFile) {
  const RelevanceModel& m = trained();
  ASSERT_TRUE(m.dataset_options().has_value());
  EXPECT_EQ(*m.dataset_options(), dataset().options);
  const RelevanceModel back = RelevanceModel::from_bytes(m.to_bytes(), standard(), "model.pt");
  EXPECT_EQ(back.dataset_options(), m.dataset_options());
  EXPECT_FALSE(RelevanceModel::untrained(standard(), small(), 1).dataset_options().has_value());
}

// The shipped estimators (data/models/relevance.pt): on each of the nine basic tasks, from fresh
// problems (generator seeds from 1,000,000, far from the training seeds) of 2 to 9 objects, their
// ω_top is the task's oracle domain (docs/results.md: bench estimator).
TEST(ShippedRelevanceModel, TopSetIsTheOracleDomainOnEveryBasicTaskUpToNineObjects) {
  const RelevanceModel m = RelevanceModel::load(data_path("models/relevance.pt"), standard());
  int basic = 0;
  for (const tasks::TaskInfo& task : tasks::task_list()) {
    if (task.kind != "basic")
      continue;
    ++basic;
    const inference::DomainSet oracle =
        inference::domain_set_of(standard(), tasks::oracle_domain(task.name));
    for (int n = std::max(2, task.min_objects); n <= task.paper_max_objects; ++n) {
      const std::uint64_t seed = 1'000'000 + static_cast<std::uint64_t>(n);
      const tamp::TampProblem problem = tasks::generate(task.name, n, seed);
      EXPECT_EQ(
          inference::top_domain_set(standard(), m.predict(tamp::Vocabulary::standard(), problem)),
          oracle)
          << task.name << " with " << n << " objects, seed " << seed;
    }
  }
  EXPECT_EQ(basic, 9);
}

TEST(RelevanceModel, TrainingIsDeterministicPerSeed) {
  TrainOptions o;
  o.hyperparameters = small();
  o.hyperparameters.epochs = 5;
  o.seed = 9;
  const std::string a = train_relevance_model(dataset(), standard(), o).to_bytes();
  const std::string b = train_relevance_model(dataset(), standard(), o).to_bytes();
  EXPECT_EQ(a, b);
  o.seed = 10;
  EXPECT_NE(train_relevance_model(dataset(), standard(), o).to_bytes(), a);
}

TEST(RelevanceModel, SaveAndLoadGiveIdenticalPredictions) {
  const RelevanceModel& m = trained();
  const RelevanceModel back = RelevanceModel::from_bytes(m.to_bytes(), standard(), "model.pt");
  EXPECT_EQ(back.hyperparameters(), m.hyperparameters());
  EXPECT_EQ(back.seed(), m.seed());
  EXPECT_EQ(back.summary(), m.summary());
  for (const DatasetProblem& p : dataset().problems) {
    const tamp::LogicalState goal(p.goal.begin(), p.goal.end());
    const inference::Scores a = m.predict(p.objects, p.initial, goal);
    const inference::Scores b = back.predict(p.objects, p.initial, goal);
    EXPECT_EQ(a.predicates, b.predicates);
    EXPECT_EQ(a.actions, b.actions);
  }
}

TEST(RelevanceModel, BatchedPredictionEqualsOneByOne) {
  const RelevanceModel& m = trained();
  std::vector<tamp::LogicalState> goals;
  for (const DatasetProblem& p : dataset().problems)
    goals.emplace_back(p.goal.begin(), p.goal.end());
  std::vector<RelevanceModel::Query> queries;
  for (std::size_t i = 0; i < goals.size(); ++i)
    queries.push_back({dataset().problems[i].objects, &dataset().problems[i].initial, &goals[i]});
  const std::vector<inference::Scores> all = m.predict_batch(queries);
  ASSERT_EQ(all.size(), goals.size());
  for (std::size_t i = 0; i < goals.size(); ++i) {
    const inference::Scores one =
        m.predict(dataset().problems[i].objects, dataset().problems[i].initial, goals[i]);
    for (std::size_t k = 0; k < one.predicates.size(); ++k)
      EXPECT_NEAR(all[i].predicates[k], one.predicates[k], 1e-6);
  }
}

TEST(RelevanceModel, DemonstrationsAreReadFromTheirFirstAndLastFrames) {
  const RelevanceModel& m = trained();
  const DatasetProblem& p = dataset().problems.front();
  demo::LogicalTrajectory t;
  t.objects = p.objects;
  t.initial = p.initial;
  t.final = p.final;
  const std::vector<demo::LogicalTrajectory> one{t};
  const inference::Scores s = m.predict(one);
  const inference::Scores direct = m.predict(p.objects, p.initial, demonstrated_goal(t));
  EXPECT_EQ(s.predicates, direct.predicates);
  // Two demonstrations: the mean of their scores.
  const DatasetProblem& q = dataset().problems.back();
  demo::LogicalTrajectory u;
  u.objects = q.objects;
  u.initial = q.initial;
  u.final = q.final;
  const std::vector<demo::LogicalTrajectory> two{t, u};
  const inference::Scores mean = m.predict(two);
  const inference::Scores other = m.predict(q.objects, q.initial, demonstrated_goal(u));
  for (std::size_t k = 0; k < mean.actions.size(); ++k)
    EXPECT_NEAR(mean.actions[k], (direct.actions[k] + other.actions[k]) / 2, 1e-9);
  EXPECT_THROW(m.predict(std::span<const demo::LogicalTrajectory>{}), InputError);
}

TEST(RelevanceModel, AnotherVocabularyIsRefused) {
  const std::string bytes = trained().to_bytes();
  tamp::Signature other = standard();
  other.predicates.push_back({"glued", {"item"}});
  try {
    RelevanceModel::from_bytes(bytes, other, "model.pt");
    FAIL() << "loaded a model for another vocabulary";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("another vocabulary"), std::string::npos) << e.what();
  }
}

TEST(RelevanceModel, TruncatedOrCorruptFilesAreInputErrors) {
  const std::string bytes = trained().to_bytes();
  ASSERT_GT(bytes.size(), 1000u);
  for (std::size_t cut : {std::size_t{0}, std::size_t{1}, std::size_t{30}, bytes.size() / 3,
                          bytes.size() / 2, bytes.size() - 22, bytes.size() - 1}) {
    EXPECT_THROW(RelevanceModel::from_bytes(bytes.substr(0, cut), standard(), "model.pt"),
                 InputError)
        << "cut at " << cut;
  }
  // Bytes flipped across the file: refused (the content hash covers the metadata and every
  // weight), or, where the flip hits bytes libtorch does not read, a model that predicts exactly
  // as before; never a crash, never a changed model.
  const tamp::TampProblem problem = tasks::generate("stacking", 3, 5);
  const inference::Scores original = trained().predict(tamp::Vocabulary::standard(), problem);
  int refused = 0;
  for (std::size_t at = 0; at < bytes.size(); at += bytes.size() / 97 + 1) {
    std::string bad = bytes;
    bad[at] = static_cast<char>(bad[at] ^ 0x5a);
    try {
      const RelevanceModel loaded = RelevanceModel::from_bytes(bad, standard(), "model.pt");
      EXPECT_EQ(loaded.predict(tamp::Vocabulary::standard(), problem).predicates,
                original.predicates)
          << "flip at " << at;
    } catch (const InputError&) {
      ++refused;
    }
  }
  EXPECT_GT(refused, 50);
  EXPECT_THROW(RelevanceModel::from_bytes("not a model at all", standard(), "model.pt"),
               InputError);
}

// The metadata of a model file is read through the checked readers: a value of any other kind
// anywhere (or a member removed) is an InputError naming the file, never a library exception; what
// is read back equals what was written.
TEST(RelevanceModel, AValueOfAnyKindInTheMetadataIsAnInputError) {
  const Json meta = trained().metadata();
  const ModelMetadata m = read_model_metadata(meta, standard(), "model.pt");
  EXPECT_EQ(m.hyperparameters, trained().hyperparameters());
  EXPECT_EQ(m.seed, trained().seed());
  EXPECT_EQ(m.summary, trained().summary());
  EXPECT_EQ(model_metadata_json(trained().layout(), m), meta);
  const int refused = di::testing::expect_only_input_errors(
      meta,
      [](const Json& j, const std::string& s) { return read_model_metadata(j, standard(), s); });
  EXPECT_GT(refused, 500);
}

TEST(RelevanceModel, BadHyperparametersAreInputErrors) {
  Hyperparameters h = small();
  h.heads = 0;
  EXPECT_THROW(RelevanceModel::untrained(standard(), h, 0), InputError);
  h = small();
  h.dropout = 1.5;
  EXPECT_THROW(RelevanceModel::untrained(standard(), h, 0), InputError);
  Dataset one;
  one.problems.push_back(dataset().problems.front());
  EXPECT_THROW(train_relevance_model(one, standard()), InputError);
}

}  // namespace
}  // namespace di::learning
