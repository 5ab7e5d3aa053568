#pragma once
// Running a program that may crash in its own process: a library that asserts, dereferences a
// bad pointer or loops forever on a hostile file (Assimp on a truncated OFF calls abort()) takes
// down only that process, and the caller turns what happened into a clear error. The program is
// started afresh (posix_spawn, not a bare fork), so it inherits no locks, threads or signal
// handlers of the caller: a fork of a multithreaded process can deadlock in the child's malloc.
#include <cstdint>
#include <string>
#include <string_view>
#include <vector>

namespace proctex {

struct ChildOutcome {
  std::string output;      // everything the program wrote to its stdout
  std::string error_tail;  // the last few lines it printed on stderr (a library's complaint)
  bool exited = false;     // it ended by exiting
  int exit_status = 0;     // when exited
  int signal = 0;          // when killed: the signal (SIGABRT for an assertion, SIGXCPU past the limit)
};

// Runs argv[0] (a path) with `argv`, `input` on its stdin, at most `cpu_seconds` of CPU time and
// `address_space` bytes of memory (0: no limit; the limit is not set in sanitizer builds, whose
// shadow memory needs terabytes of address space), and waits for it. Throws std::runtime_error
// when it cannot be started.
ChildOutcome run_program(const std::vector<std::string>& argv, std::string_view input, int cpu_seconds,
                         std::uint64_t address_space = 0);

// Writes all of `bytes` to fd; false when the pipe is gone.
bool write_all(int fd, const void* bytes, std::size_t size);

// "it aborted (an internal assertion failed): <its last line on stderr>"-style words for an
// outcome that did not exit 0.
std::string describe_failure(const ChildOutcome& outcome);

}  // namespace proctex
