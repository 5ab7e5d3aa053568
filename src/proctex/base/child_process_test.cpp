#include "proctex/base/child_process.h"

#include <gtest/gtest.h>

#include <csignal>
#include <cstdio>
#include <cstdlib>
#include <stdexcept>
#include <string>

namespace proctex {
namespace {

TEST(ChildProcess, ReturnsWhatTheBodyWrote) {
  // More than a pipe holds (64 KiB), with stderr written too: both are drained as they come.
  const std::string big(1 << 20, 'x');
  const ChildOutcome outcome = run_in_child_process(
      [&](int fd) {
        std::fprintf(stderr, "first line\nlast line\n");
        write_all(fd, big.data(), big.size());
      },
      10);
  EXPECT_TRUE(outcome.exited);
  EXPECT_EQ(outcome.exit_status, 0);
  EXPECT_EQ(outcome.output, big);
  EXPECT_EQ(outcome.error_tail, "first line\nlast line\n");
}

TEST(ChildProcess, AnAbortACrashAndAThrowEndOnlyTheChild) {
  const ChildOutcome aborted = run_in_child_process(
      [](int) {
        std::fprintf(stderr, "ai_assert failure in Something.cpp(12): x != y\n");
        std::abort();
      },
      10);
  EXPECT_FALSE(aborted.exited);
  EXPECT_EQ(aborted.signal, SIGABRT);
  EXPECT_EQ(describe_failure(aborted),
            "it aborted (an internal assertion failed): ai_assert failure in Something.cpp(12): x != y");

  const ChildOutcome crashed = run_in_child_process([](int) { std::raise(SIGSEGV); }, 10);
  EXPECT_EQ(crashed.signal, SIGSEGV);
  EXPECT_EQ(describe_failure(crashed), "it crashed (SIGSEGV)");

  const ChildOutcome threw = run_in_child_process([](int) { throw std::runtime_error("no"); }, 10);
  EXPECT_TRUE(threw.exited);
  EXPECT_EQ(threw.exit_status, 3);
}

TEST(ChildProcess, ALoopStopsAtTheCpuLimit) {
  const ChildOutcome looped = run_in_child_process(
      [](int) {
        volatile unsigned long spin = 0;
        for (;;) spin = spin + 1;
      },
      1);
  EXPECT_FALSE(looped.exited);
  EXPECT_EQ(looped.signal, SIGXCPU);
  EXPECT_EQ(describe_failure(looped), "it ran past its CPU time limit");
}

}  // namespace
}  // namespace proctex
