// Nothing about a particular robot or a particular shape is compiled in: the six cases run on a
// second robot (the KUKA LBR iiwa 7 R800, models/iiwa7_pen.urdf) from its own scenarios, and the
// main task draws a figure eight when its scenario asks for one.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <filesystem>

#include "controller/robot_model.h"
#include "sim/experiment/run.h"
#include "sim/experiment/scenario_reader.h"
#include "sim/render/whiteboard.h"
#include "support/process.h"
#include "support/source_paths.h"

namespace sim {
namespace robots_test {

namespace fs = std::filesystem;

std::string Source(const std::string& path) {
  return std::string(testing_support::kSourceDir) + "/" + path;
}

TEST(OtherRobot, TheSixCasesRunOnTheIiwa7WithNoCodeChange) {
  // it is another robot: its own torque limits and link lengths
  const controller::RobotModel iiwa7 =
      controller::LoadUrdf(Source("models/iiwa7_pen.urdf"), "pen_tip");
  const controller::RobotModel iiwa14 =
      controller::LoadUrdf(Source("models/iiwa14_pen.urdf"), "pen_tip");
  EXPECT_EQ(iiwa7.limits[0].effort, 176.0);
  EXPECT_EQ(iiwa14.limits[0].effort, 320.0);
  EXPECT_NEAR(
      iiwa7.X_parent_joint[3].translation().norm() + iiwa7.X_parent_joint[2].translation().norm(),
      0.40, 1e-9);  // shoulder to elbow (0.42 m on the iiwa 14)
  for (int c = 1; c <= 6; ++c) {
    const std::string file = Source("scenarios/iiwa7/case_" + std::to_string(c) + ".yaml");
    const Scenario s = LoadScenario(file);
    RunOptions options;
    options.write = false;
    const RunResult r = RunScenario(s, options);
    ASSERT_TRUE(r.ok()) << file << ": " << r.status;
    const RunFigures& f = r.summary.figures;
    // it drew the circle, about as well as the iiwa 14 does (2.6e-6 m without the wag, 3.5e-5 m
    // with)
    EXPECT_LT(f.circle_error_rms_m, c == 2 || c >= 5 ? 8e-5 : 3e-5) << file;
    EXPECT_GT(f.circle_error_rms_m, 5e-7) << file;
    EXPECT_DOUBLE_EQ(f.main_task_min_scale, 1.0) << file;
    EXPECT_LE(f.max_velocity_ratio, 1.0) << file;
    EXPECT_LE(f.max_torque_ratio, 1.0) << file;
    EXPECT_GT(f.min_range_margin_rad, 0.05) << file;
    EXPECT_EQ(r.summary.pushes.size(), s.pushes.size()) << file;
    if (!s.pushes.empty()) EXPECT_LT(f.max_observer_rms_error_fraction, 0.10) << file;
    // the centre of its circle is its own (the iiwa 14's is at x = 0.61 m)
    EXPECT_NEAR(r.summary.circle_center_m[0], 0.52, 1e-6) << file;
  }
}

TEST(Lemniscate, TheMainTaskDrawsAFigureEightThroughItsStartPoint) {
  const fs::path out = testing_support::TempPath("lemniscate");
  fs::remove_all(out);
  const Scenario s = LoadScenario(Source("scenarios/shapes/lemniscate.yaml"));
  RunOptions options;
  options.out_dir = out.string();
  const RunResult r = RunScenario(s, options);
  ASSERT_TRUE(r.ok()) << r.status;
  EXPECT_LT(r.summary.figures.circle_error_rms_m, 1e-5);  // the tracking error, as on the circle
  EXPECT_LT(r.summary.figures.radial_error_max_m, 1e-4);  // the drawn path lies on the figure eight
  EXPECT_FALSE(r.summary.circle_radius_m.has_value());

  // the ink, read back from the time series: a figure eight 0.2 m by 0.1 m about the start point
  const DrawnRun drawn = ReadDrawnRun(r.directory, r.summary.board_z_m);
  const Eigen::Vector2d p0(r.summary.circle_center_m[0], r.summary.circle_center_m[1]);
  double x_min = 1e9, x_max = -1e9, y_min = 1e9, y_max = -1e9;
  int near_middle = 0, left_above = 0, left_below = 0, right_above = 0, right_below = 0;
  for (const auto& stroke : drawn.ink.strokes()) {
    for (const Eigen::Vector3d& p : stroke) {
      const Eigen::Vector2d d = p.head<2>() - p0;
      x_min = std::min(x_min, d.x()), x_max = std::max(x_max, d.x());
      y_min = std::min(y_min, d.y()), y_max = std::max(y_max, d.y());
      near_middle += d.norm() < 0.002;
      // the lobes: on the left (x < 0) and the right, each with ink above and below its axis
      if (std::abs(d.x()) > 0.03)
        (d.x() < 0 ? (d.y() > 0 ? left_above : left_below)
                   : (d.y() > 0 ? right_above : right_below))++;
    }
  }
  EXPECT_NEAR(x_min, -0.1, 1e-3);
  EXPECT_NEAR(x_max, 0.1, 1e-3);
  // y = (a/2) sin(2 theta) reaches a/2 = 0.05 m
  EXPECT_NEAR(y_min, -0.05, 1e-3);
  EXPECT_NEAR(y_max, 0.05, 1e-3);
  EXPECT_GT(near_middle, 2);  // it passes its middle at the start, half way and at the end
  for (int lobe : {left_above, left_below, right_above, right_below}) EXPECT_GT(lobe, 50);
  // the desired path was drawn beside it, and the drawing exists
  EXPECT_GT(drawn.desired.size(), 500u);
  EXPECT_TRUE(fs::exists(fs::path(r.directory) / "whiteboard.png"));
  fs::remove_all(out);
}

}  // namespace robots_test
}  // namespace sim
