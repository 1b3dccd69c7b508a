#include "inference/precondition_prior.h"

#include <gtest/gtest.h>

#include <cmath>

#include "core/error.h"
#include "core/files.h"
#include "tamp/signature.h"

namespace di::inference {
namespace {

const tamp::Signature& sig() {
  return tamp::standard_signature();
}

PreconditionAtom atom(const std::string& action, const std::string& predicate,
                      std::vector<int> params) {
  return {*sig().find_action(action), {*sig().find_predicate(predicate), std::move(params)}};
}

TEST(PreconditionPrior, PlausibilityBacksOffFromTheAtomToItsPredicateToAllObservations) {
  PreconditionPrior p;
  EXPECT_DOUBLE_EQ(p.plausibility(atom("unstack", "on-table", {1})), 0.5);  // no evidence
  p.set_count(atom("unstack", "on-table", {1}), {8, 0});
  p.set_count(atom("put-down", "on-table", {0}), {2, 2});
  p.set_count(atom("wash", "in", {0, 1}), {10, 10});
  const double s = PreconditionPrior::kDefaultStrength;
  const double q = (12.0 + 1) / (20 + 2);
  const double q_on_table = (2 + s * q) / (10 + s);
  EXPECT_DOUBLE_EQ(p.plausibility(atom("unstack", "on-table", {1})),
                   (0 + s * q_on_table) / (8 + s));
  EXPECT_DOUBLE_EQ(p.plausibility(atom("stack", "on-table", {1})), q_on_table);  // never seen
  EXPECT_DOUBLE_EQ(p.plausibility(atom("pick", "heavy", {0})), q);  // a predicate never seen
  EXPECT_GT(p.plausibility(atom("wash", "in", {0, 1})), 0.8);
  EXPECT_LT(p.plausibility(atom("unstack", "on-table", {1})), 0.2);
  p.observe(atom("unstack", "on-table", {1}), true);
  EXPECT_EQ(p.counts().at(atom("unstack", "on-table", {1})), (PriorCount{9, 1}));
}

TEST(PreconditionPrior, WritesAndReadsBack) {
  PreconditionPrior p;
  p.set_count(atom("unstack", "on-table", {1}), {8, 0});
  p.set_count(atom("label", "clear", {0}), {3, 2});
  p.set_strength(0.5);
  p.training = {{"stacking", "hanoi"}, 60, 30, 2, 4, 7};
  const Json j = precondition_prior_to_json(p, sig());
  EXPECT_EQ(j["format"], "domain-infer/precondition-prior@1");
  ASSERT_EQ(j["atoms"].size(), 2u);
  for (const Json& a : j["atoms"])  // parameters are written 1-based
    EXPECT_EQ(a["parameters"], a["action"] == "unstack" ? Json::array({2}) : Json::array({1}));
  const PreconditionPrior back = parse_precondition_prior(j, sig(), "prior.json");
  EXPECT_EQ(back, p);
}

TEST(PreconditionPrior, TheShippedPriorLoadsAndRanksTheIssuesCoincidencesLow) {
  const PreconditionPrior p = load_precondition_prior(default_precondition_prior_path(), sig());
  EXPECT_GT(p.training.problems, 0);
  for (const std::string& t : p.training.tasks)
    EXPECT_NE(t, "labeling");  // the basic tasks only
  // The coincidences of issue 23, against atoms the basic tasks' oracles need.
  EXPECT_LT(p.plausibility(atom("unstack", "on-table", {1})), 0.2);
  EXPECT_LT(p.plausibility(atom("stack", "on-table", {1})), 0.2);
  EXPECT_LT(p.plausibility(atom("pick", "heavy", {0})), 0.2);
  EXPECT_GT(p.plausibility(atom("wash", "in", {0, 1})), 0.5);
}

// Every malformed field is an InputError naming the file and the field.
TEST(PreconditionPrior, RefusesMalformedFiles) {
  PreconditionPrior p;
  p.set_count(atom("unstack", "on-table", {1}), {8, 0});
  p.training = {{"stacking"}, 30, 30, 2, 4, 0};
  const Json good = precondition_prior_to_json(p, sig());
  const auto refused = [&](const std::function<void(Json&)>& edit, const std::string& fragment) {
    Json j = good;
    edit(j);
    try {
      (void)parse_precondition_prior(j, sig(), "prior.json");
      ADD_FAILURE() << "accepted: " << j.dump();
    } catch (const InputError& e) {
      const std::string what = e.what();
      EXPECT_NE(what.find("prior.json"), std::string::npos) << what;
      EXPECT_NE(what.find(fragment), std::string::npos) << what;
    }
  };
  refused([](Json& j) { j["format"] = "domain-infer/scores@1"; }, "format");
  refused([](Json& j) { j["vocabulary"]["predicates"].erase(0); }, "another vocabulary");
  refused([](Json& j) { j["vocabulary"]["actions"][0] = "fly"; }, "another vocabulary");
  refused([](Json& j) { j["atoms"][0]["action"] = "fly"; }, "atoms[0].action");
  refused([](Json& j) { j["atoms"][0]["predicate"] = "soggy"; }, "atoms[0].predicate");
  refused([](Json& j) { j["atoms"][0]["parameters"] = {1, 2}; }, "atoms[0].parameters");
  refused([](Json& j) { j["atoms"][0]["parameters"] = {3}; }, "atoms[0].parameters[0]");
  refused([](Json& j) { j["atoms"][0]["parameters"] = {0}; }, "atoms[0].parameters[0]");
  refused([](Json& j) { j["atoms"][0]["needed"] = 9; }, "atoms[0].needed");
  refused([](Json& j) { j["atoms"][0]["seen"] = 0; }, "atoms[0].seen");
  refused([](Json& j) { j["atoms"][0]["seen"] = 1.5; }, "atoms[0].seen");
  refused([](Json& j) { j["atoms"].push_back(j["atoms"][0]); }, "twice");
  refused([](Json& j) { j["strength"] = 0; }, "strength");
  refused([](Json& j) { j["strength"] = "2"; }, "strength");
  refused([](Json& j) { j.erase("training"); }, "training");
  refused([](Json& j) { j["training"]["objects"] = {4, 2}; }, "training.objects[1]");
  EXPECT_THROW(load_precondition_prior("/nonexistent/prior.json", sig()), InputError);
}

}  // namespace
}  // namespace di::inference
