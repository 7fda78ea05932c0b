#pragma once
// A ring buffer addressed by global sample index: holds the indices [begin, end) of an
// unbounded sequence. Grows by doubling when full, so once the largest window has been
// seen no push allocates.

#include <algorithm>
#include <cstddef>
#include <vector>

namespace cbfstl::stl::internal {

template <class T>
class Ring {
 public:
  [[nodiscard]] long begin() const noexcept { return begin_; }
  [[nodiscard]] long end() const noexcept { return end_; }
  [[nodiscard]] bool empty() const noexcept { return begin_ == end_; }
  T& operator[](long g) noexcept { return buffer_[static_cast<std::size_t>(g) & mask_]; }
  const T& operator[](long g) const noexcept {
    return buffer_[static_cast<std::size_t>(g) & mask_];
  }
  T& front() noexcept { return (*this)[begin_]; }
  T& back() noexcept { return (*this)[end_ - 1]; }

  void push_back(const T& value) {
    if (static_cast<std::size_t>(end_ - begin_) >= buffer_.size()) grow(buffer_.size() * 2);
    (*this)[end_++] = value;
  }
  void pop_front() noexcept { ++begin_; }
  void pop_back() noexcept { --end_; }
  /// Forgets the indices before g (never past end()).
  void release_before(long g) noexcept { begin_ = std::max(begin_, std::min(g, end_)); }
  /// Empty, next push_back() goes to index g.
  void restart(long g) noexcept { begin_ = end_ = g; }
  /// Makes [b, e) addressable with unspecified contents (for overwriting).
  void assign_range(long b, long e) {
    if (static_cast<std::size_t>(e - b) > buffer_.size()) grow(static_cast<std::size_t>(e - b));
    begin_ = b;
    end_ = e;
  }

 private:
  void grow(std::size_t at_least) {
    std::size_t capacity = 16;
    while (capacity < at_least) capacity *= 2;
    std::vector<T> next(capacity);
    const std::size_t mask = capacity - 1;
    for (long g = begin_; g < end_; ++g) next[static_cast<std::size_t>(g) & mask] = (*this)[g];
    buffer_.swap(next);
    mask_ = mask;
  }

  std::vector<T> buffer_;
  std::size_t mask_ = 0;
  long begin_ = 0;
  long end_ = 0;
};

}  // namespace cbfstl::stl::internal
