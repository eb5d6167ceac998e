#include "controller/joint_limits.h"

#include <algorithm>
#include <cmath>

namespace controller {

double BrakingSpeed(double a, double d, double dt) {
  d = std::max(0.0, d);
  if (!std::isfinite(a)) return d / dt;
  // v = (m + f) a dt: m whole periods of a dt less speed each, then f a dt, then 0; the
  // distance covered is a dt^2 (m + 1) (f + m / 2), which must not pass d
  const double D = d / (a * dt * dt);  // the distance in units of a dt^2
  const double m = std::floor(0.5 * (std::sqrt(1.0 + 8.0 * D) - 1.0));
  const double f = std::clamp(D / (m + 1.0) - 0.5 * m, 0.0, 1.0);
  return (m + f) * a * dt;
}

void VelocityBox(const RobotModel& model, const Eigen::VectorXd& vmax, double margin,
                 const Eigen::VectorXd& acceleration, const Eigen::VectorXd& q_cmd, double dt,
                 Eigen::VectorXd& lower, Eigen::VectorXd& upper) {
  const bool braking = acceleration.size() == model.n;
  for (int j = 0; j < model.n; ++j) {
    const JointLimits& lim = model.limits[j];
    const double q_max = lim.upper - margin, q_min = lim.lower + margin;
    double up = std::min(vmax(j), (q_max - q_cmd(j)) / dt);
    double down = std::max(-vmax(j), (q_min - q_cmd(j)) / dt);
    if (braking) {
      // braking matters only within the distance to stop from full speed: D <= (u + 1)(u / 2 + 1)
      // in units of a dt^2, u = vmax / (a dt), bounds it (BrakingSpeed grows with the distance)
      const double a = acceleration(j), unit = a * dt * dt, u = vmax(j) / (a * dt);
      const double reach = (u + 1.0) * (0.5 * u + 1.0) * unit;
      if (!(q_max - q_cmd(j) > reach)) up = std::min(up, BrakingSpeed(a, q_max - q_cmd(j), dt));
      if (!(q_cmd(j) - q_min > reach))
        down = std::max(down, -BrakingSpeed(a, q_cmd(j) - q_min, dt));
    }
    upper(j) = std::max(0.0, up);
    lower(j) = std::min(0.0, down);
  }
}

void AccelerationBox(const Eigen::VectorXd& acceleration, const Eigen::VectorXd& qd_prev, double dt,
                     Eigen::VectorXd& lower, Eigen::VectorXd& upper) {
  for (Eigen::Index j = 0; j < acceleration.size(); ++j) {
    const double step = dt * acceleration(j);
    const double hi = std::min(upper(j), qd_prev(j) + step);
    lower(j) = std::min(hi, std::max(lower(j), qd_prev(j) - step));
    upper(j) = hi;
  }
}

}  // namespace controller
