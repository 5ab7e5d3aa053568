#pragma once
// Parallel loops over index ranges. Work is split into fixed-size chunks whose boundaries do not
// depend on the thread count, so a kernel that writes each index independently gives the same
// bits with any number of threads.
#include <cstddef>
#include <functional>

namespace proctex {

// Calls body(begin, end) for consecutive chunks of [0, count) of at most `chunk` indices, on up
// to `threads` threads (0: all hardware threads).
void parallel_for_chunks(std::size_t count, std::size_t chunk, int threads,
                         const std::function<void(std::size_t, std::size_t)>& body);

// Number of hardware threads.
int hardware_threads();

}  // namespace proctex
