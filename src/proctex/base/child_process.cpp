#include "proctex/base/child_process.h"

#include <fcntl.h>
#include <poll.h>
#include <pthread.h>
#include <spawn.h>
#include <sys/resource.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <csignal>
#include <cstring>
#include <stdexcept>

extern char** environ;

namespace proctex {
namespace {

constexpr std::size_t kErrorTail = 2048;

#if defined(__SANITIZE_ADDRESS__)
constexpr bool kSanitized = true;
#elif defined(__has_feature)
#if __has_feature(address_sanitizer)
constexpr bool kSanitized = true;
#else
constexpr bool kSanitized = false;
#endif
#else
constexpr bool kSanitized = false;
#endif

struct Pipe {
  int read = -1, write = -1;
  Pipe() {
    int fds[2];
    // Close-on-exec: a program started at the same time from another thread does not keep them.
    if (pipe2(fds, O_CLOEXEC) != 0) throw std::runtime_error(std::string("cannot make a pipe: ") + std::strerror(errno));
    read = fds[0], write = fds[1];
  }
  ~Pipe() {
    close_read();
    close_write();
  }
  void close_read() {
    if (read >= 0) ::close(read);
    read = -1;
  }
  void close_write() {
    if (write >= 0) ::close(write);
    write = -1;
  }
};

}  // namespace

bool write_all(int fd, const void* bytes, std::size_t size) {
  const char* p = static_cast<const char*>(bytes);
  while (size > 0) {
    const ssize_t n = ::write(fd, p, size);
    if (n < 0 && errno == EINTR) continue;
    if (n <= 0) return false;
    p += n;
    size -= static_cast<std::size_t>(n);
  }
  return true;
}

ChildOutcome run_program(const std::vector<std::string>& argv, std::string_view input, int cpu_seconds,
                         std::uint64_t address_space) {
  if (argv.empty()) throw std::runtime_error("no program to run");
  Pipe in, out, err;
  posix_spawn_file_actions_t actions;
  posix_spawn_file_actions_init(&actions);
  posix_spawn_file_actions_adddup2(&actions, in.read, STDIN_FILENO);
  posix_spawn_file_actions_adddup2(&actions, out.write, STDOUT_FILENO);
  posix_spawn_file_actions_adddup2(&actions, err.write, STDERR_FILENO);
  // Default handlers for every signal, so that nothing the caller ignores stays ignored.
  posix_spawnattr_t attributes;
  posix_spawnattr_init(&attributes);
  sigset_t all;
  sigfillset(&all);
  posix_spawnattr_setsigdefault(&attributes, &all);
  sigset_t none;
  sigemptyset(&none);
  posix_spawnattr_setsigmask(&attributes, &none);
  posix_spawnattr_setflags(&attributes, POSIX_SPAWN_SETSIGDEF | POSIX_SPAWN_SETSIGMASK);
  std::vector<char*> args;
  for (const std::string& a : argv) args.push_back(const_cast<char*>(a.c_str()));
  args.push_back(nullptr);
  pid_t pid = 0;
  const int spawned = posix_spawn(&pid, argv[0].c_str(), &actions, &attributes, args.data(), environ);
  posix_spawn_file_actions_destroy(&actions);
  posix_spawnattr_destroy(&attributes);
  if (spawned != 0) throw std::runtime_error("cannot run " + argv[0] + ": " + std::strerror(spawned));
  // The CPU limit is set from here; the few instructions the child runs before it do not matter.
  const rlimit cpu{static_cast<rlim_t>(cpu_seconds), static_cast<rlim_t>(cpu_seconds) + 1};
  prlimit(pid, RLIMIT_CPU, &cpu, nullptr);
  if (address_space > 0 && !kSanitized) {
    const rlimit memory{static_cast<rlim_t>(address_space), static_cast<rlim_t>(address_space)};
    prlimit(pid, RLIMIT_AS, &memory, nullptr);
  }
  in.close_read();
  out.close_write();
  err.close_write();
  // A child that exits before reading all its input must not kill this process with SIGPIPE:
  // the signal is blocked in this thread while feeding, and a pending one consumed after.
  sigset_t pipe_signal, previous;
  sigemptyset(&pipe_signal);
  sigaddset(&pipe_signal, SIGPIPE);
  pthread_sigmask(SIG_BLOCK, &pipe_signal, &previous);
  fcntl(in.write, F_SETFL, O_NONBLOCK);

  // stdin is fed while stdout and stderr are drained, so that no pipe ever blocks the child.
  ChildOutcome outcome;
  std::size_t fed = 0;
  if (input.empty()) in.close_write();
  pollfd fds[3] = {{out.read, POLLIN, 0}, {err.read, POLLIN, 0}, {in.write, POLLOUT, 0}};
  char buffer[1 << 16];
  while (fds[0].fd >= 0 || fds[1].fd >= 0) {
    if (in.write < 0) fds[2].fd = -1;
    if (poll(fds, 3, -1) < 0) {
      if (errno == EINTR) continue;
      break;
    }
    if (fds[2].fd >= 0 && fds[2].revents != 0) {
      const ssize_t n = (fds[2].revents & POLLOUT) ? ::write(in.write, input.data() + fed, std::min<std::size_t>(input.size() - fed, 1 << 16)) : -1;
      if (n > 0) fed += static_cast<std::size_t>(n);
      if ((n < 0 && errno != EINTR && errno != EAGAIN) || fed == input.size()) in.close_write();
    }
    for (int k = 0; k < 2; ++k) {
      if (fds[k].fd < 0 || fds[k].revents == 0) continue;
      const ssize_t n = ::read(fds[k].fd, buffer, sizeof buffer);
      if (n < 0 && errno == EINTR) continue;
      if (n <= 0) {
        fds[k].fd = -1;
        continue;
      }
      std::string& to = k == 0 ? outcome.output : outcome.error_tail;
      to.append(buffer, static_cast<std::size_t>(n));
      if (k == 1 && to.size() > 2 * kErrorTail) to.erase(0, to.size() - kErrorTail);
    }
  }
  in.close_write();
  const timespec now{0, 0};
  while (sigtimedwait(&pipe_signal, nullptr, &now) == SIGPIPE) {
  }
  pthread_sigmask(SIG_SETMASK, &previous, nullptr);
  if (outcome.error_tail.size() > kErrorTail) outcome.error_tail.erase(0, outcome.error_tail.size() - kErrorTail);

  int status = 0;
  while (waitpid(pid, &status, 0) < 0)
    if (errno != EINTR) throw std::runtime_error(std::string("cannot wait for a process: ") + std::strerror(errno));
  outcome.exited = WIFEXITED(status);
  outcome.exit_status = outcome.exited ? WEXITSTATUS(status) : 0;
  outcome.signal = WIFSIGNALED(status) ? WTERMSIG(status) : 0;
  return outcome;
}

std::string describe_failure(const ChildOutcome& outcome) {
  std::string words;
  if (outcome.exited) {
    words = "it stopped with status " + std::to_string(outcome.exit_status);
  } else if (outcome.signal == SIGXCPU) {
    words = "it ran past its CPU time limit";
  } else if (outcome.signal == SIGABRT) {
    words = "it aborted (an internal assertion failed)";
  } else {
    const char* name = sigabbrev_np(outcome.signal);
    words = std::string("it crashed (SIG") + (name ? name : std::to_string(outcome.signal).c_str()) + ")";
  }
  // The child's last line on stderr, if any: usually the library's own reason.
  std::string tail = outcome.error_tail;
  while (!tail.empty() && (tail.back() == '\n' || tail.back() == '\r' || tail.back() == ' ')) tail.pop_back();
  const std::size_t line = tail.find_last_of('\n');
  if (line != std::string::npos) tail.erase(0, line + 1);
  for (char& c : tail)
    if (static_cast<unsigned char>(c) < 0x20) c = ' ';
  if (!tail.empty()) words += ": " + tail;
  return words;
}

}  // namespace proctex
