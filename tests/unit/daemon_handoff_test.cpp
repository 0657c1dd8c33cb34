// aloftd's hand-offs (daemon/core/handoff.hpp): Latest keeps the newest snapshot and counts
// versions; Inbox keeps order, drops the oldest when full and counts it; and both stay whole when
// two threads hammer them.
#include "core/handoff.hpp"

#include <gtest/gtest.h>

#include <stdexcept>
#include <thread>

namespace aloft::daemon {
namespace {

TEST(Handoff, LatestHoldsTheNewestSnapshotAndCountsPublications) {
  Latest<int> latest;
  EXPECT_EQ(latest.get(), nullptr);
  EXPECT_EQ(latest.version(), 0u);
  latest.publish(std::make_shared<const int>(1));
  const auto held = latest.get();
  latest.publish(std::make_shared<const int>(2));
  EXPECT_EQ(*held, 1);  // a reader's snapshot is never changed under it
  EXPECT_EQ(*latest.get(), 2);
  EXPECT_EQ(latest.version(), 2u);
}

TEST(Handoff, InboxKeepsOrderAndDropsTheOldestWhenFull) {
  Inbox<int> inbox(3);
  for (int k = 1; k <= 5; ++k) inbox.push(k);
  EXPECT_EQ(inbox.drops(), 2);
  EXPECT_EQ(inbox.take_all(), (std::vector<int>{3, 4, 5}));
  EXPECT_TRUE(inbox.take_all().empty());
  EXPECT_THROW(Inbox<int>(0), std::invalid_argument);
}

TEST(Handoff, TwoThreadsLoseNothingButTheCountedDrops) {
  Inbox<int> inbox(64);
  Latest<int> latest;
  constexpr int kMessages = 20000;
  std::thread producer([&] {
    for (int k = 0; k < kMessages; ++k) {
      inbox.push(k);
      latest.publish(std::make_shared<const int>(k));
    }
  });
  long taken = 0;
  int last = -1;
  bool ordered = true;
  while (taken + inbox.drops() < kMessages) {
    for (const int k : inbox.take_all()) {
      ordered = ordered && k > last;
      last = k;
      ++taken;
    }
    if (const auto seen = latest.get()) ordered = ordered && *seen >= 0;
  }
  producer.join();
  for (const int k : inbox.take_all()) {
    ordered = ordered && k > last;
    last = k;
    ++taken;
  }
  EXPECT_TRUE(ordered);
  EXPECT_EQ(taken + inbox.drops(), kMessages);
  EXPECT_EQ(*latest.get(), kMessages - 1);
  EXPECT_EQ(latest.version(), static_cast<std::uint64_t>(kMessages));
}

}  // namespace
}  // namespace aloft::daemon
