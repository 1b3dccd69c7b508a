// Relevance scores (paper Section IV-A): u ∈ [0, 1] for every predicate and action of the
// vocabulary, the domain-set score of Eq. (1), the highest-scored set ω_top and the priority list
// L.
//
// File format scores@1:
//   {"format": "domain-infer/scores@1", "predicates": {"on": 0.93, …}, "actions": {"pick": 0.88,
//   …}}
// Loading is strict: the estimator scores every element of P ∪ A, so a missing name means the
// file was made for another vocabulary. A missing element, an unknown name, a value that is not a
// number or lies outside [0, 1], a wrong format tag or a missing section are InputErrors naming the
// file and the element.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "core/json.h"
#include "inference/domain_set.h"
#include "pddl/model.h"
#include "tamp/signature.h"

namespace di::inference {

struct Scores {
  std::vector<double> predicates;  // indexed as Signature::predicates
  std::vector<double> actions;     // indexed as Signature::actions

  double of(Element e) const;
};

Scores parse_scores(const JsonField& json, const tamp::Signature& signature);
Scores parse_scores(const Json& json, const tamp::Signature& signature,
                    const std::string& source = "scores");
Scores parse_scores(const std::string& text, const tamp::Signature& signature,
                    const std::string& source = "scores");
Scores load_scores(const std::string& path, const tamp::Signature& signature);
// The scores@1 object (names in signature order).
Json scores_to_json(const tamp::Signature& signature, const Scores& scores);

// log u_D of Eq. (1): Σ_{e∈ω} log u_e + Σ_{e∉ω} log(1 − u_e). Summing logs keeps the product of
// hundreds of factors representable; an element scored exactly 0 inside (1 outside) gives −∞.
double log_domain_score(const Scores& scores, const DomainSet& set);
double domain_score(const Scores& scores, const DomainSet& set);  // exp of the above

// ω_top: every factor of Eq. (1) is maximised independently, so the highest-scored set holds
// exactly the elements with u > 0.5. An element at exactly 0.5 scores the same in or out; it is
// left out (and leads L), so ω_top is unique.
DomainSet top_domain_set(const tamp::Signature& signature, const Scores& scores);
// The elements outside `top`, by descending score; ties by name, then predicates before actions.
std::vector<Element> priority_list(const tamp::Signature& signature, const Scores& scores,
                                   const DomainSet& top);
// All elements of `set` in the same order (descending score, name, kind).
std::vector<Element> by_descending_score(const tamp::Signature& signature, const Scores& scores,
                                         std::vector<Element> elements);

// Informative scores for experiments before the estimator exists: `high` for the elements of
// `relevant` (e.g. an oracle domain's), `low` for the rest, plus Gaussian noise of `sigma`
// (seeded), clamped to [0.01, 0.99].
Scores scores_around(const tamp::Signature& signature, const DomainSet& relevant, double high,
                     double low, double sigma, std::uint64_t seed);

// The domain set of a PDDL domain: its predicates and actions by name. Throws InputError naming
// an element that is not in the signature.
DomainSet domain_set_of(const tamp::Signature& signature, const pddl::Domain& domain);

}  // namespace di::inference
