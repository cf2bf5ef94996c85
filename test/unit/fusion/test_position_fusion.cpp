#include <gtest/gtest.h>

#include <limits>

#include "reliability_fusion/fusion/position_fusion.h"

using reliability_fusion::fusePositions;
using reliability_fusion::WeightedPosition;

TEST(PositionFusion, WeightedMeanRenormalisesTheWeights)
{
  // weights 0.3 and 0.1 (the prior took the rest): 0.75 * (2, 0, 1) + 0.25 * (4, 4, 1)
  const auto p = fusePositions({ { Eigen::Vector3d(2, 0, 1), 0.3 }, { Eigen::Vector3d(4, 4, 1), 0.1 } });
  ASSERT_TRUE(p);
  EXPECT_NEAR(p->x(), 2.5, 1e-12);
  EXPECT_NEAR(p->y(), 1.0, 1e-12);
  EXPECT_NEAR(p->z(), 1.0, 1e-12);
}

TEST(PositionFusion, NothingUsableGivesNoPosition)
{
  EXPECT_FALSE(fusePositions({}));
  EXPECT_FALSE(fusePositions({ { Eigen::Vector3d(1, 2, 3), 0.0 } }));
  const double nan = std::numeric_limits<double>::quiet_NaN();
  EXPECT_FALSE(fusePositions({ { Eigen::Vector3d(nan, 2, 3), 0.5 } }));
}

TEST(PositionFusion, BadEntriesAreSkipped)
{
  const double nan = std::numeric_limits<double>::quiet_NaN();
  const auto p = fusePositions({ { Eigen::Vector3d(nan, 0, 0), 0.9 }, { Eigen::Vector3d(1, 2, 3), 0.2 },
                                 { Eigen::Vector3d(9, 9, 9), -1.0 } });
  ASSERT_TRUE(p);
  EXPECT_DOUBLE_EQ(p->x(), 1.0);
  EXPECT_DOUBLE_EQ(p->y(), 2.0);
  EXPECT_DOUBLE_EQ(p->z(), 3.0);
}
