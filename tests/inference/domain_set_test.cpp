#include "inference/domain_set.h"

#include <gtest/gtest.h>

#include "core/error.h"

namespace di::inference {
namespace {

tamp::Signature set_signature() {
  tamp::Signature s;
  s.predicates = {{"on", {"block", "block"}}, {"clear", {"block"}}, {"handempty", {}}};
  s.actions = {{"pick", {"block"}}, {"place", {"block"}}};
  return s;
}

TEST(DomainSet, FromNamesIsSortedAndDuplicateFree) {
  tamp::Signature sig = set_signature();
  std::vector<std::string> p{"handempty", "on", "on"}, a{"place"};
  DomainSet d = DomainSet::from_names(sig, p, a);
  EXPECT_EQ(d.predicates(), (std::vector<int>{0, 2}));
  EXPECT_EQ(d.actions(), (std::vector<int>{1}));
  EXPECT_EQ(d.size(), 3);
  EXPECT_EQ(to_string(sig, d), "{on, handempty | place}");
  EXPECT_EQ(predicate_names(sig, d), (std::vector<std::string>{"on", "handempty"}));
  EXPECT_EQ(action_names(sig, d), (std::vector<std::string>{"place"}));
}

TEST(DomainSet, UnknownNamesAreInputErrors) {
  tamp::Signature sig = set_signature();
  std::vector<std::string> bad{"under"}, none;
  EXPECT_THROW(DomainSet::from_names(sig, bad, none), InputError);
  EXPECT_THROW(DomainSet::from_names(sig, none, bad), InputError);
}

TEST(DomainSet, InsertEraseAndValueSemantics) {
  tamp::Signature sig = set_signature();
  DomainSet a;
  a.insert(Element::action(1));
  a.insert(Element::predicate(1));
  a.insert(Element::predicate(1));
  DomainSet b = DomainSet().with(Element::predicate(1)).with(Element::action(1));
  EXPECT_EQ(a, b);
  EXPECT_TRUE(a.contains(Element::predicate(1)));
  EXPECT_FALSE(a.contains(Element::action(0)));
  EXPECT_FALSE(a.contains_predicate(0));
  a.erase(Element::predicate(1));
  a.erase(Element::predicate(2));  // not there: no-op
  EXPECT_EQ(a, DomainSet().with(Element::action(1)));
  EXPECT_EQ(b.without(Element::action(1)).elements(),
            (std::vector<Element>{Element::predicate(1)}));
}

TEST(DomainSet, FullAndElementsOrder) {
  tamp::Signature sig = set_signature();
  DomainSet full = DomainSet::full(sig);
  EXPECT_EQ(full.size(), 5);
  EXPECT_EQ(full.elements(), all_elements(sig));
  EXPECT_EQ(all_elements(sig).front(), Element::predicate(0));
  EXPECT_EQ(all_elements(sig).back(), Element::action(1));
  EXPECT_EQ(describe(sig, Element::action(0)), "action pick");
  EXPECT_EQ(describe(sig, Element::predicate(2)), "predicate handempty");
  EXPECT_EQ(to_string(sig, DomainSet()), "{ | }");
}

}  // namespace
}  // namespace di::inference
