// The listener side of the DDS seam in one process: Fast DDS's own threads call an Inbox's
// on_data_available and the match listener while a loop of ours waits on a Doorbell and takes
// from the Inbox. What the TSan build runs these for (tools/ci/sanitizers.sh): the samples and
// matches cross threads only under the inbox's, the bell's and the match bell's locks.

#include "argus/dds/node.hpp"
#include "argusPubSubTypes.h"
#include "test_domain.hpp"

#include <gtest/gtest.h>

#include <thread>

namespace argus::dds {
namespace {

using Clock = std::chrono::steady_clock;

// Waits (up to 20 s) on the match bell until `writer` has matched a reader.
bool wait_matched(eprosima::fastdds::dds::DataWriter* writer) {
  const auto until = Clock::now() + std::chrono::seconds(20);
  for (;;) {
    const std::uint64_t seen = match_bell().rings();
    if (matched(writer) > 0) return true;
    if (Clock::now() >= until) return false;
    match_bell().wait(seen, until);
  }
}

TEST(Listener, EverySampleWrittenReachesALoopWaitingOnItsDoorbellInOrder) {
  constexpr int kSamples = 200;
  Node node(test::claim_domain_for_this_test(), "listener-test", "", run_partition("listener-test/slow/1"));
  // The observation topic: KEEP_ALL on both ends, so that no sample may be replaced in flight.
  Inbox<msg::ObservedPosition> inbox;
  Doorbell bell;
  inbox.ring_also(&bell);
  node.reader<msg::ObservedPositionPubSubType>(TopicId::kObservation, &inbox);
  eprosima::fastdds::dds::DataWriter* writer = node.writer<msg::ObservedPositionPubSubType>(TopicId::kObservation);
  ASSERT_TRUE(wait_matched(writer));

  // The loop an agent runs: look at the inbox, else wait on the bell; on its own thread while
  // Fast DDS's threads deliver.
  std::vector<double> times;
  std::thread loop([&] {
    const auto until = Clock::now() + std::chrono::seconds(30);
    const auto none = [] { return false; };
    while (static_cast<int>(times.size()) < kSamples && Clock::now() < until) {
      const std::uint64_t seen = bell.rings();
      const auto o = inbox.take([](const msg::ObservedPosition&) { return true; }, Clock::now(), none);
      if (o) {
        times.push_back(o->time());
        continue;
      }
      bell.wait(seen, until);
    }
  });
  for (int i = 0; i < kSamples; ++i) {
    msg::ObservedPosition o;
    o.time(0.1 * i);  // distinct samples: an Inbox drops an exact copy as a resend
    publish(writer, o);
  }
  loop.join();
  ASSERT_EQ(times.size(), static_cast<size_t>(kSamples));
  for (int i = 0; i < kSamples; ++i) EXPECT_EQ(times[static_cast<size_t>(i)], 0.1 * i);  // one writer keeps its order
}

}  // namespace
}  // namespace argus::dds
