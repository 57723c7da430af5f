// A loop waiting on several inboxes through one Doorbell wakes for a sample on any of them,
// and a ring that came before it started waiting is not lost.

#include "argus/dds/node.hpp"

#include <gtest/gtest.h>

#include <thread>

namespace argus::dds {
namespace {

using Clock = std::chrono::steady_clock;

TEST(Doorbell, WakesAWaiterWhenRung) {
  Doorbell bell;
  const std::uint64_t seen = bell.rings();
  std::thread ringer([&] { bell.ring(); });
  const auto start = Clock::now();
  bell.wait(seen, start + std::chrono::seconds(30));
  ringer.join();
  EXPECT_LT(Clock::now() - start, std::chrono::seconds(20));  // woken, not timed out
  EXPECT_EQ(bell.rings(), seen + 1);
}

TEST(Doorbell, ARingBeforeTheWaitIsNotLost) {
  Doorbell bell;
  const std::uint64_t seen = bell.rings();
  bell.ring();  // a sample arrived between looking at the inboxes and waiting
  const auto start = Clock::now();
  bell.wait(seen, start + std::chrono::seconds(30));
  EXPECT_LT(Clock::now() - start, std::chrono::seconds(20));
}

TEST(Doorbell, UnrungWaitEndsAtTheDeadline) {
  Doorbell bell;
  const auto deadline = Clock::now() + std::chrono::milliseconds(20);
  bell.wait(bell.rings(), deadline);
  EXPECT_GE(Clock::now(), deadline);
}

}  // namespace
}  // namespace argus::dds
