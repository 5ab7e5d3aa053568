#include "proctex/base/child_process.h"

#include <poll.h>
#include <sys/resource.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cerrno>
#include <csignal>
#include <cstring>
#include <stdexcept>

namespace proctex {
namespace {

constexpr std::size_t kErrorTail = 2048;

struct Pipe {
  int read = -1, write = -1;
  Pipe() {
    int fds[2];
    if (pipe(fds) != 0) throw std::runtime_error(std::string("cannot make a pipe: ") + std::strerror(errno));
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

[[noreturn]] void run_child(const std::function<void(int)>& body, Pipe& out, Pipe& err, int cpu_seconds) {
  out.close_read();
  err.close_read();
  dup2(err.write, STDERR_FILENO);
  for (int s : {SIGSEGV, SIGBUS, SIGILL, SIGFPE, SIGABRT, SIGXCPU, SIGTRAP}) std::signal(s, SIG_DFL);
  const rlimit cpu{static_cast<rlim_t>(cpu_seconds), static_cast<rlim_t>(cpu_seconds) + 1};
  setrlimit(RLIMIT_CPU, &cpu);
  int status = 0;
  try {
    body(out.write);
  } catch (...) {
    status = 3;
  }
  _exit(status);
}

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

ChildOutcome run_in_child_process(const std::function<void(int fd)>& body, int cpu_seconds) {
  Pipe out, err;
  const pid_t pid = fork();
  if (pid < 0) throw std::runtime_error(std::string("cannot start a process: ") + std::strerror(errno));
  if (pid == 0) run_child(body, out, err, cpu_seconds);
  out.close_write();
  err.close_write();

  // Both pipes are drained together, so that a child filling one is never blocked on it.
  ChildOutcome outcome;
  pollfd fds[2] = {{out.read, POLLIN, 0}, {err.read, POLLIN, 0}};
  char buffer[1 << 16];
  while (fds[0].fd >= 0 || fds[1].fd >= 0) {
    if (poll(fds, 2, -1) < 0) {
      if (errno == EINTR) continue;
      break;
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
    words = outcome.exit_status == 3 ? "it failed unexpectedly" : "it stopped with status " + std::to_string(outcome.exit_status);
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
