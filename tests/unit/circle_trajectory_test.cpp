#include "controller/circle_trajectory.h"

#include <gtest/gtest.h>

namespace controller {
namespace circle_trajectory_test {

TEST(CircleTrajectory, StartsAtTheTipHeadingPlusXCounterClockwiseAndCloses) {
  CircleParams params;  // 0.1 m, heading +x, counter-clockwise, 17.3 s
  const Eigen::Vector3d p0(0.61, 0.0, 0.008);
  const CircleTrajectory circle(params, p0);
  EXPECT_LT((circle.center() - Eigen::Vector3d(0.61, 0.1, 0.008)).norm(), 1e-15);
  Eigen::Vector3d p, v;
  circle.Evaluate(0.0, &p, &v);
  EXPECT_LT((p - p0).norm(), 1e-15);
  EXPECT_LT(v.norm(), 1e-15);  // quintic: at rest at the start
  circle.Evaluate(0.5, &p, &v);
  EXPECT_GT(v.x(), 0.0);  // heading +x
  EXPECT_NEAR(v.y() / v.x(), 0.0, 0.01);
  circle.Evaluate(17.3 / 2, &p, &v);  // half way: the far side, y = 0.2
  EXPECT_LT((p - Eigen::Vector3d(0.61, 0.2, 0.008)).norm(), 1e-12);
  EXPECT_LT(v.x(), 0.0);  // counter-clockwise seen from above
  circle.Evaluate(17.3, &p, &v);
  EXPECT_LT((p - p0).norm(), 1e-12);
  EXPECT_LT(v.norm(), 1e-12);
  // every point on the circle; velocity matches finite differences
  for (double t = 0.1; t < 17.3; t += 0.37) {
    circle.Evaluate(t, &p, &v);
    EXPECT_NEAR((p - circle.center()).norm(), 0.1, 1e-14);
    Eigen::Vector3d p1, p2, unused;
    circle.Evaluate(t + 1e-6, &p1, &unused);
    circle.Evaluate(t - 1e-6, &p2, &unused);
    EXPECT_LT(((p1 - p2) / 2e-6 - v).norm(), 1e-8);
  }
}

}  // namespace circle_trajectory_test
}  // namespace controller
