#include "sim/experiment/hold_prediction.h"

#include <algorithm>
#include <cmath>
#include <vector>

namespace sim {

std::optional<PredictedHold> PredictHold(const HandSpec& h, double kappa,
                                         const controller::ComplianceParams& c,
                                         double observer_gain_per_s, double end_s) {
  if (h.kind != HandKind::kPress || !(kappa > 0.0) || c.law.Md.size() == 0) return std::nullopt;
  for (const Eigen::VectorXd* v : {&c.law.Md, &c.law.Cd, &c.law.Kd}) {
    if (((v->array() - (*v)(0)).abs() > 1e-12 * std::abs((*v)(0))).any()) return std::nullopt;
  }
  const double Md = c.law.Md(0), Cd = c.law.Cd(0), Kd = c.law.Kd(0);
  const bool maxwell = c.model == controller::ViscoelasticModel::kMaxwell;
  const double damping = maxwell ? Kd * Md / Cd : Cd;
  const double dt = 1e-5;  // far below the hand's and the law's time scales
  PredictedHold out;
  out.kappa_m2 = kappa;
  double xi = 0.0, v = 0.0, f_hat = 0.0, integral = 0.0, hand = -h.gap_m, hold_start = 0.0;
  bool holding = false;
  std::vector<double> hold_f;
  for (double t = h.start_s; t < end_s; t += dt) {
    if (!holding) hand += h.speed_m_s * dt;
    const double f = std::max(0.0, h.stiffness_n_m * (hand - kappa * xi));
    f_hat += dt * observer_gain_per_s * (f - f_hat);
    integral += dt * f_hat;
    const double drive = f_hat + (maxwell ? Kd / Cd * integral : 0.0);
    v += dt * (drive - damping * v - Kd * xi) / Md;
    xi += dt * v;
    if (!holding && f >= h.force_n) {
      holding = true;
      hold_start = t;
    } else if (holding) {
      hold_f.push_back(f);
      if (t - hold_start >= h.hold_s) break;
    } else if (t - h.start_s > h.approach_limit_s) {
      return std::nullopt;  // the arm yields away from the hand: no hold to predict
    }
  }
  if (hold_f.empty()) return std::nullopt;
  bool low = false;  // counted as sim/plant/hands.cpp counts them
  for (double f : hold_f) {
    if (f < 0.1 * h.force_n) low = true;
    if (low && f > 0.5 * h.force_n) ++out.returns, low = false;
  }
  out.hold_end_force_n = hold_f.back();
  const double f0 = hold_f.front();
  if (f0 - out.hold_end_force_n > 0.05 * f0) {
    const double target = out.hold_end_force_n + (f0 - out.hold_end_force_n) / std::exp(1.0);
    for (size_t i = 0; i < hold_f.size(); ++i) {
      if (hold_f[i] <= target) {
        out.decay_time_s = static_cast<double>(i) * dt;
        break;
      }
    }
  }
  return out;
}

}  // namespace sim
