#include "builder/observation.hpp"

#include <gtest/gtest.h>

namespace mpcb::builder {
namespace {

TEST(CurvatureProfile, EmptyIsStraight) {
  const CurvatureProfile straight;
  EXPECT_EQ(straight.segment_at(12.0), 0U);
  EXPECT_EQ(straight.kappa_at(12.0), 0.0);
}

TEST(CurvatureProfile, SegmentInForceIncludesItsStartAndExtendsBeforeTheFirst) {
  const CurvatureProfile turn{{10.0, 20.0, 28.0}, {0.0, 0.19, 0.0}};
  EXPECT_EQ(turn.segment_at(-5.0), 0U);
  EXPECT_EQ(turn.segment_at(19.999), 0U);
  EXPECT_EQ(turn.segment_at(20.0), 1U);
  EXPECT_DOUBLE_EQ(turn.kappa_at(24.0), 0.19);
  EXPECT_EQ(turn.segment_at(28.0), 2U);
  EXPECT_EQ(turn.segment_at(1e6), 2U);
  const CurvatureProfile bend{{5.0}, {0.05}};
  EXPECT_DOUBLE_EQ(bend.kappa_at(0.0), 0.05);  // before the first start: the first's curvature
}

}  // namespace
}  // namespace mpcb::builder
