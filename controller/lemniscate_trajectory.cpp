#include "controller/lemniscate_trajectory.h"

#include <algorithm>
#include <cmath>
#include <limits>

#include "controller/parameter_error.h"

namespace controller {

void LemniscateParams::Validate() const {
  if (!(half_width_m >= 1e-4 && half_width_m <= 2.0)) {
    throw ParameterError("half_width_m", "expected a half width in (0, 2] m");
  }
  if (!heading.allFinite() || std::hypot(heading.x(), heading.y()) < 1e-9) {
    throw ParameterError("heading", "expected a direction with a horizontal part");
  }
  if (!(duration_s >= 1e-3 && duration_s <= 3600.0)) {
    throw ParameterError("duration_s", "expected a duration in (0, 3600] s");
  }
}

LemniscateTrajectory::LemniscateTrajectory(const LemniscateParams& params,
                                           const Eigen::Vector3d& p0_W)
    : ClosedPath(params.duration_s), a_(params.half_width_m), p0_(p0_W) {
  heading_ = Eigen::Vector3d(params.heading.x(), params.heading.y(), 0.0).normalized();
  left_ = Eigen::Vector3d::UnitZ().cross(heading_);
  constexpr int kChords = 4096;
  for (int k = 0; k <= kChords; ++k) path_.push_back(PointAt(2.0 * M_PI * k / kChords).head<2>());
}

Eigen::Vector3d LemniscateTrajectory::PointAt(double theta) const {
  return p0_ + a_ * std::sin(theta) * heading_ + 0.5 * a_ * std::sin(2.0 * theta) * left_;
}

void LemniscateTrajectory::Evaluate(double t, Eigen::Vector3d* p_W, Eigen::Vector3d* v_W) const {
  double theta = 0.0, dtheta = 0.0;
  Phase(t, &theta, &dtheta);
  *p_W = PointAt(theta);
  *v_W = a_ * dtheta * (std::cos(theta) * heading_ + std::cos(2.0 * theta) * left_);
}

double LemniscateTrajectory::Deviation(const Eigen::Vector3d& p_W) const {
  // the distance to each of the 4096 chords, in scalars (a run's figures call this once a period:
  // without a small vector's expression per chord, a sanitized build 16 times sooner; the
  // same operations in the same order as Eigen's)
  const double px = p_W.x(), py = p_W.y();
  double best = std::numeric_limits<double>::infinity();
  for (size_t k = 0; k + 1 < path_.size(); ++k) {
    const double ax = path_[k].x(), ay = path_[k].y();
    const double dx = path_[k + 1].x() - ax, dy = path_[k + 1].y() - ay;
    const double along = (px - ax) * dx + (py - ay) * dy;
    const double u = std::clamp(along / std::max(dx * dx + dy * dy, 1e-30), 0.0, 1.0);
    const double ex = ax + u * dx - px, ey = ay + u * dy - py;
    best = std::min(best, std::sqrt(ex * ex + ey * ey));
  }
  return best;
}

}  // namespace controller
