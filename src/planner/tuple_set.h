// A hash set of short integer tuples, stored back to back: the interning table grounding uses for
// atoms and ground actions. Ids are dense and stable (0, 1, 2, ... in insertion order).
#pragma once

#include <algorithm>
#include <cstdint>
#include <span>
#include <utility>
#include <vector>

namespace di::planner {

class TupleSet {
 public:
  TupleSet() { slots_.assign(16, -1); }

  // Returns (id, true) when the tuple was new, (id of the equal tuple, false) otherwise.
  std::pair<int, bool> insert(std::span<const int> tuple) {
    if ((size() + 1) * 2 > slots_.size())
      grow();
    std::size_t slot = find_slot(tuple, hash(tuple));
    if (slots_[slot] >= 0)
      return {slots_[slot], false};
    int id = static_cast<int>(size());
    slots_[slot] = id;
    begin_.push_back(static_cast<int>(data_.size()));
    data_.insert(data_.end(), tuple.begin(), tuple.end());
    hashes_.push_back(hash(tuple));
    return {id, true};
  }

  // The id of an equal tuple, or -1.
  int find(std::span<const int> tuple) const { return slots_[find_slot(tuple, hash(tuple))]; }

  std::span<const int> operator[](int id) const {
    auto b = static_cast<std::size_t>(begin_[static_cast<std::size_t>(id)]);
    auto e = static_cast<std::size_t>(id) + 1 < begin_.size()
                 ? static_cast<std::size_t>(begin_[static_cast<std::size_t>(id) + 1])
                 : data_.size();
    return {data_.data() + b, e - b};
  }
  std::size_t size() const { return begin_.size(); }
  // Bytes held (what the planner's memory limit counts).
  std::size_t memory_bytes() const {
    return (data_.capacity() + begin_.capacity() + slots_.capacity()) * sizeof(int) +
           hashes_.capacity() * sizeof(std::uint64_t);
  }

 private:
  static std::uint64_t hash(std::span<const int> tuple) {
    std::uint64_t h = 0x9E3779B97F4A7C15ull ^ tuple.size();
    for (int v : tuple) {
      h ^= static_cast<std::uint64_t>(static_cast<std::uint32_t>(v)) + 0x9E3779B97F4A7C15ull +
           (h << 6) + (h >> 2);
    }
    h ^= h >> 33;
    h *= 0xff51afd7ed558ccdull;
    h ^= h >> 33;
    return h;
  }

  std::size_t find_slot(std::span<const int> tuple, std::uint64_t h) const {
    std::size_t mask = slots_.size() - 1;
    for (std::size_t slot = h & mask;; slot = (slot + 1) & mask) {
      int id = slots_[slot];
      if (id < 0)
        return slot;
      if (hashes_[static_cast<std::size_t>(id)] == h) {
        auto other = (*this)[id];
        if (other.size() == tuple.size() && std::equal(other.begin(), other.end(), tuple.begin()))
          return slot;
      }
    }
  }

  void grow() {
    std::vector<int> old;
    old.swap(slots_);
    slots_.assign(old.size() * 2, -1);
    std::size_t mask = slots_.size() - 1;
    for (int id : old) {
      if (id < 0)
        continue;
      std::size_t slot = hashes_[static_cast<std::size_t>(id)] & mask;
      while (slots_[slot] >= 0)
        slot = (slot + 1) & mask;
      slots_[slot] = id;
    }
  }

  std::vector<int> data_;
  std::vector<int> begin_;
  std::vector<std::uint64_t> hashes_;
  std::vector<int> slots_;
};

}  // namespace di::planner
