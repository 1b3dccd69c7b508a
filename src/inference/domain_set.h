// Domain sets ω (paper Section III): a subset of the full predicate set P and of the full action
// set A, held as indices into a tamp::Signature. A DomainSet is a small value: sorted,
// duplicate-free index vectors, so equal sets compare equal and iterate in the same (signature)
// order everywhere.
#pragma once

#include <compare>
#include <cstdint>
#include <span>
#include <string>
#include <vector>

#include "tamp/signature.h"

namespace di::inference {

enum class ElementKind : std::uint8_t { kPredicate, kAction };

// One element of P ∪ A: a predicate or an action, by its index in the Signature.
struct Element {
  ElementKind kind = ElementKind::kPredicate;
  int index = 0;

  static Element predicate(int i) { return Element{ElementKind::kPredicate, i}; }
  static Element action(int i) { return Element{ElementKind::kAction, i}; }
  bool is_predicate() const { return kind == ElementKind::kPredicate; }
  auto operator<=>(const Element&) const = default;
  bool operator==(const Element&) const = default;
};

class DomainSet {
 public:
  DomainSet() = default;
  // Throws InputError naming the first name the signature does not hold.
  static DomainSet from_names(const tamp::Signature& signature,
                              std::span<const std::string> predicates,
                              std::span<const std::string> actions);
  // The whole of P ∪ A.
  static DomainSet full(const tamp::Signature& signature);

  bool contains(Element e) const;
  bool contains_predicate(int i) const { return contains(Element::predicate(i)); }
  bool contains_action(int i) const { return contains(Element::action(i)); }
  // Both are no-ops when the set already holds (or lacks) the element.
  void insert(Element e);
  void erase(Element e);
  DomainSet with(Element e) const;
  DomainSet without(Element e) const;

  const std::vector<int>& predicates() const { return predicates_; }  // ascending
  const std::vector<int>& actions() const { return actions_; }        // ascending
  // Predicates first, then actions, each in signature order.
  std::vector<Element> elements() const;
  int size() const { return static_cast<int>(predicates_.size() + actions_.size()); }
  bool empty() const { return size() == 0; }

  auto operator<=>(const DomainSet&) const = default;
  bool operator==(const DomainSet&) const = default;

 private:
  std::vector<int> predicates_;
  std::vector<int> actions_;
};

// Every element of P ∪ A, predicates first, in signature order.
std::vector<Element> all_elements(const tamp::Signature& signature);
// The element's name as in the vocabulary.
const std::string& element_name(const tamp::Signature& signature, Element e);
// "predicate on", "action pick".
std::string describe(const tamp::Signature& signature, Element e);
std::vector<std::string> predicate_names(const tamp::Signature& signature, const DomainSet& set);
std::vector<std::string> action_names(const tamp::Signature& signature, const DomainSet& set);
// "{on, clear | pick, place}": predicates, then actions after the bar.
std::string to_string(const tamp::Signature& signature, const DomainSet& set);

}  // namespace di::inference
