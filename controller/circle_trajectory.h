// The main task's reference: one revolution of a horizontal circle (SPEC section 3).
//
// The circle starts at the tip's start position p0 heading along `heading` (horizontal, unit),
// with its centre c = p0 + r (z x heading) on the left of the heading, so it is drawn
// counter-clockwise seen from above (clockwise if counter_clockwise is false). The angle follows a
// quintic time scaling over the duration T, with zero velocity and acceleration at both ends:
//   theta(t) = 2 pi (10 u^3 - 15 u^4 + 6 u^5),  u = clamp(t / T, 0, 1),
//   p(t) = c + r (sin(theta) heading - cos(theta) left),  left = +/-(z x heading).
#pragma once

#include <Eigen/Dense>

namespace controller {

struct CircleParams {
  double radius_m = 0.100;
  Eigen::Vector3d heading{1.0, 0.0, 0.0};  // initial direction of travel, horizontal
  bool counter_clockwise = true;           // seen from above (+z)
  double duration_s = 17.3;                // one revolution

  void Validate() const;
};

class CircleTrajectory {
 public:
  CircleTrajectory(const CircleParams& params, const Eigen::Vector3d& p0_W);

  // desired tip position and velocity at time t (s from the start), in W
  void Evaluate(double t, Eigen::Vector3d* p_W, Eigen::Vector3d* v_W) const;

  const Eigen::Vector3d& center() const { return center_; }
  double radius() const { return params_.radius_m; }

 private:
  CircleParams params_;
  Eigen::Vector3d heading_, left_, center_;
};

}  // namespace controller
