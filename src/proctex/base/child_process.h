#pragma once
// Running code that may crash in a child process: a library that asserts, dereferences a bad
// pointer or loops forever on a hostile file (Assimp on a truncated OFF calls abort()) takes down
// only the child, and the caller turns what happened into a clear error.
#include <functional>
#include <string>

namespace proctex {

struct ChildOutcome {
  std::string output;      // everything the body wrote to its descriptor
  std::string error_tail;  // the last few lines the child printed on stderr (a library's complaint)
  bool exited = false;     // it ended by returning (the body ran to its end or threw)
  int exit_status = 0;     // when exited: 0 after the body returned, 3 when it threw
  int signal = 0;          // when killed: the signal (SIGABRT for an assertion, SIGXCPU past the limit)
};

// Forks; the child runs body(fd), writing its result to fd, and exits without running the
// parent's atexit handlers. The child has default handlers for the crash signals (so that a
// sanitizer's or fuzzer's handler does not report the child's crash as the parent's) and at most
// `cpu_seconds` of CPU time. The body must not use threads or the thread pool: the child has only
// the thread that forked. Throws std::runtime_error when no process can be started.
ChildOutcome run_in_child_process(const std::function<void(int fd)>& body, int cpu_seconds);

// Writes all of `bytes` to fd (the child's side); false when the pipe is gone.
bool write_all(int fd, const void* bytes, std::size_t size);

// "killed by SIGABRT (abort: an assertion failed)"-style words for an outcome that did not exit 0.
std::string describe_failure(const ChildOutcome& outcome);

}  // namespace proctex
