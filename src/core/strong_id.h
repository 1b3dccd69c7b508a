// Strong integer ids and the vectors they index: a fact id passed where an operator id is expected
// is a compile error, not a wrong index. Zero cost: an id is one int.
#pragma once

#include <compare>
#include <cstddef>
#include <cstdint>
#include <span>
#include <vector>

namespace di {

// A dense id of the kind `Tag`; -1 (the default) is "none".
template <class Tag>
class StrongId {
 public:
  constexpr StrongId() = default;
  constexpr explicit StrongId(int value) : value_(value) {}
  constexpr explicit StrongId(std::size_t index) : value_(static_cast<int>(index)) {}
  static constexpr StrongId none() { return StrongId(); }

  constexpr int value() const { return value_; }
  constexpr std::size_t index() const { return static_cast<std::size_t>(value_); }
  constexpr bool valid() const { return value_ >= 0; }
  constexpr auto operator<=>(const StrongId&) const = default;

 private:
  int value_ = -1;
};

// The ids 0 .. n-1 of a kind, for range-for.
template <class Id>
class IdRange {
 public:
  class iterator {
   public:
    constexpr explicit iterator(int v) : v_(v) {}
    constexpr Id operator*() const { return Id(v_); }
    constexpr iterator& operator++() {
      ++v_;
      return *this;
    }
    constexpr bool operator==(const iterator&) const = default;

   private:
    int v_;
  };
  constexpr explicit IdRange(std::size_t n) : n_(static_cast<int>(n)) {}
  constexpr iterator begin() const { return iterator(0); }
  constexpr iterator end() const { return iterator(n_); }

 private:
  int n_;
};

// A std::vector indexed by an id kind.
template <class Id, class T>
class IdVector {
 public:
  IdVector() = default;
  explicit IdVector(std::size_t n, const T& value = T()) : items_(n, value) {}

  T& operator[](Id id) { return items_[id.index()]; }
  const T& operator[](Id id) const { return items_[id.index()]; }
  std::size_t size() const { return items_.size(); }
  bool empty() const { return items_.empty(); }
  std::size_t capacity() const { return items_.capacity(); }
  // The id the next push_back gets.
  Id next_id() const { return Id(items_.size()); }
  IdRange<Id> ids() const { return IdRange<Id>(items_.size()); }

  void push_back(const T& value) { items_.push_back(value); }
  void push_back(T&& value) { items_.push_back(std::move(value)); }
  void resize(std::size_t n, const T& value = T()) { items_.resize(n, value); }
  void assign(std::size_t n, const T& value) { items_.assign(n, value); }
  void reserve(std::size_t n) { items_.reserve(n); }
  void clear() { items_.clear(); }
  T& back() { return items_.back(); }

  auto begin() { return items_.begin(); }
  auto end() { return items_.end(); }
  auto begin() const { return items_.begin(); }
  auto end() const { return items_.end(); }
  // Bytes held by capacity, for memory limits.
  std::size_t capacity_bytes() const { return items_.capacity() * sizeof(T); }

 private:
  std::vector<T> items_;
};

}  // namespace di
