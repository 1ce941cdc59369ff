#include "milp/child_process.hpp"

#include <gtest/gtest.h>
#include <unistd.h>

#include <atomic>
#include <chrono>
#include <stdexcept>
#include <string>
#include <thread>
#include <vector>

namespace tspcn::milp {
namespace {

double seconds_since(std::chrono::steady_clock::time_point t) {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - t).count();
}

TEST(ChildProcess, ReturnsTheAnswerBytes) {
  std::string big(1 << 20, 'x');  // more than a pipe holds at once
  big[12345] = '\0';
  const ChildOutcome out = run_in_child([&] { return big; }, ChildLimits{});
  ASSERT_EQ(out.end, ChildOutcome::End::answered) << out.failure;
  EXPECT_EQ(out.answer, big);
  EXPECT_FALSE(out.asked);
}

TEST(ChildProcess, AnExceptionComesBackAsAFailureWithItsText) {
  const ChildOutcome out =
      run_in_child([]() -> std::string { throw std::runtime_error("no luck"); }, ChildLimits{});
  EXPECT_EQ(out.end, ChildOutcome::End::failed);
  EXPECT_EQ(out.failure, "no luck");
}

TEST(ChildProcess, ACrashIsAFailureNamingTheSignal) {
  const ChildOutcome out = run_in_child([]() -> std::string { std::abort(); }, ChildLimits{});
  EXPECT_EQ(out.end, ChildOutcome::End::failed);
  EXPECT_NE(out.failure.find("signal"), std::string::npos) << out.failure;
}

TEST(ChildProcess, AtTheDeadlineTheChildIsAskedAndAnswers) {
  ChildLimits limits;
  limits.seconds = 0.2;
  const auto start = std::chrono::steady_clock::now();
  const ChildOutcome out = run_in_child(
      [] {
        long polls = 0;
        while (!stop_requested()) {
          ++polls;
          usleep(1000);
        }
        return std::string("stopped after polling");
      },
      limits);
  ASSERT_EQ(out.end, ChildOutcome::End::answered) << out.failure;
  EXPECT_EQ(out.answer, "stopped after polling");
  EXPECT_TRUE(out.asked);
  EXPECT_FALSE(out.stopped);
  EXPECT_LT(seconds_since(start), 5.0);
}

TEST(ChildProcess, TheStopFlagAsksTheChild) {
  std::atomic<bool> stop{false};
  ChildLimits limits;
  limits.stop = &stop;
  std::thread setter([&] {
    std::this_thread::sleep_for(std::chrono::milliseconds(100));
    stop = true;
  });
  const ChildOutcome out = run_in_child(
      [] {
        while (!stop_requested()) usleep(1000);
        return std::string("ok");
      },
      limits);
  setter.join();
  ASSERT_EQ(out.end, ChildOutcome::End::answered) << out.failure;
  EXPECT_TRUE(out.asked);
  EXPECT_TRUE(out.stopped);
}

TEST(ChildProcess, AChildThatIgnoresTheRequestIsKilledAfterTheGrace) {
  ChildLimits limits;
  limits.seconds = 0.1;
  limits.grace = 0.2;
  const auto start = std::chrono::steady_clock::now();
  const ChildOutcome out = run_in_child(
      [] {
        const auto begin = std::chrono::steady_clock::now();
        while (seconds_since(begin) < 60.0) sleep(1);  // never looks (a signal cuts a sleep short)
        return std::string("too late");
      },
      limits);
  EXPECT_EQ(out.end, ChildOutcome::End::killed);
  EXPECT_TRUE(out.answer.empty());
  EXPECT_LT(seconds_since(start), 10.0);  // not the child's 60 s
}

#if !defined(__SANITIZE_ADDRESS__)
TEST(ChildProcess, TheMemoryLimitHoldsInTheChild) {
  ChildLimits limits;
  limits.memory_mb = 2048;
  const ChildOutcome out = run_in_child(
      [] {
        std::vector<char> big(std::size_t{4} << 30, 1);  // 4 GiB
        return std::string(1, big.back());
      },
      limits);
  EXPECT_EQ(out.end, ChildOutcome::End::failed);
  EXPECT_EQ(out.failure, "out of memory");
}
#endif

}  // namespace
}  // namespace tspcn::milp
