#include "inference/domain_set.h"

#include <algorithm>

#include "core/error.h"

namespace di::inference {

namespace {

void insert_sorted(std::vector<int>& v, int x) {
  auto it = std::lower_bound(v.begin(), v.end(), x);
  if (it == v.end() || *it != x)
    v.insert(it, x);
}

void erase_sorted(std::vector<int>& v, int x) {
  auto it = std::lower_bound(v.begin(), v.end(), x);
  if (it != v.end() && *it == x)
    v.erase(it);
}

std::string join(const std::vector<std::string>& names) {
  std::string out;
  for (const std::string& n : names) {
    if (!out.empty())
      out += ", ";
    out += n;
  }
  return out;
}

}  // namespace

DomainSet DomainSet::from_names(const tamp::Signature& signature,
                                std::span<const std::string> predicates,
                                std::span<const std::string> actions) {
  DomainSet set;
  for (const std::string& name : predicates) {
    auto i = signature.find_predicate(name);
    if (!i)
      throw InputError("unknown predicate '" + name + "': not in the vocabulary");
    set.insert(Element::predicate(*i));
  }
  for (const std::string& name : actions) {
    auto i = signature.find_action(name);
    if (!i)
      throw InputError("unknown action '" + name + "': not in the vocabulary");
    set.insert(Element::action(*i));
  }
  return set;
}

DomainSet DomainSet::full(const tamp::Signature& signature) {
  DomainSet set;
  for (Element e : all_elements(signature))
    set.insert(e);
  return set;
}

bool DomainSet::contains(Element e) const {
  const auto& v = e.is_predicate() ? predicates_ : actions_;
  return std::binary_search(v.begin(), v.end(), e.index);
}

void DomainSet::insert(Element e) {
  insert_sorted(e.is_predicate() ? predicates_ : actions_, e.index);
}

void DomainSet::erase(Element e) {
  erase_sorted(e.is_predicate() ? predicates_ : actions_, e.index);
}

DomainSet DomainSet::with(Element e) const {
  DomainSet s = *this;
  s.insert(e);
  return s;
}

DomainSet DomainSet::without(Element e) const {
  DomainSet s = *this;
  s.erase(e);
  return s;
}

std::vector<Element> DomainSet::elements() const {
  std::vector<Element> out;
  out.reserve(predicates_.size() + actions_.size());
  for (int i : predicates_)
    out.push_back(Element::predicate(i));
  for (int i : actions_)
    out.push_back(Element::action(i));
  return out;
}

std::vector<Element> all_elements(const tamp::Signature& signature) {
  std::vector<Element> out;
  for (std::size_t i = 0; i < signature.predicates.size(); ++i)
    out.push_back(Element::predicate(static_cast<int>(i)));
  for (std::size_t i = 0; i < signature.actions.size(); ++i)
    out.push_back(Element::action(static_cast<int>(i)));
  return out;
}

const std::string& element_name(const tamp::Signature& signature, Element e) {
  const auto& v = e.is_predicate() ? signature.predicates : signature.actions;
  return v.at(static_cast<std::size_t>(e.index)).name;
}

std::string describe(const tamp::Signature& signature, Element e) {
  return (e.is_predicate() ? "predicate " : "action ") + element_name(signature, e);
}

std::vector<std::string> predicate_names(const tamp::Signature& signature, const DomainSet& set) {
  std::vector<std::string> out;
  for (int i : set.predicates())
    out.push_back(signature.predicates.at(static_cast<std::size_t>(i)).name);
  return out;
}

std::vector<std::string> action_names(const tamp::Signature& signature, const DomainSet& set) {
  std::vector<std::string> out;
  for (int i : set.actions())
    out.push_back(signature.actions.at(static_cast<std::size_t>(i)).name);
  return out;
}

std::string to_string(const tamp::Signature& signature, const DomainSet& set) {
  return "{" + join(predicate_names(signature, set)) + " | " + join(action_names(signature, set)) +
         "}";
}

}  // namespace di::inference
