#include "sim/statistics.h"

#include <algorithm>
#include <array>
#include <charconv>
#include <cmath>
#include <limits>

#include "sim/results.h"

namespace sim {

Trace::Trace(int samples, int n, int levels)
    : t(samples),
      q(samples, n),
      qd(samples, n),
      q_cmd(samples, n),
      qd_cmd(samples, n),
      tau(samples, n),
      tau_ext_true(samples, n),
      tau_ext_hat(samples, n),
      q_true(samples, n),
      p_desired(samples, 3),
      p_tip(samples, 3),
      p_true(samples, 3),
      push_force(samples, 3),
      scale(samples, levels),
      sigma_min(samples, levels),
      error(samples),
      law_motion(samples, n) {}

namespace {

// the shortest text of v as a float, at p (at most 15 characters)
char* PutFloat(char* p, double value) {
  const float v = static_cast<float>(value);
  if (!std::isfinite(v)) {
    const char* text = std::isnan(v) ? "nan" : (v > 0 ? "inf" : "-inf");
    while (*text) *p++ = *text++;
    return p;
  }
  return std::to_chars(p, p + 16, v).ptr;
}

}  // namespace

void Trace::WriteCsv(std::ostream& stream, const Trace* reference) const {
  const bool with_reference = reference != nullptr && reference->size == size;
  const int n = static_cast<int>(q.cols());
  const int levels = static_cast<int>(scale.cols());

  // header
  std::string header = "t";
  auto names = [&](const char* prefix, int count) {
    for (int i = 1; i <= count; ++i) {
      header += ',';
      header += prefix;
      header += std::to_string(i);
    }
  };
  names("q", n);
  names("qd", n);
  names("q_cmd", n);
  names("qd_cmd", n);
  names("tau", n);
  names("tau_ext_true", n);
  names("tau_ext_hat", n);
  names("q_true", n);
  header += ",p_desired_x,p_desired_y,p_desired_z,p_tip_x,p_tip_y,p_tip_z,p_true_x,p_true_y,p_true_z";
  header += ",push_force_x,push_force_y,push_force_z,error";
  names("scale", levels);
  names("sigma_min", levels);
  if (with_reference) names("q_ref", n);
  header += '\n';
  stream.write(header.data(), static_cast<std::streamsize>(header.size()));

  // rows, formatted into one reused buffer that is flushed to the stream as it fills
  const std::array<const Eigen::MatrixXd*, 12> blocks{&q, &qd, &q_cmd, &qd_cmd, &tau, &tau_ext_true,
                                                      &tau_ext_hat, &q_true, &p_desired, &p_tip,
                                                      &p_true, &push_force};
  const size_t row_bound = 16 * (2 + 9 * static_cast<size_t>(n) + 12 + 2 * static_cast<size_t>(levels));
  std::vector<char> buffer(std::max<size_t>(size_t{1} << 20, 4 * row_bound));
  char* const begin = buffer.data();
  char* const flush_at = begin + buffer.size() - row_bound;
  char* p = begin;
  auto put_row = [&p](const Eigen::MatrixXd& m, int k) {
    for (Eigen::Index j = 0; j < m.cols(); ++j) {
      *p++ = ',';
      p = PutFloat(p, m(k, j));
    }
  };
  for (int k = 0; k < size; ++k) {
    p = PutFloat(p, t(k));
    for (const Eigen::MatrixXd* m : blocks) put_row(*m, k);
    *p++ = ',';
    p = PutFloat(p, error(k));
    put_row(scale, k);
    put_row(sigma_min, k);
    if (with_reference) put_row(reference->q_true, k);
    *p++ = '\n';
    if (p >= flush_at) {
      stream.write(begin, p - begin);
      p = begin;
    }
  }
  stream.write(begin, p - begin);
}

nlohmann::json CircleFigures(const Trace& trace, const CircleGeometry& circle) {
  nlohmann::json j;
  const int N = trace.size;
  double sum = 0.0, sum2 = 0.0, max = 0.0, radial2 = 0.0, radial_max = 0.0;
  for (int k = 0; k < N; ++k) {
    const double e = trace.error(k);
    sum += e;
    sum2 += e * e;
    max = std::max(max, e);
    const Eigen::Vector2d d(trace.p_true(k, 0) - circle.center.x(),
                            trace.p_true(k, 1) - circle.center.y());
    const double radial = d.norm() - circle.radius;
    radial2 += radial * radial;
    radial_max = std::max(radial_max, std::abs(radial));
  }
  j["circle_error_rms_m"] = N ? std::sqrt(sum2 / N) : 0.0;
  j["circle_error_mean_m"] = N ? sum / N : 0.0;
  j["circle_error_max_m"] = max;
  j["radial_error_rms_m"] = N ? std::sqrt(radial2 / N) : 0.0;
  j["radial_error_max_m"] = radial_max;
  double scale_min = 1.0;
  for (int k = 0; k < N; ++k) scale_min = std::min(scale_min, trace.scale(k, 0));
  j["main_task_min_scale"] = scale_min;
  return j;
}

nlohmann::json PushFigures(const Trace& trace, const Trace* reference,
                           const std::vector<Push>& pushes,
                           const std::vector<Eigen::MatrixXd>& projectors,
                           const Eigen::VectorXd& Cd) {
  nlohmann::json list = nlohmann::json::array();
  const int N = trace.size;
  const int n = static_cast<int>(trace.q.cols());
  const double dt = N > 1 ? trace.t(1) - trace.t(0) : 0.0;
  auto index_at = [&](double time) {
    return std::clamp(static_cast<int>(std::lround((time - trace.t(0)) / dt)), 0, N - 1);
  };
  double worst_observer = 0.0, worst_ratio_voigt = 0.0;
  double largest_peak = 0.0, largest_settled = 0.0;
  for (size_t p = 0; p < pushes.size(); ++p) {
    const PushSpec& spec = pushes[p].spec;
    const int k0 = index_at(spec.start_s);
    const int k1 = index_at(spec.start_s + spec.duration_s);
    const double next_start = p + 1 < pushes.size() ? pushes[p + 1].spec.start_s : trace.t(N - 1);
    const int k2 = std::max(k1, index_at(next_start) - 1);

    // peak torques (signed, largest magnitude per joint) and the observer's error in the push
    Eigen::VectorXd peak_true = Eigen::VectorXd::Zero(n), peak_hat = Eigen::VectorXd::Zero(n);
    Eigen::VectorXd integral = Eigen::VectorXd::Zero(n);
    double err2 = 0.0, peak_norm = 0.0;
    for (int k = k0; k <= k1; ++k) {
      for (int i = 0; i < n; ++i) {
        if (std::abs(trace.tau_ext_true(k, i)) > std::abs(peak_true(i))) peak_true(i) = trace.tau_ext_true(k, i);
        if (std::abs(trace.tau_ext_hat(k, i)) > std::abs(peak_hat(i))) peak_hat(i) = trace.tau_ext_hat(k, i);
      }
      err2 += (trace.tau_ext_hat.row(k) - trace.tau_ext_true.row(k)).squaredNorm();
      peak_norm = std::max(peak_norm, trace.tau_ext_true.row(k).norm());
    }
    for (int k = k0; k <= std::min(k2, N - 1); ++k) integral += dt * trace.tau_ext_true.row(k).transpose();
    const double rms = std::sqrt(err2 / std::max(1, k1 - k0 + 1));

    nlohmann::json j;
    j["start_s"] = spec.start_s;
    j["duration_s"] = spec.duration_s;
    j["body"] = spec.body;
    j["peak_force_n"] = spec.force_n.norm();
    j["peak_tau_ext_true_nm"] = std::vector<double>(peak_true.data(), peak_true.data() + n);
    j["peak_tau_ext_hat_nm"] = std::vector<double>(peak_hat.data(), peak_hat.data() + n);
    j["observer_rms_error_nm"] = rms;
    j["observer_rms_error_fraction"] = peak_norm > 0.0 ? rms / peak_norm : 0.0;
    worst_observer = std::max(worst_observer, peak_norm > 0.0 ? rms / peak_norm : 0.0);

    // displacement against the push-free reference run
    if (reference != nullptr && reference->size == N) {
      auto offset = [&](int k) -> Eigen::VectorXd {
        return (trace.q_true.row(k) - reference->q_true.row(k)).transpose();
      };
      const Eigen::VectorXd base = offset(k0);
      double peak = 0.0;
      for (int k = k0; k <= k2; ++k) peak = std::max(peak, (offset(k) - base).norm());
      const double settled = (offset(k2) - base).norm();
      j["peak_displacement_rad"] = peak;
      j["settled_displacement_rad"] = settled;
      const Eigen::VectorXd settled_offset = offset(k2) - base;
      j["settled_offset_rad"] = std::vector<double>(settled_offset.data(), settled_offset.data() + n);
      j["settle_time_s"] = trace.t(k2) - trace.t(k1);
      largest_peak = std::max(largest_peak, peak);
      largest_settled = std::max(largest_settled, settled);
      if (Cd.size() == n) {
        const double commanded = (trace.law_motion.row(k2) - trace.law_motion.row(k0)).norm();
        j["commanded_offset_rad"] = commanded;
        j["commanded_ratio"] = commanded > 0.0 ? settled / commanded : 0.0;
      }
      if (Cd.size() == n && p < projectors.size()) {
        const Eigen::VectorXd predicted_offset = projectors[p] * integral.cwiseQuotient(Cd);
        const double predicted = predicted_offset.norm();
        j["predicted_plastic_offset_vector_rad"] =
            std::vector<double>(predicted_offset.data(), predicted_offset.data() + n);
        j["predicted_plastic_offset_rad"] = predicted;
        j["plastic_ratio"] = predicted > 0.0 ? settled / predicted : 0.0;
        j["ringing_ratio"] = settled > 0.0 ? peak / settled : 0.0;
        worst_ratio_voigt = std::max(worst_ratio_voigt, predicted > 0.0 ? settled / predicted : 0.0);
      }
    }
    list.push_back(j);
  }
  nlohmann::json out;
  out["pushes"] = list;
  out["max_observer_rms_error_fraction"] = worst_observer;
  out["max_peak_displacement_rad"] = largest_peak;
  out["max_settled_displacement_rad"] = largest_settled;
  out["max_plastic_ratio"] = worst_ratio_voigt;
  return out;
}

}  // namespace sim
