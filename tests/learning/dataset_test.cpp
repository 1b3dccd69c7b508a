#include "learning/dataset.h"

#include <gtest/gtest.h>

#include <algorithm>

#include "core/error.h"
#include "inference/domain_set.h"
#include "inference/scores.h"
#include "tamp/vocabulary.h"
#include "tasks/tasks.h"
#include "tests/learning/learning_support.h"
#include "tests/support/json_mutations.h"

namespace di::learning {
namespace {

using testing::standard;

DatasetOptions small_options() {
  DatasetOptions o;
  o.tasks = {"stacking", "painting"};
  o.per_task = 3;
  o.min_objects = 2;
  o.max_objects = 3;
  o.seed = 40;
  return o;
}

const Dataset& small_dataset() {
  static const Dataset d = generate_dataset(tamp::Vocabulary::standard(), small_options());
  return d;
}

TEST(Dataset, KeepsSolvedProblemsLabelledByTheOracle) {
  const Dataset& d = small_dataset();
  ASSERT_EQ(d.problems.size(), 6u);
  const tamp::Signature& sig = standard();
  for (std::size_t i = 0; i < d.problems.size(); ++i) {
    const DatasetProblem& p = d.problems[i];
    EXPECT_EQ(p.task, i < 3 ? "stacking" : "painting");
    // Candidate k: min + k mod 2 objects, seed 40 + k.
    const int k = static_cast<int>(i % 3);
    EXPECT_EQ(p.seed, 40u + static_cast<std::uint64_t>(k));
    const inference::DomainSet oracle = inference::domain_set_of(sig, tasks::oracle_domain(p.task));
    for (std::size_t e = 0; e < sig.predicates.size(); ++e)
      EXPECT_EQ(p.predicate_labels[e],
                oracle.contains_predicate(static_cast<int>(e)) ? 1.0f : 0.0f);
    for (std::size_t e = 0; e < sig.actions.size(); ++e)
      EXPECT_EQ(p.action_labels[e], oracle.contains_action(static_cast<int>(e)) ? 1.0f : 0.0f);
    // The goal holds in the final state, and the oracle's steps are its state-action pairs.
    for (const tamp::NamedAtom& g : p.goal)
      EXPECT_TRUE(p.final.contains(g)) << p.name;
    ASSERT_FALSE(p.steps.empty());
    EXPECT_EQ(p.steps.front().state, p.initial);
    for (const DatasetStep& s : p.steps) {
      EXPECT_TRUE(sig.find_action(s.action).has_value());
      EXPECT_EQ(s.objects.size(), p.objects.size());
    }
  }
}

TEST(Dataset, SameBytesOnAnyNumberOfThreads) {
  DatasetOptions one = small_options();
  one.threads = 1;
  DatasetOptions two = small_options();
  two.threads = 2;
  const std::string a =
      dataset_to_json(generate_dataset(tamp::Vocabulary::standard(), one), standard()).dump();
  const std::string b =
      dataset_to_json(generate_dataset(tamp::Vocabulary::standard(), two), standard()).dump();
  EXPECT_EQ(a, b);
}

TEST(Dataset, RoundTripsThroughJson) {
  const Dataset& d = small_dataset();
  const Json j = dataset_to_json(d, standard());
  const Dataset back = dataset_from_json(j, standard(), "test");
  EXPECT_EQ(back.problems, d.problems);
  EXPECT_EQ(dataset_to_json(back, standard()), j);
}

TEST(Dataset, RefusesComposedTasksAndBadRanges) {
  DatasetOptions o = small_options();
  o.tasks = {"cook-and-plate"};
  EXPECT_THROW(generate_dataset(tamp::Vocabulary::standard(), o), InputError);
  o.tasks = {"stacking"};
  o.min_objects = 4;
  o.max_objects = 3;
  EXPECT_THROW(generate_dataset(tamp::Vocabulary::standard(), o), InputError);
  o.tasks = {"no-such-task"};
  o.min_objects = 2;
  EXPECT_THROW(generate_dataset(tamp::Vocabulary::standard(), o), InputError);
}

std::string error_of(const Json& j) {
  try {
    dataset_from_json(j, standard(), "train.json");
  } catch (const InputError& e) {
    return e.what();
  }
  return "";
}

TEST(Dataset, MalformedFilesNameTheField) {
  const Json good = dataset_to_json(small_dataset(), standard());
  {
    Json j = good;
    j["format"] = "domain-infer/dataset@2";
    EXPECT_NE(error_of(j).find("format"), std::string::npos);
  }
  {
    Json j = good;
    j["problems"][1]["labels"]["predicates"]["on"] = 2;
    EXPECT_NE(error_of(j).find("problems[1].labels.predicates.on"), std::string::npos)
        << error_of(j);
  }
  {
    Json j = good;
    j["problems"][0]["initial"][0] = "(on b9 b0)";
    EXPECT_NE(error_of(j).find("b9"), std::string::npos) << error_of(j);
  }
  {
    Json j = good;
    j["problems"][0]["steps"][0]["objects"][0]["position"] = {1, 2};
    EXPECT_NE(error_of(j).find("position"), std::string::npos) << error_of(j);
  }
  {
    Json j = good;
    j["problems"][0]["seed"] = -3;
    EXPECT_NE(error_of(j).find("problems[0].seed"), std::string::npos) << error_of(j);
  }
  {
    Json j = good;
    j["problems"][0].erase("goal");
    EXPECT_NE(error_of(j).find("goal"), std::string::npos) << error_of(j);
  }
  {
    Json j = good;
    j["vocabulary"]["predicates"].push_back("glued");
    EXPECT_NE(error_of(j).find("another vocabulary"), std::string::npos) << error_of(j);
  }
}

// Every field is read through the checked readers: a value of any other kind anywhere (or a member
// removed) is an InputError naming the file, never a library exception.
TEST(Dataset, AValueOfAnyKindAnywhereIsAnInputError) {
  Json j = dataset_to_json(small_dataset(), standard());
  // One problem with one step keeps the test short; every kind of field is still there.
  j["problems"] = Json::array({j["problems"][0]});
  j["problems"][0]["steps"] = Json::array({j["problems"][0]["steps"][0]});
  ASSERT_EQ(error_of(j), "");
  const int refused = di::testing::expect_only_input_errors(
      j, [](const Json& v, const std::string& s) { return dataset_from_json(v, standard(), s); });
  EXPECT_GT(refused, 300);
  // An unknown task is refused by dataset_from_json, naming the problem's field.
  j["problems"][0]["task"] = "juggling";
  EXPECT_NE(error_of(j).find("problems[0].task"), std::string::npos) << error_of(j);
  EXPECT_NO_THROW(parse_dataset(j, standard(), "d.json"));
}

}  // namespace
}  // namespace di::learning
