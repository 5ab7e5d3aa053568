#include "proctex/base/child_process.h"

#include <gtest/gtest.h>

#include <csignal>
#include <stdexcept>
#include <string>

namespace proctex {
namespace {

ChildOutcome shell(const std::string& script, std::string_view input = {}, int cpu_seconds = 10) {
  return run_program({"/bin/sh", "-c", script}, input, cpu_seconds);
}

TEST(ChildProcess, FeedsStdinAndReturnsStdoutAndStderr) {
  // More than a pipe holds (64 KiB) each way, with stderr written too: all are served together.
  const std::string big(1 << 20, 'x');
  const ChildOutcome outcome = shell("echo first line >&2; echo last line >&2; cat", big);
  EXPECT_TRUE(outcome.exited);
  EXPECT_EQ(outcome.exit_status, 0);
  EXPECT_EQ(outcome.output, big);
  EXPECT_EQ(outcome.error_tail, "first line\nlast line\n");
}

TEST(ChildProcess, AChildThatStopsReadingEarlyDoesNotStopTheCaller) {
  const ChildOutcome outcome = shell("exit 4", std::string(1 << 20, 'y'));
  EXPECT_TRUE(outcome.exited);
  EXPECT_EQ(outcome.exit_status, 4);
  EXPECT_EQ(describe_failure(outcome), "it stopped with status 4");
}

TEST(ChildProcess, AnAbortAndACrashEndOnlyTheChild) {
  const ChildOutcome aborted = shell("echo 'ai_assert failure in Something.cpp(12): x != y' >&2; kill -ABRT $$");
  EXPECT_FALSE(aborted.exited);
  EXPECT_EQ(aborted.signal, SIGABRT);
  EXPECT_EQ(describe_failure(aborted),
            "it aborted (an internal assertion failed): ai_assert failure in Something.cpp(12): x != y");
  const ChildOutcome crashed = shell("kill -SEGV $$");
  EXPECT_EQ(crashed.signal, SIGSEGV);
  EXPECT_EQ(describe_failure(crashed), "it crashed (SIGSEGV)");
}

TEST(ChildProcess, ALoopStopsAtTheCpuLimit) {
  const ChildOutcome looped = shell("while :; do :; done", {}, 1);
  EXPECT_FALSE(looped.exited);
  EXPECT_EQ(looped.signal, SIGXCPU);
  EXPECT_EQ(describe_failure(looped), "it ran past its CPU time limit");
}

TEST(ChildProcess, AnAddressSpaceLimitStopsAHugeAllocation) {
#if defined(__SANITIZE_ADDRESS__)
  GTEST_SKIP() << "sanitizer builds set no address-space limit";
#elif defined(__has_feature)
#if __has_feature(address_sanitizer)
  GTEST_SKIP() << "sanitizer builds set no address-space limit";
#endif
#endif
  // 1 GiB asked for under a 256 MiB limit fails; 1 MiB does not.
  const ChildOutcome outcome = run_program({"/usr/bin/python3", "-c", "x = bytearray(1 << 30)"}, {}, 10, 256u << 20);
  EXPECT_TRUE(outcome.exited);
  EXPECT_NE(outcome.exit_status, 0);
  EXPECT_NE(outcome.error_tail.find("MemoryError"), std::string::npos) << outcome.error_tail;
  const ChildOutcome small = run_program({"/usr/bin/python3", "-c", "x = bytearray(1 << 20)"}, {}, 10, 256u << 20);
  EXPECT_EQ(small.exit_status, 0) << small.error_tail;
}

TEST(ChildProcess, AProgramThatDoesNotExistIsAnError) {
  EXPECT_THROW(run_program({"/nonexistent/program"}, {}, 1), std::runtime_error);
}

}  // namespace
}  // namespace proctex
