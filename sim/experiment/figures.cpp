#include "sim/experiment/figures.h"

#include <algorithm>
#include <cmath>

namespace sim {

void TrackingFigures(const Trace& trace, const controller::Trajectory& reference, RunFigures* out) {
  const int N = trace.size;
  double sum = 0.0, sum2 = 0.0, max = 0.0, radial2 = 0.0, radial_max = 0.0;
  for (int k = 0; k < N; ++k) {
    const double e = trace.error(k);
    sum += e;
    sum2 += e * e;
    max = std::max(max, e);
    const double radial = reference.Deviation(trace.p_true.row(k).transpose());
    radial2 += radial * radial;
    radial_max = std::max(radial_max, std::abs(radial));
  }
  out->circle_error_rms_m = N ? std::sqrt(sum2 / N) : 0.0;
  out->circle_error_mean_m = N ? sum / N : 0.0;
  out->circle_error_max_m = max;
  out->radial_error_rms_m = N ? std::sqrt(radial2 / N) : 0.0;
  out->radial_error_max_m = radial_max;
  double scale_min = 1.0;
  for (int k = 0; k < N; ++k) scale_min = std::min(scale_min, trace.scale(k, 0));
  out->main_task_min_scale = scale_min;
}

void ObserverFigures(const Trace& tr, RunFigures* out) {
  const double err2 =
      (tr.tau_ext_hat.topRows(tr.size) - tr.tau_ext_true.topRows(tr.size)).squaredNorm();
  out->observer_rms_error_run_nm = tr.size ? std::sqrt(err2 / tr.size) : 0.0;
  out->law_final_displacement_rad =
      tr.size ? tr.law_dq.row(tr.size - 1).cwiseAbs().maxCoeff() : 0.0;
}

void ContactFigures(const std::vector<ContactRecord>& contacts, RunFigures* out) {
  if (contacts.empty()) {  // (no hand: none, not 0 N)
    out->contact_peak_force_max_n = out->contact_hold_end_force_max_n =
        out->contact_limit_ratio_max = std::nan("");
    return;
  }
  // (a hold's figure from the presses alone: an impact does not hold)
  out->contact_hold_end_force_max_n = std::nan("");
  for (const ContactRecord& c : contacts) {
    out->contact_peak_force_max_n = std::max(out->contact_peak_force_max_n, c.peak_force_n);
    if (c.kind == "press") {  // (fmax: the first press's where none came before, NaN)
      out->contact_hold_end_force_max_n =
          std::fmax(out->contact_hold_end_force_max_n, c.hold_end_force_n);
    }
    const double limit = c.kind == "impact" ? c.transient_limit_n : c.quasi_static_limit_n;
    out->contact_limit_ratio_max = std::max(out->contact_limit_ratio_max, c.peak_force_n / limit);
  }
}

void BoardFigures(const Trace& tr, double top_z, double k, RunFigures* out) {
  int touching = 0, lift_offs = 0;
  bool down = false, touched = false;
  double force = 0.0;
  for (int i = 0; i < tr.size; ++i) {
    const double depth = top_z - tr.p_true(i, 2);
    const bool now = depth >= 0.0;
    if (now) {
      ++touching;
      force += k * depth;
    }
    if (down && !now) ++lift_offs;
    touched = touched || now;
    down = now;
  }
  out->board_contact_fraction = tr.size ? static_cast<double>(touching) / tr.size : 0.0;
  out->board_lift_offs = touched ? lift_offs : 0;
  out->board_normal_force_mean_n = touching ? force / touching : std::nan("");  // (never touched)
}

void NoBoardFigures(RunFigures* out) {
  out->board_contact_fraction = out->board_lift_offs = out->board_normal_force_mean_n =
      std::nan("");
}

namespace {

std::vector<double> Values(const Eigen::VectorXd& v) {
  return std::vector<double>(v.data(), v.data() + v.size());
}

}  // namespace

std::vector<PushRecord> PushFigures(const Trace& trace, const Trace* reference,
                                    const std::vector<PushSpec>& pushes,
                                    const std::vector<Eigen::MatrixXd>& projectors,
                                    const Eigen::VectorXd& Cd, RunFigures* out) {
  std::vector<PushRecord> list;
  const int N = trace.size;
  const int n = static_cast<int>(trace.q.cols());
  const double dt = N > 1 ? trace.t(1) - trace.t(0) : 0.0;
  auto index_at = [&](double time) {
    return std::clamp(static_cast<int>(std::lround((time - trace.t(0)) / dt)), 0, N - 1);
  };
  // (NaN: no push gave the figure; written as null)
  double worst_observer = NAN, worst_ratio = NAN;
  double largest_peak = NAN, largest_settled = NAN;
  double hat_min = 0.0, hat_max = 0.0, delay_sum = 0.0;
  int delays = 0, responses = 0, peak_with = 0, settled_with = 0;
  for (size_t p = 0; p < pushes.size(); ++p) {
    const PushSpec& spec = pushes[p];
    // a push the run ended (or stopped) before is not one of its pushes: it never acted
    if (N == 0 || spec.start_s >= trace.t(N - 1)) continue;
    const int k0 = index_at(spec.start_s);
    const int k1 = index_at(spec.start_s + spec.duration_s);
    // its settling runs until the next push that starts once it has ended (the pushes are in
    // time order): one that starts with it or while it acts is measured together with it
    double next_start = trace.t(N - 1);
    for (size_t q = p + 1; q < pushes.size(); ++q) {
      if (pushes[q].start_s >= spec.start_s + spec.duration_s) {
        next_start = pushes[q].start_s;
        break;
      }
    }
    const int k2 = std::max(k1, index_at(next_start) - 1);

    // peak torques (signed, largest magnitude per joint) and the observer's error in the push
    Eigen::VectorXd peak_true = Eigen::VectorXd::Zero(n), peak_hat = Eigen::VectorXd::Zero(n);
    Eigen::VectorXd integral = Eigen::VectorXd::Zero(n);
    double err2 = 0.0, peak_norm = 0.0;
    for (int k = k0; k <= k1; ++k) {
      for (int i = 0; i < n; ++i) {
        if (std::abs(trace.tau_ext_true(k, i)) > std::abs(peak_true(i)))
          peak_true(i) = trace.tau_ext_true(k, i);
        if (std::abs(trace.tau_ext_hat(k, i)) > std::abs(peak_hat(i)))
          peak_hat(i) = trace.tau_ext_hat(k, i);
      }
      err2 += (trace.tau_ext_hat.row(k) - trace.tau_ext_true.row(k)).squaredNorm();
      peak_norm = std::max(peak_norm, trace.tau_ext_true.row(k).norm());
    }
    for (int k = k0; k <= std::min(k2, N - 1); ++k)
      integral += dt * trace.tau_ext_true.row(k).transpose();
    const double rms = std::sqrt(err2 / std::max(1, k1 - k0 + 1));
    const double push_min = trace.tau_ext_hat.middleRows(k0, k1 - k0 + 1).minCoeff();
    const double push_max = trace.tau_ext_hat.middleRows(k0, k1 - k0 + 1).maxCoeff();
    hat_min = list.empty() ? push_min : std::min(hat_min, push_min);
    hat_max = list.empty() ? push_max : std::max(hat_max, push_max);

    PushRecord r;
    // a push still acting when the run ended (or stopped) has no settled figures: what follows
    // it was not seen
    r.ended = spec.start_s + spec.duration_s <= trace.t(N - 1) + 0.5 * dt;
    r.start_s = spec.start_s;
    r.duration_s = spec.duration_s;
    r.body = spec.body;
    r.peak_force_n = spec.force_n.norm();
    r.peak_tau_ext_true_nm = Values(peak_true);
    r.peak_tau_ext_hat_nm = Values(peak_hat);
    r.observer_rms_error_nm = rms;
    r.observer_rms_error_fraction = peak_norm > 0.0 ? rms / peak_norm : 0.0;
    r.tau_ext_hat_min_nm = push_min;
    r.tau_ext_hat_max_nm = push_max;
    worst_observer = std::fmax(worst_observer, r.observer_rms_error_fraction);

    // displacement against the push-free reference run
    if (reference != nullptr && reference->size == N && r.ended) {
      auto offset = [&](int k) -> Eigen::VectorXd {
        return (trace.q_true.row(k) - reference->q_true.row(k)).transpose();
      };
      const Eigen::VectorXd base = offset(k0);
      double peak = 0.0;
      for (int k = k0; k <= k2; ++k) peak = std::max(peak, (offset(k) - base).norm());
      const Eigen::VectorXd settled_offset = offset(k2) - base;
      const double settled = settled_offset.norm();
      r.displacement = PushRecord::Displacement{peak, settled, trace.t(k2) - trace.t(k1),
                                                Values(settled_offset)};
      // the most loaded joint: does it go with its torque, and stay there?
      int j = 0;
      peak_true.cwiseAbs().maxCoeff(&j);
      PushRecord::Response response;
      response.loaded_joint = j + 1;
      for (int k = k0; k <= k2; ++k) {
        const Eigen::VectorXd d = offset(k) - base;
        if (std::abs(d(j)) > std::abs(response.peak_rad)) response.peak_rad = d(j);
        if (response.delay_s < 0.0 && d.cwiseAbs().maxCoeff() > 1e-3)
          response.delay_s = trace.t(k) - spec.start_s;
      }
      response.settled_rad = settled_offset(j);
      if (peak_true(j) != 0.0) {
        ++responses;
        peak_with += (response.peak_rad > 0.0) == (peak_true(j) > 0.0);
        settled_with += (response.settled_rad > 0.0) == (peak_true(j) > 0.0);
      }
      if (response.delay_s >= 0.0) {
        delay_sum += response.delay_s;
        ++delays;
      }
      r.response = response;
      largest_peak = std::fmax(largest_peak, peak);
      largest_settled = std::fmax(largest_settled, settled);
      if (Cd.size() == n) {
        const double commanded = (trace.law_motion.row(k2) - trace.law_motion.row(k0)).norm();
        r.commanded = PushRecord::Commanded{commanded, commanded > 0.0 ? settled / commanded : 0.0};
      }
      if (Cd.size() == n && p < projectors.size()) {
        const Eigen::VectorXd predicted_offset = projectors[p] * integral.cwiseQuotient(Cd);
        const double predicted = predicted_offset.norm();
        const double ratio = predicted > 0.0 ? settled / predicted : 0.0;
        r.plastic = PushRecord::Plastic{Values(predicted_offset), predicted, ratio,
                                        settled > 0.0 ? peak / settled : 0.0};
        worst_ratio = std::fmax(worst_ratio, ratio);
      }
    }
    list.push_back(r);
  }
  out->max_observer_rms_error_fraction = worst_observer;
  out->max_peak_displacement_rad = largest_peak;
  out->max_settled_displacement_rad = largest_settled;
  out->max_plastic_ratio = worst_ratio;
  out->push_tau_ext_hat_min_nm = list.empty() ? NAN : hat_min;
  out->push_tau_ext_hat_max_nm = list.empty() ? NAN : hat_max;
  // (of the pushes that moved a joint 1 mrad off the push-free run; none: null, not 0)
  out->response_delay_mean_s = delays ? delay_sum / delays : NAN;
  out->displacement_with_torque_fraction = responses ? double(peak_with) / responses : NAN;
  out->settled_with_torque_fraction = responses ? double(settled_with) / responses : NAN;
  return list;
}

double Spread::Get(const std::string& statistic) const {
  return statistic == "max" ? max : statistic == "min" ? min : mean;
}

Spread SpreadOf(const std::vector<const RunSummary*>& runs, const std::string& key) {
  double sum = 0.0, lo = INFINITY, hi = -INFINITY;
  int count = 0;
  for (const RunSummary* r : runs) {
    const std::optional<double> v = r->Number(key);
    if (!v) continue;
    sum += *v, lo = std::min(lo, *v), hi = std::max(hi, *v), ++count;
  }
  if (count == 0) return {};
  return {count, sum / count, lo, hi};
}

}  // namespace sim
