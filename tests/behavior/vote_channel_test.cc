#include "behavior/vote_channel.h"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>

namespace mexi {
namespace {

constexpr double kTol = 1e-12;

GTEST_TEST(ChannelAccumulator, WeightedSumAddsTheCooperativeVotes) {
  ChannelAccumulator acc(1, 3, CooperativeMerge::kWeightedSum);
  acc.Vote(0, 0, 0.5, 1.0);
  acc.Vote(0, 1, -0.2, 0.5);
  acc.Vote(0, 2, 4.0, 0.0);  // no say
  acc.Accumulate(std::vector<double>{1.0, 1.0, 1.0});
  EXPECT_NEAR(acc.value(0), 0.5 - 0.1, kTol);
  EXPECT_EQ(acc.top(0), 0);
  EXPECT_NEAR(acc.influence(0, 0), 1.0 / 1.5, kTol);
  EXPECT_NEAR(acc.influence(0, 1), 0.5 / 1.5, kTol);
  EXPECT_EQ(acc.influence(0, 2), 0.0);
  // gains weigh the votes
  acc.Accumulate(std::vector<double>{0.5, 1.0, 1.0});
  EXPECT_NEAR(acc.value(0), 0.25 - 0.1, kTol);
}

GTEST_TEST(ChannelAccumulator, WeightedMedianIsTheMotorRule) {
  ChannelAccumulator acc(1, 3, CooperativeMerge::kWeightedMedian);
  acc.Vote(0, 0, 1.0, 0.3, VoteMode::kCooperative, 2.0);
  acc.Vote(0, 1, 0.0, 0.2, VoteMode::kCooperative, 1.0);
  acc.Vote(0, 2, 3.0, 0.6, VoteMode::kCooperative, 0.0);
  acc.Accumulate(std::vector<double>{1.0, 1.0, 1.0});
  // sorted 0.0 (0.2), 1.0 (0.3), 3.0 (0.6): half of 1.1 is reached at 3.0
  EXPECT_EQ(acc.value(0), 3.0);
  EXPECT_NEAR(acc.result(0).velocity, (0.6 + 0.2) / 1.1, kTol);
}

GTEST_TEST(ChannelAccumulator, ACompetitiveTopTakesAllAndTiesGoToTheFirstListed) {
  ChannelAccumulator acc(1, 3, CooperativeMerge::kWeightedSum);
  acc.Vote(0, 0, 7.0, 1.0, VoteMode::kCompetitive);
  acc.Vote(0, 1, 1.0, 1.0);
  acc.Vote(0, 2, 9.0, 1.0, VoteMode::kCompetitive);
  acc.Accumulate(std::vector<double>{1.0, 1.0, 1.0});
  EXPECT_EQ(acc.value(0), 7.0);
  EXPECT_EQ(acc.top(0), 0);
  EXPECT_EQ(acc.influence(0, 0), 1.0);
  EXPECT_EQ(acc.influence(0, 1), 0.0);
  // the same votes, the cooperative one first: it ranks first and the sum is of it alone
  acc.ClearVotes();
  acc.Vote(0, 0, 1.0, 1.0);
  acc.Vote(0, 2, 9.0, 0.8, VoteMode::kCompetitive);
  acc.Accumulate(std::vector<double>{1.0, 1.0, 1.0});
  EXPECT_EQ(acc.value(0), 1.0);
  // ordered votes give a fixed priority
  acc.ClearVotes();
  acc.Vote(0, 0, 0.0, 1.0 / 2, VoteMode::kCompetitive);
  acc.Vote(0, 1, 1.0, 1.0 / 1, VoteMode::kCompetitive);
  acc.Accumulate(std::vector<double>{1.0, 1.0, 1.0});
  EXPECT_EQ(acc.top(0), 1);
}

GTEST_TEST(ChannelAccumulator, NoVoteHoldsAndUnusableVotesHaveNoSay) {
  ChannelAccumulator acc(2, 2, CooperativeMerge::kWeightedSum);
  acc.SetHold(1, 0.25);
  acc.Vote(0, 0, std::numeric_limits<double>::quiet_NaN(), 1.0);
  acc.Vote(0, 1, 2.0, std::numeric_limits<double>::infinity());
  acc.Accumulate(std::vector<double>{1.0, std::numeric_limits<double>::quiet_NaN()});
  EXPECT_EQ(acc.top(0), -1);
  EXPECT_EQ(acc.top(1), -1);
  EXPECT_EQ(acc.value(1), 0.25);
  EXPECT_TRUE(std::isfinite(acc.value(0)));
}

}  // namespace
}  // namespace mexi
