#include "controller/circle_trajectory.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace controller {

void CircleParams::Validate() const {
  if (!(radius_m > 0.0)) throw std::invalid_argument("circle.radius_m must be > 0");
  if (!(duration_s > 0.0)) throw std::invalid_argument("circle.duration_s must be > 0");
  if (!(std::hypot(heading.x(), heading.y()) > 1e-9)) {
    throw std::invalid_argument("circle.heading must have a horizontal component");
  }
}

CircleTrajectory::CircleTrajectory(const CircleParams& params, const Eigen::Vector3d& p0_W)
    : params_(params) {
  heading_ = Eigen::Vector3d(params.heading.x(), params.heading.y(), 0.0).normalized();
  left_ = Eigen::Vector3d::UnitZ().cross(heading_);
  if (!params.counter_clockwise) left_ = -left_;
  center_ = p0_W + params.radius_m * left_;
}

void CircleTrajectory::Evaluate(double t, Eigen::Vector3d* p_W, Eigen::Vector3d* v_W) const {
  // quintic time scaling of the angle
  const double T = params_.duration_s;
  const double u = std::clamp(t / T, 0.0, 1.0);
  const double s = u * u * u * (10.0 + u * (-15.0 + 6.0 * u));
  const double ds = (t < 0.0 || t > T) ? 0.0 : 30.0 * u * u * (1.0 - u) * (1.0 - u) / T;
  const double theta = 2.0 * M_PI * s;
  const double dtheta = 2.0 * M_PI * ds;

  // point on the circle and its velocity
  const double r = params_.radius_m;
  *p_W = center_ + r * (std::sin(theta) * heading_ - std::cos(theta) * left_);
  *v_W = r * dtheta * (std::cos(theta) * heading_ + std::sin(theta) * left_);
}

}  // namespace controller
