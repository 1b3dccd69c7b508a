#include "inference/domain_inference.h"

#include <algorithm>
#include <utility>

namespace di::inference {

DomainInference::DomainInference(const tamp::Vocabulary& vocabulary,
                                 std::vector<demo::LogicalTrajectory> demonstrations,
                                 std::vector<tamp::TampProblem> validation, ScoresProvider scores,
                                 InferenceOptions options, std::string source)
    : vocabulary_(vocabulary),
      validation_(std::move(validation)),
      builder_(vocabulary.signature(), std::move(demonstrations), {}, std::move(source)),
      provider_(std::move(scores)),
      options_(std::move(options)) {}

const Scores* DomainInference::scores() {
  if (!scores_ && provider_)
    scores_ = provider_(builder_.trajectories());
  return scores_ ? &*scores_ : nullptr;
}

InferenceResult DomainInference::run(const Deadline& deadline) {
  InferenceResult out;
  const Scores* scores = this->scores();
  if (scores)
    out.scores = *scores;
  SearchOptions search_options = options_.search;
  search_options.budget.time_s = std::min(search_options.budget.time_s, deadline.seconds_left());
  TampTester tester(vocabulary_, validation_, options_.tester);
  out.search = search(builder_, scores, tester, search_options);
  return out;
}

std::vector<demo::LogicalTrajectory> logical_trajectories(
    const tamp::Vocabulary& vocabulary, const std::vector<demo::Demonstration>& demonstrations) {
  std::vector<demo::LogicalTrajectory> out;
  out.reserve(demonstrations.size());
  for (const demo::Demonstration& d : demonstrations)
    out.push_back(demo::logical_trajectory(vocabulary, d));
  return out;
}

}  // namespace di::inference
