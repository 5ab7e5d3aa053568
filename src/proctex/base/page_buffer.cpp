#include "proctex/base/page_buffer.h"

#include <sys/mman.h>

#include <cstdint>
#include <new>

namespace proctex::detail {
namespace {

constexpr std::size_t kHugePage = std::size_t{2} << 20;

}  // namespace

void* map_zeroed_pages(std::size_t bytes, std::size_t& mapped) {
  // Huge pages need 2 MiB alignment: map a huge page more than asked, then give back the
  // unaligned head and the tail.
  const bool huge = bytes >= kHugePage;
  const std::size_t rounded = huge ? (bytes + kHugePage - 1) / kHugePage * kHugePage : bytes;
  const std::size_t asked = huge ? rounded + kHugePage : rounded;
  void* raw = mmap(nullptr, asked, PROT_READ | PROT_WRITE, MAP_PRIVATE | MAP_ANONYMOUS, -1, 0);
  if (raw == MAP_FAILED) throw std::bad_alloc();
  if (!huge) {
    mapped = asked;
    return raw;
  }
  const auto start = reinterpret_cast<std::uintptr_t>(raw);
  const std::uintptr_t aligned = (start + kHugePage - 1) & ~(kHugePage - 1);
  if (aligned > start) munmap(raw, aligned - start);
  const std::uintptr_t end = aligned + rounded, asked_end = start + asked;
  if (asked_end > end) munmap(reinterpret_cast<void*>(end), asked_end - end);
  void* pointer = reinterpret_cast<void*>(aligned);
#ifdef MADV_HUGEPAGE
  madvise(pointer, rounded, MADV_HUGEPAGE);  // advice only: without it, 4 KiB pages still work
#endif
  mapped = rounded;
  return pointer;
}

void unmap_pages(void* pointer, std::size_t mapped) { munmap(pointer, mapped); }

}  // namespace proctex::detail
