// Both laws against the closed-form solutions of their second-order equations, for a step and for
// a short pulse of torque, with the paper's coefficients and with a second set; run as the
// controller runs them (a 2 ms period). A law whose Md, Cd or Kd is off by a factor, or whose
// damping term is Voigt's in the Maxwell law (or the reverse), misses these by far more than 2 %.
//
//   Voigt (15):   Md x'' + Cd x' + Kd x = tau,
//       natural frequency w = sqrt(Kd / Md), damping ratio zeta = Cd / (2 sqrt(Md Kd));
//   Maxwell (21): Md x'' + (Kd / Cd) Md x' + Kd x = tau + (Kd / Cd) int tau dt,
//       the same w, zeta = sqrt(Md Kd) / (2 Cd); after a pulse x settles at (1 / Cd) int tau dt.
#include <gtest/gtest.h>

#include <cmath>
#include <complex>
#include <functional>
#include <vector>

#include "controller/viscoelastic_laws.h"

namespace controller {
namespace law_closed_form_test {

using Complex = std::complex<double>;
constexpr double kDt = 0.002;

struct Coefficients {
  double Md, Cd, Kd;
};

// the roots s1, s2 of s^2 + 2 zeta w s + w^2 (complex for zeta < 1)
struct Roots {
  Complex s1, s2;
};
Roots RootsOf(double zeta, double w) {
  const Complex d = std::sqrt(Complex(zeta * zeta - 1.0, 0.0));
  return {w * (-zeta + d), w * (-zeta - d)};
}

double DampingRatio(ViscoelasticModel model, const Coefficients& c) {
  return model == ViscoelasticModel::kVoigt ? c.Cd / (2.0 * std::sqrt(c.Md * c.Kd))
                                            : std::sqrt(c.Md * c.Kd) / (2.0 * c.Cd);
}

// Closed form of x(t) for x(0) = x'(0) = 0 and a torque step tau0 at t = 0.
//   Voigt: x = tau0 / Kd (1 + (s2 e^{s1 t} - s1 e^{s2 t}) / (s1 - s2)).
//   Maxwell: the drive tau0 (1 + (Kd / Cd) t) gives the particular solution a t + b with
//   a = tau0 / Cd, b = tau0 / Kd - Md tau0 / Cd^2, plus the homogeneous part that makes
//   x(0) = x'(0) = 0: A e^{s1 t} + B e^{s2 t}, A + B = -b, s1 A + s2 B = -a.
double Step(ViscoelasticModel model, const Coefficients& c, double tau0, double t) {
  const double w = std::sqrt(c.Kd / c.Md);
  const Roots r = RootsOf(DampingRatio(model, c), w);
  if (model == ViscoelasticModel::kVoigt) {
    const Complex h = (r.s2 * std::exp(r.s1 * t) - r.s1 * std::exp(r.s2 * t)) / (r.s1 - r.s2);
    return tau0 / c.Kd * (1.0 + h.real());
  }
  const double a = tau0 / c.Cd, b = tau0 / c.Kd - c.Md * tau0 / (c.Cd * c.Cd);
  const Complex A = (-a + r.s2 * b) / (r.s1 - r.s2);
  const Complex B = -b - A;
  return a * t + b + (A * std::exp(r.s1 * t) + B * std::exp(r.s2 * t)).real();
}

// The response to a rectangular pulse of tau0 over [0, width): step(t) - step(t - width), the
// equations being linear and time-invariant (for Maxwell the integral of the pulse too).
double Pulse(ViscoelasticModel model, const Coefficients& c, double tau0, double width, double t) {
  return Step(model, c, tau0, t) - (t > width ? Step(model, c, tau0, t - width) : 0.0);
}

// The law as the controller runs it: a held sample of torque every period.
std::vector<double> RunLaw(ViscoelasticModel model, const Coefficients& c,
                           const std::function<double(double)>& tau, double end) {
  ViscoelasticLaw law(model, ViscoelasticParams::Uniform(1, c.Md, c.Cd, c.Kd));
  std::vector<double> x;
  Eigen::VectorXd u(1);
  for (int k = 0; k * kDt < end; ++k) {
    u(0) = tau(k * kDt);
    law.Update(kDt, u);
    x.push_back(law.displacement()(0));  // x at the end of period k: t = (k + 1) dt
  }
  return x;
}

struct Peak {
  double time = 0.0, value = 0.0;
};
Peak PeakOf(const std::function<double(double)>& x, double end) {
  Peak p;
  for (double t = 0.0; t < end; t += 1e-4) {
    if (std::abs(x(t)) > std::abs(p.value)) p = {t, x(t)};
  }
  return p;
}

// the law's response against the closed form: the largest difference within 2 % of the peak,
// and the peak's time and value
void ExpectClosedForm(ViscoelasticModel model, const Coefficients& c, double width, double end) {
  const double tau0 = 20.0;
  const auto closed = [&](double t) {
    return width > 0.0 ? Pulse(model, c, tau0, width, t) : Step(model, c, tau0, t);
  };
  const std::vector<double> x = RunLaw(
      model, c, [&](double t) { return width > 0.0 && t >= width ? 0.0 : tau0; }, end);
  const Peak truth = PeakOf(closed, end);
  Peak simulated;
  double worst = 0.0;
  for (size_t k = 0; k < x.size(); ++k) {
    const double t = (k + 1) * kDt;
    worst = std::max(worst, std::abs(x[k] - closed(t)));
    if (std::abs(x[k]) > std::abs(simulated.value)) simulated = {t, x[k]};
  }
  const std::string what = std::string(model == ViscoelasticModel::kVoigt ? "Voigt" : "Maxwell") +
                           " Md " + std::to_string(c.Md) + " Cd " + std::to_string(c.Cd) + " Kd " +
                           std::to_string(c.Kd) + (width > 0.0 ? " pulse" : " step");
  ASSERT_GT(std::abs(truth.value), 1e-3) << what;
  EXPECT_LT(worst, 0.02 * std::abs(truth.value)) << what;
  EXPECT_NEAR(simulated.value, truth.value, 0.02 * std::abs(truth.value)) << what;
  if (std::abs(truth.value) >
      1.05 * std::abs(closed(end))) {  // a real peak, not a creep to the end
    EXPECT_NEAR(simulated.time, truth.time, 0.02 * truth.time + kDt) << what;
  }
}

// the paper's coefficients (Table 2) and a second set: Voigt underdamped, Maxwell better damped
const Coefficients kPaper{2.0, 60.0, 100.0};
const Coefficients kSecond{2.0, 16.0, 200.0};
const Coefficients kRinging{1.0, 8.0, 400.0};  // Voigt zeta 0.2 at 20 rad/s

TEST(VoigtClosedForm, StepAndPulseMatchTheSecondOrderSolution) {
  // the paper's Voigt is overdamped (zeta 2.12): it creeps to tau0 / Kd; the second set rings
  EXPECT_NEAR(DampingRatio(ViscoelasticModel::kVoigt, kPaper), 2.121, 1e-3);
  EXPECT_NEAR(DampingRatio(ViscoelasticModel::kVoigt, kSecond), 0.4, 1e-12);
  for (const Coefficients& c : {kPaper, kSecond}) {
    ExpectClosedForm(ViscoelasticModel::kVoigt, c, 0.0, 4.0);
    ExpectClosedForm(ViscoelasticModel::kVoigt, c, 0.1, 4.0);
  }
}

TEST(VoigtClosedForm, ALightlyDampedLawRingsWithItsPeriodAndDecay) {
  // zeta 0.2, w 20 rad/s: peaks 2 pi / wd apart, each decayed by exp(-zeta w 2 pi / wd)
  const double zeta = 0.2, w = 20.0, wd = w * std::sqrt(1.0 - zeta * zeta);
  const std::vector<double> x = RunLaw(
      ViscoelasticModel::kVoigt, kRinging, [](double) { return 20.0; }, 2.0);
  const double rest = 20.0 / kRinging.Kd;
  std::vector<std::pair<double, double>> peaks;  // time, overshoot above the rest
  for (size_t k = 1; k + 1 < x.size(); ++k) {
    if (x[k] > x[k - 1] && x[k] >= x[k + 1] && x[k] > rest)
      peaks.push_back({(k + 1) * kDt, x[k] - rest});
  }
  ASSERT_GE(peaks.size(), 3u);
  EXPECT_NEAR(peaks[0].first, M_PI / wd, 0.02 * M_PI / wd);
  EXPECT_NEAR(peaks[1].first - peaks[0].first, 2.0 * M_PI / wd, 0.02 * 2.0 * M_PI / wd);
  const double decay = std::exp(-zeta * w * 2.0 * M_PI / wd);
  EXPECT_NEAR(peaks[1].second / peaks[0].second, decay, 0.02 * decay);
  EXPECT_NEAR(peaks[0].second / rest, std::exp(-zeta * M_PI / std::sqrt(1.0 - zeta * zeta)), 0.02);
}

TEST(MaxwellClosedForm, StepAndPulseMatchTheSecondOrderSolution) {
  // the paper's Maxwell rings (zeta 0.118); the second set is damped better (zeta 0.625)
  EXPECT_NEAR(DampingRatio(ViscoelasticModel::kMaxwell, kPaper), 0.1179, 1e-4);
  EXPECT_NEAR(DampingRatio(ViscoelasticModel::kMaxwell, kSecond), 0.625, 1e-12);
  for (const Coefficients& c : {kPaper, kSecond}) {
    ExpectClosedForm(ViscoelasticModel::kMaxwell, c, 0.0, 3.0);
    ExpectClosedForm(ViscoelasticModel::kMaxwell, c, 0.1, 6.0);
  }
}

TEST(MaxwellClosedForm, APulseLeavesTheOffsetItsIntegralOverCdPredicts) {
  for (const Coefficients& c : {kPaper, kSecond}) {
    const std::vector<double> x = RunLaw(
        ViscoelasticModel::kMaxwell, c, [](double t) { return t < 0.1 ? 20.0 : 0.0; }, 12.0);
    EXPECT_NEAR(x.back(), 20.0 * 0.1 / c.Cd, 0.01 * 2.0 / c.Cd) << "Cd " << c.Cd;
  }
}

// (30), (32): Maxwell integrates the external torque only; the joint-limit spring's share is
// elastic. A spring held for 10 s beside a pulse leaves J / Cd + tau_s / Kd, and J / Cd once the
// spring lets go: the spring winds nothing up.
TEST(MaxwellClosedForm, TheJointLimitSpringsShareIsElasticAndWindsNothingUp) {
  for (const Coefficients& c : {kPaper, kSecond}) {
    ViscoelasticLaw law(ViscoelasticModel::kMaxwell,
                        ViscoelasticParams::Uniform(1, c.Md, c.Cd, c.Kd));
    Eigen::VectorXd tau(1), spring(1);
    const double J = 20.0 * 0.1, tau_s = 5.0;
    for (int k = 0; k * kDt < 10.0; ++k) {
      tau(0) = k * kDt < 0.1 ? 20.0 : 0.0;
      spring(0) = tau_s;
      law.Update(kDt, tau, spring);
    }
    EXPECT_NEAR(law.displacement()(0), J / c.Cd + tau_s / c.Kd, 0.01 * (J / c.Cd + tau_s / c.Kd))
        << c.Cd;
    EXPECT_NEAR(law.torque_integral()(0), J, 1e-9) << "only tau_ext is integrated";
    spring(0) = 0.0;
    tau(0) = 0.0;
    for (int k = 0; k * kDt < 10.0; ++k) law.Update(kDt, tau, spring);
    EXPECT_NEAR(law.displacement()(0), J / c.Cd, 0.01 * J / c.Cd) << c.Cd;
  }
}

}  // namespace law_closed_form_test
}  // namespace controller
