// The project's robot model, and seeded random states, for tests.
#pragma once

#include <Eigen/Dense>
#include <random>
#include <string>

#include "controller/robot_model.h"
#include "support/source_paths.h"

namespace testing_support {

inline std::string SourcePath(const std::string& relative) {
  return std::string(kSourceDir) + "/" + relative;
}

inline const controller::RobotModel& Iiwa() {
  static const controller::RobotModel model =
      controller::LoadUrdf(SourcePath("models/iiwa14_pen.urdf"), "pen_tip");
  return model;
}

// uniform inside the joint ranges (or within +/- scale for velocities)
inline Eigen::VectorXd RandomConfiguration(const controller::RobotModel& m, std::mt19937_64& rng) {
  std::uniform_real_distribution<double> u(0.0, 1.0);
  Eigen::VectorXd q(m.n);
  for (int i = 0; i < m.n; ++i) {
    q(i) = m.limits[i].lower + (m.limits[i].upper - m.limits[i].lower) * u(rng);
  }
  return q;
}

inline Eigen::VectorXd RandomVector(int n, double scale, std::mt19937_64& rng) {
  std::uniform_real_distribution<double> u(-scale, scale);
  Eigen::VectorXd v(n);
  for (int i = 0; i < n; ++i) v(i) = u(rng);
  return v;
}

}  // namespace testing_support
