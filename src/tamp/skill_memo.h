// A memo of skill results for the TAMP solver. The domain search solves the same validation
// problems with many candidate domains, and their plans often share a prefix: the same action is
// asked of the same skill in the same scene again and again. A skill's answer is a function of the
// scene, the action and its arguments, and the state of the solve's random source, so a step asked
// again in exactly that situation gets the recorded answer without posing its motion-planner
// queries again. The memo is exact: a solve with it returns what the solve without it would, and
// counts the queries it saved separately.
#pragma once

#include <cstddef>
#include <cstdint>
#include <span>
#include <string>
#include <unordered_map>
#include <vector>

#include "core/rng.h"
#include "motion/skills.h"
#include "world/scene.h"

namespace di::tamp {

class SkillMemo {
 public:
  // A memo belongs to one robot and one set of skill and motion options. When it holds
  // `max_entries` answers it records no more (and keeps answering from what it has).
  explicit SkillMemo(std::size_t max_entries = 20000);

  struct Answer {
    motion::SkillResult result;  // without its trajectory
    Rng rng_after;               // the random source after the skill ran
  };

  // The situation of a step: the scene (exactly, every number), the action and its arguments.
  static std::string key(const world::Scene& scene, const std::string& action,
                         std::span<const std::string> args);

  // The recorded answer to the step `key` asked with the random source in state `rng`.
  const Answer* find(const std::string& key, const Rng& rng) const;
  void add(const std::string& key, const Rng& rng_before, motion::SkillResult result,
           const Rng& rng_after);

  std::size_t size() const { return entries_; }
  std::int64_t hits() const { return hits_; }

 private:
  struct Entry {
    Rng rng_before;
    Answer answer;
  };
  std::size_t max_entries_;
  std::size_t entries_ = 0;
  mutable std::int64_t hits_ = 0;
  std::unordered_map<std::string, std::vector<Entry>> memo_;
};

}  // namespace di::tamp
