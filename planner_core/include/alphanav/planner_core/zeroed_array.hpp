// A fixed-size per-cell array that starts as all-zero bytes without writing
// them: a large calloc is fresh memory the OS maps, zeroed, only when a page
// is first touched. A search on a big map then faults in the cells it
// reaches, not the whole array at its first use (D* Lite's per-cell state is
// over 200 MB on a 2000 × 2000 map, and filling it cost the first plan more
// than the search did: README, "The first plan in a process").
// The element type's all-zero bytes must mean "untouched".
#pragma once

#include <cstdlib>
#include <memory>
#include <new>
#include <type_traits>
#include <utility>

namespace alphanav::planner_core {

template <class T>
class ZeroedArray {
  static_assert(std::is_trivially_copyable_v<T> && std::is_trivially_destructible_v<T>,
                "ZeroedArray holds plain data: zero bytes are its initial value");

 public:
  ZeroedArray() = default;
  ZeroedArray(ZeroedArray&& o) noexcept : data_(std::move(o.data_)), size_(std::exchange(o.size_, 0)) {}
  ZeroedArray& operator=(ZeroedArray&& o) noexcept {
    data_ = std::move(o.data_);
    size_ = std::exchange(o.size_, 0);
    return *this;
  }
  /// Drops the contents and holds `n` elements of zero bytes (none when n = 0).
  /// Throws std::bad_alloc when the memory is not there, holding none then
  /// (size() 0: a caller that sizes by size() allocates again next time).
  void reset(std::size_t n) {
    data_.reset();
    size_ = 0;
    if (n == 0) return;
    data_.reset(static_cast<T*>(std::calloc(n, sizeof(T))));
    if (!data_) throw std::bad_alloc();
    size_ = n;
  }
  std::size_t size() const { return size_; }
  T* data() { return data_.get(); }
  const T* data() const { return data_.get(); }
  T& operator[](std::size_t i) { return data_[i]; }
  const T& operator[](std::size_t i) const { return data_[i]; }
  T* begin() { return data_.get(); }
  T* end() { return data_.get() + size_; }

 private:
  struct Free {
    void operator()(T* p) const { std::free(p); }
  };
  std::unique_ptr<T[], Free> data_;
  std::size_t size_ = 0;
};

}  // namespace alphanav::planner_core
