#include "inference/scores.h"

#include <algorithm>
#include <cmath>
#include <limits>

#include <fmt/format.h>

#include "core/error.h"
#include "core/files.h"
#include "core/rng.h"

namespace di::inference {

double Scores::of(Element e) const {
  const auto& v = e.is_predicate() ? predicates : actions;
  return v.at(static_cast<std::size_t>(e.index));
}

namespace {

std::vector<double> parse_section(const JsonField& json, const char* section, const char* kind,
                                  const std::vector<tamp::ElementSignature>& elements) {
  if (!json.has(section))
    json.fail(fmt::format("missing \"{}\" (an object of {} scores)", section, kind));
  std::vector<double> values(elements.size(), std::numeric_limits<double>::quiet_NaN());
  for (const auto& member : json[section].members()) {
    const std::string& name = member.first;
    const JsonField& value = member.second;
    auto found = std::find_if(elements.begin(), elements.end(),
                              [&](const tamp::ElementSignature& e) { return e.name == name; });
    if (found == elements.end())
      value.fail(fmt::format("unknown {} '{}' (not in the vocabulary)", kind, name));
    values[static_cast<std::size_t>(found - elements.begin())] = value.number_in(0.0, 1.0);
  }
  for (std::size_t i = 0; i < elements.size(); ++i)
    if (std::isnan(values[i]))
      json[section].fail(fmt::format("no score for {} '{}' (every {} of the vocabulary needs one)",
                                     kind, elements[i].name, kind));
  return values;
}

}  // namespace

Scores parse_scores(const JsonField& json, const tamp::Signature& signature) {
  json.check_format("scores", 1);
  Scores s;
  s.predicates = parse_section(json, "predicates", "predicate", signature.predicates);
  s.actions = parse_section(json, "actions", "action", signature.actions);
  return s;
}

Scores parse_scores(const Json& json, const tamp::Signature& signature, const std::string& source) {
  return parse_scores(JsonField(json, source), signature);
}

Scores parse_scores(const std::string& text, const tamp::Signature& signature,
                    const std::string& source) {
  return parse_scores(parse_json(text, source), signature, source);
}

Scores load_scores(const std::string& path, const tamp::Signature& signature) {
  return parse_scores(read_file(path), signature, path);
}

Json scores_to_json(const tamp::Signature& signature, const Scores& scores) {
  Json j = Json::object();
  j["format"] = format_tag("scores", 1);
  Json p = Json::object(), a = Json::object();
  for (std::size_t i = 0; i < signature.predicates.size(); ++i)
    p[signature.predicates[i].name] = scores.predicates.at(i);
  for (std::size_t i = 0; i < signature.actions.size(); ++i)
    a[signature.actions[i].name] = scores.actions.at(i);
  j["predicates"] = std::move(p);
  j["actions"] = std::move(a);
  return j;
}

double log_domain_score(const Scores& scores, const DomainSet& set) {
  double sum = 0;
  auto add = [&](const std::vector<double>& u, bool is_predicate) {
    for (std::size_t i = 0; i < u.size(); ++i) {
      Element e{is_predicate ? ElementKind::kPredicate : ElementKind::kAction, static_cast<int>(i)};
      sum += set.contains(e) ? std::log(u[i]) : std::log1p(-u[i]);
    }
  };
  add(scores.predicates, true);
  add(scores.actions, false);
  return sum;
}

double domain_score(const Scores& scores, const DomainSet& set) {
  return std::exp(log_domain_score(scores, set));
}

DomainSet top_domain_set(const tamp::Signature& signature, const Scores& scores) {
  DomainSet top;
  for (Element e : all_elements(signature))
    if (scores.of(e) > 0.5)
      top.insert(e);
  return top;
}

std::vector<Element> by_descending_score(const tamp::Signature& signature, const Scores& scores,
                                         std::vector<Element> elements) {
  std::sort(elements.begin(), elements.end(), [&](Element a, Element b) {
    double ua = scores.of(a), ub = scores.of(b);
    if (ua != ub)
      return ua > ub;
    const std::string &na = element_name(signature, a), &nb = element_name(signature, b);
    if (na != nb)
      return na < nb;
    return a < b;  // predicates before actions
  });
  return elements;
}

std::vector<Element> priority_list(const tamp::Signature& signature, const Scores& scores,
                                   const DomainSet& top) {
  std::vector<Element> rest;
  for (Element e : all_elements(signature))
    if (!top.contains(e))
      rest.push_back(e);
  return by_descending_score(signature, scores, std::move(rest));
}

Scores scores_around(const tamp::Signature& signature, const DomainSet& relevant, double high,
                     double low, double sigma, std::uint64_t seed) {
  Rng rng(seed);
  Scores s;
  s.predicates.resize(signature.predicates.size());
  s.actions.resize(signature.actions.size());
  for (Element e : all_elements(signature)) {
    double u = (relevant.contains(e) ? high : low) + (sigma > 0 ? rng.normal(0, sigma) : 0.0);
    (e.is_predicate() ? s.predicates : s.actions)[static_cast<std::size_t>(e.index)] =
        std::clamp(u, 0.01, 0.99);
  }
  return s;
}

DomainSet domain_set_of(const tamp::Signature& signature, const pddl::Domain& domain) {
  std::vector<std::string> predicates, actions;
  for (const auto& p : domain.predicates)
    predicates.push_back(p.name);
  for (const auto& a : domain.actions)
    actions.push_back(a.name);
  return DomainSet::from_names(signature, predicates, actions);
}

}  // namespace di::inference
