// Interned search states: each distinct set of true facts is stored once, packed into words, in one
// flat array; states are referred to by dense ids.
#pragma once

#include <cstdint>
#include <cstring>
#include <span>
#include <vector>

namespace di::planner {

using StateId = int;

class StateRegistry {
 public:
  explicit StateRegistry(int fact_count)
      : words_(static_cast<std::size_t>((fact_count + 63) / 64)) {
    if (words_ == 0)
      words_ = 1;
    slots_.assign(1024, -1);
  }

  std::size_t words() const { return words_; }
  std::size_t size() const { return hashes_.size(); }
  // Bytes held: what the memory limit counts.
  std::size_t memory_bytes() const {
    return data_.capacity() * 8 + hashes_.capacity() * 8 + slots_.capacity() * 4;
  }

  std::span<const std::uint64_t> get(StateId id) const {
    return {data_.data() + static_cast<std::size_t>(id) * words_, words_};
  }

  // Returns (id, true) if the state is new.
  std::pair<StateId, bool> insert(std::span<const std::uint64_t> state) {
    if ((size() + 1) * 2 > slots_.size())
      grow();
    std::uint64_t h = hash(state);
    std::size_t mask = slots_.size() - 1;
    std::size_t slot = h & mask;
    while (true) {
      StateId id = slots_[slot];
      if (id < 0)
        break;
      if (hashes_[static_cast<std::size_t>(id)] == h &&
          std::memcmp(get(id).data(), state.data(), words_ * 8) == 0)
        return {id, false};
      slot = (slot + 1) & mask;
    }
    auto id = static_cast<StateId>(size());
    slots_[slot] = id;
    data_.insert(data_.end(), state.begin(), state.end());
    hashes_.push_back(h);
    return {id, true};
  }

 private:
  static std::uint64_t hash(std::span<const std::uint64_t> state) {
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
    slots_.assign(slots_.size() * 2, -1);
    std::size_t mask = slots_.size() - 1;
    for (std::size_t id = 0; id < hashes_.size(); ++id) {
      std::size_t slot = hashes_[id] & mask;
      while (slots_[slot] >= 0)
        slot = (slot + 1) & mask;
      slots_[slot] = static_cast<StateId>(id);
    }
  }

  std::size_t words_;
  std::vector<std::uint64_t> data_;
  std::vector<std::uint64_t> hashes_;
  std::vector<StateId> slots_;
};

}  // namespace di::planner
