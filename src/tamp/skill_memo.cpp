#include "tamp/skill_memo.h"

#include "world/scene_io.h"

namespace di::tamp {

SkillMemo::SkillMemo(std::size_t max_entries) : max_entries_(max_entries) {}

std::string SkillMemo::key(const world::Scene& scene, const std::string& action,
                           std::span<const std::string> args) {
  // JSON numbers are written with enough digits to read back the same double.
  std::string k = action;
  for (const std::string& a : args) {
    k += ' ';
    k += a;
  }
  k += '\n';
  k += world::scene_to_json(scene).dump();
  return k;
}

const SkillMemo::Answer* SkillMemo::find(const std::string& key, const Rng& rng) const {
  const auto it = memo_.find(key);
  if (it == memo_.end())
    return nullptr;
  for (const Entry& e : it->second) {
    if (e.rng_before == rng) {
      ++hits_;
      return &e.answer;
    }
  }
  return nullptr;
}

void SkillMemo::add(const std::string& key, const Rng& rng_before, motion::SkillResult result,
                    const Rng& rng_after) {
  if (entries_ >= max_entries_)
    return;
  result.trajectory = {};
  memo_[key].push_back({rng_before, {std::move(result), rng_after}});
  ++entries_;
}

}  // namespace di::tamp
