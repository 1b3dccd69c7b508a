#include "experiments/protocol.h"

#include <fmt/format.h>

#include <algorithm>
#include <memory>

#include "core/error.h"
#include "inference/domain_set.h"
#include "learning/relevance_model.h"
#include "tamp/solver.h"
#include "tamp/vocabulary.h"
#include "tasks/tasks.h"

namespace di::experiments {

namespace {

// FNV-1a: a content hash that is the same on every platform.
std::uint64_t fnv1a(const std::string& text, std::uint64_t h = 1469598103934665603ull) {
  for (const unsigned char c : text) {
    h ^= c;
    h *= 1099511628211ull;
  }
  return h;
}

// A recording retries with other seeds of the skills' sampling, as a demonstrator would try again:
// at 9 objects a sampled grasp can leave no collision-free descent. Not after a limit ended a try.
constexpr int kRecordingAttempts = 5;

// One robot model for all the solves of a process.
const tamp::TampSolver& solver() {
  static const tamp::TampSolver shared(tamp::Vocabulary::standard());
  return shared;
}

}  // namespace

demo::Demonstration record_oracle_demonstration(const std::string& task, int objects,
                                                std::uint64_t seed) {
  const tasks::TaskInfo& info = tasks::find_task(task);
  const tamp::TampProblem p = tasks::generate(
      info.name, std::clamp(objects, info.min_objects, info.paper_max_objects), seed);
  tamp::SolveOptions keep;
  keep.keep_trajectory = true;
  std::string reasons;
  for (int attempt = 0; attempt < kRecordingAttempts; ++attempt) {
    keep.seed = static_cast<std::uint64_t>(attempt);
    const tamp::SolveResult r = solver().solve(tasks::oracle_domain(info.name), p, keep);
    if (r.success)
      return demo::record_demonstration(p, r, solver().robot());
    reasons += fmt::format("{}skills' seed {}: {}", reasons.empty() ? "" : "; ", attempt, r.reason);
    if (r.limit_hit)
      break;  // a time limit or a stop, not a sampled grasp: another seed would meet it too
  }
  throw InputError(info.name + ": the oracle could not record a demonstration: " + reasons);
}

NamedScoresProvider oracle_scores(double noise, std::uint64_t seed) {
  return {"oracle",
          [noise, seed](const std::string& task, const std::vector<demo::Demonstration>& demos) {
            const tamp::Signature& signature = tamp::Vocabulary::standard().signature();
            std::uint64_t h = fnv1a(task);
            for (const demo::Demonstration& d : demos)
              h = fnv1a(demo::demonstration_to_json(d).dump(), h);
            return inference::scores_around(
                signature, inference::domain_set_of(signature, tasks::oracle_domain(task)), 0.85,
                0.15, noise, seed ^ h);
          }};
}

NamedScoresProvider model_scores(const std::string& model_path) {
  const tamp::Signature& signature = tamp::Vocabulary::standard().signature();
  const std::string path = model_path.empty() ? learning::default_model_path() : model_path;
  auto model = std::make_shared<const learning::RelevanceModel>(
      learning::RelevanceModel::load(path, signature));
  return {"model", [model](const std::string&, const std::vector<demo::Demonstration>& demos) {
            std::vector<demo::LogicalTrajectory> trajectories;
            for (const demo::Demonstration& d : demos)
              trajectories.push_back(demo::logical_trajectory(tamp::Vocabulary::standard(), d));
            return model->predict(trajectories);
          }};
}

FreshResult solve_fresh(const pddl::Domain& domain, const std::string& task, int objects, int count,
                        std::uint64_t first_seed) {
  FreshResult out;
  out.objects = objects;
  for (const tamp::TampProblem& p : tasks::generate_many(task, objects, count, first_seed)) {
    const tamp::SolveResult r = solver().solve(domain, p);
    ++out.tried;
    if (r.success)
      ++out.solved;
    else
      out.failures.push_back({p.name, r.reason});
  }
  return out;
}

}  // namespace di::experiments
