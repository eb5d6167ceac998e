// A second closed shape for the main task: a figure eight (the lemniscate of Gerono), once round.
//
// It starts at the tip's start position p0, which is its crossing point and its middle, with the
// path parameter theta(t) = 2 pi s(t) of trajectory.h's quintic time scaling:
//   p(t) = p0 + a sin(theta) heading + (a / 2) sin(2 theta) left,  left = z x heading,
// so it spans 2a along the heading and a across it, and leaves p0 at 45 degrees to the heading.
#pragma once

#include <Eigen/Dense>
#include <vector>

#include "controller/trajectory.h"

namespace controller {

struct LemniscateParams {
  double half_width_m = 0.100;             // a: the half length along the heading
  Eigen::Vector3d heading{1.0, 0.0, 0.0};  // the long axis, horizontal
  double duration_s = 17.3;                // once round

  void Validate() const;  // throws ParameterError naming the key
};

class LemniscateTrajectory : public ClosedPath {
 public:
  LemniscateTrajectory(const LemniscateParams& params, const Eigen::Vector3d& p0_W);
  Eigen::Vector3d PointAt(double theta) const;  // the point at the path angle theta
  void Evaluate(double t, Eigen::Vector3d* p_W, Eigen::Vector3d* v_W) const override;
  Eigen::Vector3d center() const override { return p0_; }
  // the horizontal distance to the path (a polyline of 4096 chords: sagitta below 7e-8 m at
  // a = 0.1 m, 6.2e-8 m where the loops bend most)
  double Deviation(const Eigen::Vector3d& p_W) const override;

 private:
  double a_;  // half width
  Eigen::Vector3d p0_, heading_, left_;
  std::vector<Eigen::Vector2d> path_;
};

}  // namespace controller
