#pragma once
// A zero-filled array straight from the kernel's fresh pages, advised to be backed by 2 MiB huge
// pages. On virtual machines like the ones proctex is built on, first touching a 4 KiB page costs
// about 10 us: a 16 MiB film zero-filled through std::vector took 40 ms, a tenth of a render,
// where huge pages take about 2 ms. The kernel zeroes the pages, so nothing is written up front.
#include <cstddef>
#include <type_traits>
#include <utility>

namespace proctex {

namespace detail {
// `bytes` of zeroed memory, aligned to 2 MiB when that many bytes or more; throws
// std::bad_alloc when the kernel refuses. `mapped` receives the length unmap_pages must be given.
void* map_zeroed_pages(std::size_t bytes, std::size_t& mapped);
void unmap_pages(void* pointer, std::size_t mapped);
}  // namespace detail

template <class T>
class PageBuffer {
  static_assert(std::is_trivially_copyable_v<T>, "the buffer's bytes start as zeros");

 public:
  PageBuffer() = default;
  explicit PageBuffer(std::size_t count) : count_(count) {
    if (count > 0) data_ = static_cast<T*>(detail::map_zeroed_pages(count * sizeof(T), mapped_));
  }
  ~PageBuffer() { release(); }
  PageBuffer(PageBuffer&& other) noexcept { *this = std::move(other); }
  PageBuffer& operator=(PageBuffer&& other) noexcept {
    if (this != &other) {
      release();
      data_ = std::exchange(other.data_, nullptr);
      count_ = std::exchange(other.count_, 0);
      mapped_ = std::exchange(other.mapped_, 0);
    }
    return *this;
  }
  PageBuffer(const PageBuffer&) = delete;
  PageBuffer& operator=(const PageBuffer&) = delete;

  T* data() { return data_; }
  const T* data() const { return data_; }
  std::size_t size() const { return count_; }
  T& operator[](std::size_t i) { return data_[i]; }
  const T& operator[](std::size_t i) const { return data_[i]; }

 private:
  void release() {
    if (data_) detail::unmap_pages(data_, mapped_);
    data_ = nullptr;
  }
  T* data_ = nullptr;
  std::size_t count_ = 0, mapped_ = 0;
};

}  // namespace proctex
