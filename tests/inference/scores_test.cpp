#include "inference/scores.h"

#include <gtest/gtest.h>

#include <cmath>

#include "core/error.h"
#include "tests/support/json_mutations.h"

namespace di::inference {
namespace {

tamp::Signature scores_signature() {
  tamp::Signature s;
  s.predicates = {{"on", {}}, {"clear", {}}, {"hot", {}}};
  s.actions = {{"pick", {}}, {"place", {}}, {"heat", {}}};
  return s;
}

Scores make_scores() {
  Scores s;
  s.predicates = {0.9, 0.6, 0.2};
  s.actions = {0.8, 0.4, 0.5};
  return s;
}

TEST(Scores, Equation1ByHand) {
  tamp::Signature sig = scores_signature();
  Scores s = make_scores();
  std::vector<std::string> p{"on", "hot"}, a{"place"};
  DomainSet set = DomainSet::from_names(sig, p, a);
  // on, hot, place in; clear, pick, heat out.
  double want = 0.9 * (1 - 0.6) * 0.2 * (1 - 0.8) * 0.4 * (1 - 0.5);
  EXPECT_NEAR(domain_score(s, set), want, 1e-12);
  EXPECT_NEAR(log_domain_score(s, set), std::log(want), 1e-12);
}

TEST(Scores, TopSetHasEveryElementAboveOneHalfAndMaximisesEquation1) {
  tamp::Signature sig = scores_signature();
  Scores s = make_scores();
  DomainSet top = top_domain_set(sig, s);
  std::vector<std::string> p{"on", "clear"}, a{"pick"};
  EXPECT_EQ(top, DomainSet::from_names(sig, p, a));  // heat at exactly 0.5 stays out
  double best = log_domain_score(s, top);
  for (int mask = 0; mask < 64; ++mask) {
    DomainSet d;
    for (int i = 0; i < 6; ++i)
      if (mask & (1 << i))
        d.insert(i < 3 ? Element::predicate(i) : Element::action(i - 3));
    EXPECT_LE(log_domain_score(s, d), best + 1e-12);
  }
}

TEST(Scores, PriorityListByDescendingScoreTiesByName) {
  tamp::Signature sig = scores_signature();
  Scores s = make_scores();
  s.predicates[2] = 0.4;  // hot ties with place
  DomainSet top = top_domain_set(sig, s);
  std::vector<Element> l = priority_list(sig, s, top);
  std::vector<Element> want{Element::action(2), Element::predicate(2), Element::action(1)};
  EXPECT_EQ(l, want);  // heat 0.5, then hot 0.4 before place 0.4 (name order)
  // Same name for a predicate and an action: the predicate first.
  tamp::Signature twin;
  twin.predicates = {{"clean", {}}};
  twin.actions = {{"clean", {}}};
  Scores t{{0.3}, {0.3}};
  EXPECT_EQ(priority_list(twin, t, DomainSet()),
            (std::vector<Element>{Element::predicate(0), Element::action(0)}));
}

TEST(Scores, LogSpaceAvoidsUnderflow) {
  tamp::Signature sig;
  Scores s;
  for (int i = 0; i < 5000; ++i) {
    sig.predicates.push_back({"p" + std::to_string(i), {}});
    s.predicates.push_back(0.3);
  }
  DomainSet top = top_domain_set(sig, s);
  EXPECT_TRUE(top.empty());
  double log_u = log_domain_score(s, top);
  EXPECT_TRUE(std::isfinite(log_u));
  EXPECT_NEAR(log_u, 5000 * std::log(0.7), 1e-6);
  EXPECT_EQ(domain_score(s, top), 0.0);  // the plain product underflows; the log does not
  DomainSet one = top.with(Element::predicate(0));
  EXPECT_LT(log_domain_score(s, one), log_u);
}

TEST(Scores, ZeroScoreInsideIsMinusInfinity) {
  tamp::Signature sig = scores_signature();
  Scores s = make_scores();
  s.actions[0] = 0.0;
  EXPECT_EQ(log_domain_score(s, DomainSet::full(sig)), -INFINITY);
}

TEST(ScoresFile, LoadsAndRoundTrips) {
  tamp::Signature sig = scores_signature();
  std::string text = R"({"format": "domain-infer/scores@1",
    "predicates": {"on": 0.93, "clear": 0.5, "hot": 0},
    "actions": {"pick": 1, "place": 0.25, "heat": 0.125}})";
  Scores s = parse_scores(text, sig, "s.json");
  EXPECT_EQ(s.predicates, (std::vector<double>{0.93, 0.5, 0.0}));
  EXPECT_EQ(s.actions, (std::vector<double>{1.0, 0.25, 0.125}));
  Scores again = parse_scores(scores_to_json(sig, s), sig, "again");
  EXPECT_EQ(again.predicates, s.predicates);
  EXPECT_EQ(again.actions, s.actions);
}

// Every field is read through the checked readers: a value of any other kind anywhere is an
// InputError naming the file, never a library exception.
TEST(ScoresFile, AValueOfAnyKindAnywhereIsAnInputError) {
  const tamp::Signature sig = scores_signature();
  Scores s;
  s.predicates = {0.9, 0.5, 0.1};
  s.actions = {0.8, 0.2, 0.3};
  const int refused = di::testing::expect_only_input_errors(
      scores_to_json(sig, s),
      [&](const Json& v, const std::string& source) { return parse_scores(v, sig, source); });
  EXPECT_GT(refused, 50);
}

TEST(ScoresFile, ClearErrors) {
  tamp::Signature sig = scores_signature();
  auto expect_error = [&](const std::string& text, const std::string& fragment) {
    try {
      parse_scores(text, sig, "s.json");
      ADD_FAILURE() << "no error for " << text;
    } catch (const InputError& e) {
      EXPECT_NE(std::string(e.what()).find(fragment), std::string::npos) << e.what();
      EXPECT_NE(std::string(e.what()).find("s.json"), std::string::npos) << e.what();
    }
  };
  const std::string acts = R"("actions": {"pick": 1, "place": 0.25, "heat": 0.125})";
  const std::string preds = R"("predicates": {"on": 0.9, "clear": 0.5, "hot": 0})";
  const std::string tag = R"("format": "domain-infer/scores@1")";
  expect_error("{" + tag + ", " + preds + ", " + acts, "");  // bad JSON
  expect_error(R"({"format": "domain-infer/scores@2", )" + preds + ", " + acts + "}", "scores@1");
  expect_error("{" + preds + ", " + acts + "}", "format");
  expect_error("{" + tag + ", " + acts + "}", "missing \"predicates\"");
  expect_error("{" + tag + R"(, "predicates": [0.5], )" + acts + "}",
               "predicates: expected an object");
  expect_error("{" + tag + R"(, "predicates": {"on": 0.9, "clear": 0.5, "hot": 0, "cold": 0.1}, )" +
                   acts + "}",
               "unknown predicate 'cold'");
  expect_error("{" + tag + R"(, "predicates": {"on": 1.5, "clear": 0.5, "hot": 0}, )" + acts + "}",
               "predicates.on: expected a number from 0 to 1, got 1.5");
  expect_error("{" + tag + R"(, "predicates": {"on": -0.1, "clear": 0.5, "hot": 0}, )" + acts + "}",
               "predicates.on: expected a number from 0 to 1, got -0.1");
  expect_error(
      "{" + tag + R"(, "predicates": {"on": "high", "clear": 0.5, "hot": 0}, )" + acts + "}",
      "predicates.on: expected a number, got \"high\"");
  expect_error("{" + tag + R"(, "predicates": {"on": 0.9, "hot": 0}, )" + acts + "}",
               "no score for predicate 'clear'");
  expect_error("{" + tag + ", " + preds + R"(, "actions": {"pick": 1, "place": 0.2}})",
               "no score for action 'heat'");
}

}  // namespace
}  // namespace di::inference

namespace di::inference {
namespace {

TEST(ScoresAround, RelevantElementsScoreHighOthersLowWithinBounds) {
  tamp::Signature sig;
  sig.predicates = {{"on", {"object", "object"}}, {"clear", {"object"}}, {"wet", {"object"}}};
  sig.actions = {{"pick", {"object"}}, {"paint", {"object"}}};
  std::vector<std::string> preds{"on", "clear"}, acts{"pick"};
  DomainSet relevant = DomainSet::from_names(sig, preds, acts);
  Scores exact = scores_around(sig, relevant, 0.9, 0.1, 0.0, 1);
  EXPECT_DOUBLE_EQ(exact.predicates[0], 0.9);
  EXPECT_DOUBLE_EQ(exact.predicates[2], 0.1);
  EXPECT_DOUBLE_EQ(exact.actions[1], 0.1);
  EXPECT_EQ(top_domain_set(sig, exact), relevant);
  Scores noisy = scores_around(sig, relevant, 0.9, 0.1, 0.5, 7);
  for (double u : noisy.predicates) {
    EXPECT_GE(u, 0.01);
    EXPECT_LE(u, 0.99);
  }
  EXPECT_EQ(noisy.predicates, scores_around(sig, relevant, 0.9, 0.1, 0.5, 7).predicates);
}

TEST(ScoresAround, DomainSetOfAPddlDomainNamesItsElements) {
  tamp::Signature sig;
  sig.predicates = {{"on", {"object", "object"}}, {"clear", {"object"}}};
  sig.actions = {{"pick", {"object"}}};
  pddl::Domain d;
  d.predicates.push_back({"clear", {{"?x", {0}}}});
  d.actions.push_back({"pick", {{"?x", {0}}}, {}, {}, {}});
  DomainSet set = domain_set_of(sig, d);
  EXPECT_EQ(set.size(), 2);
  d.actions.push_back({"fly", {}, {}, {}, {}});
  EXPECT_THROW(domain_set_of(sig, d), InputError);
}

}  // namespace
}  // namespace di::inference
