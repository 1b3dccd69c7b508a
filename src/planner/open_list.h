// Open lists: which generated state a search expands next. Each takes states with their node (its
// g and h) and whether a preferred operator reached them; EagerSearch (search.cpp) combines one
// with an evaluator. A popped state may have been closed since it was inserted: the search skips
// it.
#pragma once

#include <algorithm>
#include <deque>
#include <functional>
#include <vector>

#include "planner/search_space.h"

namespace di::planner {

// States by an integer key, lowest first, first in first out within a key.
class BucketQueue {
 public:
  void push(int key, StateId s) {
    if (static_cast<std::size_t>(key) >= buckets_.size())
      buckets_.resize(static_cast<std::size_t>(key) + 1);
    buckets_[static_cast<std::size_t>(key)].push_back(s);
    lowest_ = std::min(lowest_, static_cast<std::size_t>(key));
    ++size_;
  }
  bool empty() const { return size_ == 0; }
  StateId pop() {
    while (buckets_[lowest_].empty())
      ++lowest_;
    StateId s = buckets_[lowest_].front();
    buckets_[lowest_].pop_front();
    --size_;
    return s;
  }
  std::size_t memory_bytes() const { return capacity_bytes(buckets_) + size_ * sizeof(StateId); }

 private:
  std::vector<std::deque<StateId>> buckets_;
  std::size_t lowest_ = 0;
  std::size_t size_ = 0;
};

// Greedy best-first by h with preferred operators (Fast Downward's "alternation" of a list of all
// states and one of states reached by a preferred operator): the lists take turns by priority, and
// each time the search makes progress (a new lowest h) the preferred list gains kBoost turns.
class PreferredAlternationOpenList {
 public:
  static constexpr int kBoost = 1000;

  void insert(StateId s, const SearchNode& node, bool preferred) {
    all_.push(node.h, s);
    if (preferred)
      preferred_.push(node.h, s);
  }
  bool empty() const { return all_.empty() && preferred_.empty(); }
  StateId pop() {
    bool take_preferred =
        !preferred_.empty() && (all_.empty() || preferred_priority_ <= all_priority_);
    ++(take_preferred ? preferred_priority_ : all_priority_);
    return take_preferred ? preferred_.pop() : all_.pop();
  }
  void on_progress() { preferred_priority_ -= kBoost; }
  std::size_t memory_bytes() const { return all_.memory_bytes() + preferred_.memory_bytes(); }

 private:
  BucketQueue all_, preferred_;
  int all_priority_ = 0, preferred_priority_ = 0;
};

// A*'s order: lowest f = g + h first, then lowest h, then the oldest state. A state re-inserted on
// a cheaper path leaves its old entry behind; that entry comes out after the new one (its f is
// higher), when the state is closed.
class AstarOpenList {
 public:
  void insert(StateId s, const SearchNode& node, bool /*preferred*/) {
    heap_.push_back({node.g + node.h, node.h, s});
    std::push_heap(heap_.begin(), heap_.end(), std::greater<>{});
  }
  bool empty() const { return heap_.empty(); }
  StateId pop() {
    std::pop_heap(heap_.begin(), heap_.end(), std::greater<>{});
    StateId s = heap_.back().state;
    heap_.pop_back();
    return s;
  }
  void on_progress() {}
  std::size_t memory_bytes() const { return capacity_bytes(heap_); }

 private:
  struct Entry {
    int f, h;
    StateId state;
    bool operator>(const Entry& o) const {
      return f != o.f ? f > o.f : h != o.h ? h > o.h : state > o.state;
    }
  };
  std::vector<Entry> heap_;
};

}  // namespace di::planner
