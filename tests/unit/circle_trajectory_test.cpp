#include "controller/circle_trajectory.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <vector>

#include "controller/lemniscate_trajectory.h"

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

// The figure eight's distance: a point moved off the path along its normal is that far from it,
// and the distance is, to the bit, Eigen's expression of the distance to the nearest chord
TEST(LemniscateTrajectory, APointsDeviationIsItsDistanceToTheNearestChordAsEigenComputesIt) {
  LemniscateParams params;  // a = 0.1 m, here along x = y
  params.heading = Eigen::Vector3d(1.0, 1.0, 0.0);
  const Eigen::Vector3d p0(0.61, 0.02, 0.008);
  const LemniscateTrajectory eight(params, p0);
  std::vector<Eigen::Vector2d> chords;
  for (int k = 0; k <= 4096; ++k) chords.push_back(eight.PointAt(2.0 * M_PI * k / 4096).head<2>());
  const auto eigens = [&](const Eigen::Vector3d& q) {
    const Eigen::Vector2d p = q.head<2>();
    double best = std::numeric_limits<double>::infinity();
    for (size_t k = 0; k + 1 < chords.size(); ++k) {
      const Eigen::Vector2d d = chords[k + 1] - chords[k];
      const double u =
          std::clamp((p - chords[k]).dot(d) / std::max(d.squaredNorm(), 1e-30), 0.0, 1.0);
      best = std::min(best, (chords[k] + u * d - p).norm());
    }
    return best;
  };
  const double h = std::sqrt(0.5);
  const Eigen::Vector3d heading(h, h, 0.0), left(-h, h, 0.0);
  for (double theta : {0.4, 1.0, 1.6, 2.5, 3.9, 4.7, 5.8}) {
    const Eigen::Vector3d tangent =
        0.1 * std::cos(theta) * heading + 0.1 * std::cos(2.0 * theta) * left;
    const Eigen::Vector3d normal = Eigen::Vector3d::UnitZ().cross(tangent).normalized();
    for (double offset : {0.0, 0.002, -0.005}) {
      const Eigen::Vector3d q = eight.PointAt(theta) + offset * normal + Eigen::Vector3d(0, 0, 0.3);
      EXPECT_NEAR(eight.Deviation(q), std::abs(offset), 7e-8) << theta << " " << offset;
      EXPECT_EQ(eight.Deviation(q), eigens(q)) << theta << " " << offset;
    }
  }
  // the crossing, and a point outside the figure: 0.3 m along the heading from the middle
  EXPECT_NEAR(eight.Deviation(p0), 0.0, 1e-12);
  EXPECT_NEAR(eight.Deviation(p0 + 0.3 * heading), 0.2, 7e-8);
  EXPECT_EQ(eight.Deviation(p0 + 0.3 * heading), eigens(p0 + 0.3 * heading));
}

}  // namespace circle_trajectory_test
}  // namespace controller
