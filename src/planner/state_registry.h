// Interned search states: each distinct set of true facts is stored once, packed into words, in one
// flat array; states are referred to by dense ids.
#pragma once

#include <cstdint>
#include <cstring>
#include <span>
#include <vector>

#include "core/strong_id.h"
#include "planner/packed_state.h"

namespace di::planner {

using StateId = StrongId<struct StateTag>;

class StateRegistry {
 public:
  explicit StateRegistry(int fact_count) : words_(packed_words(fact_count)) {
    slots_.assign(1024, StateId::none());
  }

  std::size_t words() const { return words_; }
  std::size_t size() const { return hashes_.size(); }
  // Bytes held: what the memory limit counts.
  std::size_t memory_bytes() const {
    return capacity_bytes(data_) + capacity_bytes(hashes_) + capacity_bytes(slots_);
  }

  StateView get(StateId id) const { return {data_.data() + id.index() * words_, words_}; }

  // Returns (id, true) if the state is new.
  std::pair<StateId, bool> insert(StateView state) {
    if ((size() + 1) * 2 > slots_.size())
      grow();
    std::uint64_t h = hash(state);
    std::size_t mask = slots_.size() - 1;
    std::size_t slot = h & mask;
    while (true) {
      StateId id = slots_[slot];
      if (!id.valid())
        break;
      if (hashes_[id.index()] == h && std::memcmp(get(id).data(), state.data(), words_ * 8) == 0)
        return {id, false};
      slot = (slot + 1) & mask;
    }
    StateId id(size());
    slots_[slot] = id;
    data_.insert(data_.end(), state.begin(), state.end());
    hashes_.push_back(h);
    return {id, true};
  }

 private:
  static std::uint64_t hash(StateView state) {
    std::uint64_t h = 0xcbf29ce484222325ull;
    for (std::uint64_t w : state) {
      h ^= w;
      h *= 0x100000001b3ull;
      h ^= h >> 29;
    }
    h ^= h >> 32;
    h *= 0xd6e8feb86659fd93ull;
    h ^= h >> 32;
    return h;
  }

  void grow() {
    slots_.assign(slots_.size() * 2, StateId::none());
    std::size_t mask = slots_.size() - 1;
    for (std::size_t id = 0; id < hashes_.size(); ++id) {
      std::size_t slot = hashes_[id] & mask;
      while (slots_[slot].valid())
        slot = (slot + 1) & mask;
      slots_[slot] = StateId(id);
    }
  }

  std::size_t words_;
  std::vector<std::uint64_t> data_;
  std::vector<std::uint64_t> hashes_;
  std::vector<StateId> slots_;
};

}  // namespace di::planner
