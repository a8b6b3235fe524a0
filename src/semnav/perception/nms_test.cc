#include "semnav/perception/nms.h"

#include <gtest/gtest.h>

namespace semnav::perception {
namespace {

Candidate Box(float x, float y, float w, float h, int cls, float score) { return {{x, y, w, h}, cls, score}; }

TEST(NmsTest, OverlappingBoxesOfOneClassKeepTheBest) {
  // IoU of [0,0,10,10] and [1,0,10,10] = 90 / 110 = 0.82 > 0.45.
  const std::vector<Candidate> c = {Box(0, 0, 10, 10, 0, 0.6F), Box(1, 0, 10, 10, 0, 0.9F)};
  EXPECT_EQ(NonMaximumSuppression(c, {}), std::vector<int>({1}));
}

TEST(NmsTest, DifferentClassesDoNotSuppressEachOtherUnlessAgnostic) {
  const std::vector<Candidate> c = {Box(0, 0, 10, 10, 0, 0.6F), Box(1, 0, 10, 10, 3, 0.9F)};
  EXPECT_EQ(NonMaximumSuppression(c, {}), std::vector<int>({1, 0}));
  NmsOptions agnostic;
  agnostic.class_agnostic = true;
  EXPECT_EQ(NonMaximumSuppression(c, agnostic), std::vector<int>({1}));
}

TEST(NmsTest, OverlapBelowThresholdKeepsBoth) {
  // IoU of [0,0,10,10] and [5,0,10,10] = 50 / 150 = 0.33 < 0.45; at 0.3 one goes.
  const std::vector<Candidate> c = {Box(0, 0, 10, 10, 0, 0.8F), Box(5, 0, 10, 10, 0, 0.7F)};
  EXPECT_EQ(NonMaximumSuppression(c, {}).size(), 2U);
  NmsOptions strict;
  strict.iou_threshold = 0.3F;
  EXPECT_EQ(NonMaximumSuppression(c, strict), std::vector<int>({0}));
}

TEST(NmsTest, ChainKeepsBoxesTheWinnerDoesNotOverlap) {
  // A overlaps B, B overlaps C, A and C are disjoint: A wins, B goes, C stays.
  const std::vector<Candidate> c = {Box(0, 0, 10, 10, 1, 0.9F), Box(4, 0, 10, 10, 1, 0.8F), Box(9, 0, 10, 10, 1, 0.7F)};
  NmsOptions o;
  o.iou_threshold = 0.4F;
  EXPECT_EQ(NonMaximumSuppression(c, o), std::vector<int>({0, 2}));
}

TEST(NmsTest, EmptyInputAndResultOrderedByScore) {
  EXPECT_TRUE(NonMaximumSuppression({}, {}).empty());
  const std::vector<Candidate> c = {Box(0, 0, 5, 5, 0, 0.4F), Box(100, 0, 5, 5, 1, 0.95F), Box(200, 0, 5, 5, 0, 0.7F)};
  EXPECT_EQ(NonMaximumSuppression(c, {}), std::vector<int>({1, 2, 0}));
}

TEST(NmsTest, IntersectionOverUnion) {
  EXPECT_FLOAT_EQ(IntersectionOverUnion({0, 0, 10, 10}, {5, 0, 10, 10}), 50.0F / 150.0F);
  EXPECT_FLOAT_EQ(IntersectionOverUnion({0, 0, 10, 10}, {20, 20, 5, 5}), 0.0F);
  EXPECT_FLOAT_EQ(IntersectionOverUnion({0, 0, 0, 0}, {0, 0, 0, 0}), 0.0F);
}

}  // namespace
}  // namespace semnav::perception
