// A binary min-heap of cell indices with two-component keys and
// decrease/increase-key and removal by cell, positions kept in a caller-owned
// array (so no per-search allocation: the array is stamped, not cleared).
// A position is stored plus one, so an array of zero bytes (ZeroedArray) is
// one where no cell is in the heap.
#pragma once

#include <cstdint>
#include <vector>

namespace alphanav::planner_core {

struct Key {
  double k1 = 0.0;
  double k2 = 0.0;
  friend bool operator<(const Key& a, const Key& b) { return a.k1 < b.k1 || (a.k1 == b.k1 && a.k2 < b.k2); }
};

/// Where the heap keeps each cell's position: an int32 per cell (its heap
/// index + 1, or kNotInHeap).
struct PositionArray {
  std::int32_t* base = nullptr;
  std::int32_t& operator[](std::uint32_t cell) const { return base[cell]; }
};

class IndexedHeap {
 public:
  static constexpr std::int32_t kNotInHeap = 0;

  /// `pos[i]` is where cell i sits in the heap (+ 1), or kNotInHeap (0); the
  /// caller starts it all kNotInHeap.
  IndexedHeap() = default;
  explicit IndexedHeap(PositionArray pos) : pos_(pos) {}
  /// Re-points the heap at a (re)allocated position array; the heap must be empty.
  void rebind(PositionArray pos) { pos_ = pos; }

  bool empty() const { return heap_.empty(); }
  std::size_t size() const { return heap_.size(); }
  const Key& top_key() const { return heap_.front().key; }
  std::uint32_t top() const { return heap_.front().cell; }
  bool contains(std::uint32_t cell) const { return pos_[cell] != kNotInHeap; }
  void clear() {
    for (const auto& e : heap_) pos_[e.cell] = kNotInHeap;
    heap_.clear();
  }

  void push(std::uint32_t cell, Key key) {
    heap_.push_back({key, cell});
    pos_[cell] = static_cast<std::int32_t>(heap_.size());
    sift_up(heap_.size() - 1);
  }
  void update(std::uint32_t cell, Key key) {
    const std::size_t i = static_cast<std::size_t>(pos_[cell] - 1);
    const bool up = key < heap_[i].key;
    heap_[i].key = key;
    if (up)
      sift_up(i);
    else
      sift_down(i);
  }
  void push_or_update(std::uint32_t cell, Key key) {
    if (contains(cell))
      update(cell, key);
    else
      push(cell, key);
  }
  void remove(std::uint32_t cell) {
    const std::size_t i = static_cast<std::size_t>(pos_[cell] - 1);
    pos_[cell] = kNotInHeap;
    const std::size_t last = heap_.size() - 1;
    if (i != last) {
      heap_[i] = heap_[last];
      pos_[heap_[i].cell] = static_cast<std::int32_t>(i + 1);
      heap_.pop_back();
      if (i > 0 && heap_[i].key < heap_[(i - 1) / 2].key)
        sift_up(i);
      else
        sift_down(i);
    } else {
      heap_.pop_back();
    }
  }
  std::uint32_t pop() {
    const std::uint32_t cell = heap_.front().cell;
    remove(cell);
    return cell;
  }

 private:
  struct Entry {
    Key key;
    std::uint32_t cell;
  };
  void sift_up(std::size_t i) {
    Entry e = heap_[i];
    while (i > 0) {
      const std::size_t parent = (i - 1) / 2;
      if (!(e.key < heap_[parent].key)) break;
      heap_[i] = heap_[parent];
      pos_[heap_[i].cell] = static_cast<std::int32_t>(i + 1);
      i = parent;
    }
    heap_[i] = e;
    pos_[e.cell] = static_cast<std::int32_t>(i + 1);
  }
  void sift_down(std::size_t i) {
    Entry e = heap_[i];
    const std::size_t n = heap_.size();
    while (true) {
      std::size_t child = 2 * i + 1;
      if (child >= n) break;
      if (child + 1 < n && heap_[child + 1].key < heap_[child].key) ++child;
      if (!(heap_[child].key < e.key)) break;
      heap_[i] = heap_[child];
      pos_[heap_[i].cell] = static_cast<std::int32_t>(i + 1);
      i = child;
    }
    heap_[i] = e;
    pos_[e.cell] = static_cast<std::int32_t>(i + 1);
  }
  std::vector<Entry> heap_;
  PositionArray pos_;
};

}  // namespace alphanav::planner_core
