// Every figure of a run on synthetic traces whose answers are known and not zero: a figure that
// is computed wrongly, or collapses, misses them from above or from below.
#include "sim/experiment/figures.h"

#include <gtest/gtest.h>

#include <cmath>

#include "controller/circle_trajectory.h"

namespace sim {
namespace figures_test {

constexpr int kN = 1000, kJoints = 7, kLevels = 2;
constexpr double kDt = 0.002;

Trace Synthetic() {
  Trace tr(kN, kJoints, kLevels);
  tr.size = kN;
  for (int k = 0; k < kN; ++k) tr.t(k) = k * kDt;
  tr.q_true.setZero();
  tr.tau_ext_true.setZero();
  tr.tau_ext_hat.setZero();
  tr.law_motion.setZero();
  tr.scale.setOnes();
  return tr;
}

TEST(Figures, TrackingErrorsOfAKnownTrace) {
  Trace tr = Synthetic();
  const controller::CircleParams params;  // r = 0.1 m, heading +x, counter-clockwise
  const controller::CircleTrajectory circle(params, Eigen::Vector3d(0.61, 0.0, 0.008));
  const Eigen::Vector3d c = circle.center();
  for (int k = 0; k < kN; ++k) {
    tr.error(k) = k % 2 ? 4e-6 : 3e-6;  // |p(q) - p_d|
    const double theta = 2.0 * M_PI * k / kN, radius = 0.1 + (k % 2 ? 2e-6 : -2e-6);
    tr.p_true.row(k) =
        (c + radius * Eigen::Vector3d(std::cos(theta), std::sin(theta), 0.0)).transpose();
  }
  tr.scale(400, 0) = 0.7;  // the main task scaled once
  tr.scale(500, 1) = 0.2;  // a lower level does not count
  RunFigures f;
  TrackingFigures(tr, circle, &f);
  EXPECT_NEAR(f.circle_error_rms_m, std::sqrt((9e-12 + 16e-12) / 2.0), 1e-12);
  EXPECT_NEAR(f.circle_error_mean_m, 3.5e-6, 1e-12);
  EXPECT_DOUBLE_EQ(f.circle_error_max_m, 4e-6);
  EXPECT_NEAR(f.radial_error_rms_m, 2e-6, 1e-10);
  EXPECT_NEAR(f.radial_error_max_m, 2e-6, 1e-10);
  EXPECT_DOUBLE_EQ(f.main_task_min_scale, 0.7);
}

TEST(Figures, TheObserversErrorOverTheRun) {
  Trace tr = Synthetic();
  Eigen::VectorXd d = Eigen::VectorXd::Zero(kJoints);
  d(1) = 0.3, d(4) = -0.4;  // |d| = 0.5
  for (int k = 0; k < kN; ++k) {
    tr.tau_ext_true.row(k).setConstant(std::sin(0.01 * k));
    tr.tau_ext_hat.row(k) = tr.tau_ext_true.row(k) + d.transpose();
  }
  RunFigures f;
  ObserverFigures(tr, &f);
  EXPECT_NEAR(f.observer_rms_error_run_nm, 0.5, 1e-12);
}

// one push of 10 N m on joint 1 over [0.5, 0.9] s that the observer reads as 9 N m; the arm is
// displaced 0.2 rad at most against the push-free run and keeps 0.05 rad; the law commanded 0.04
TEST(Figures, APushsFiguresOfAKnownTrace) {
  Trace tr = Synthetic(), reference = Synthetic();
  PushSpec push;
  push.start_s = 0.5;
  push.duration_s = 0.4;
  push.body = "iiwa_link_4";
  push.force_n = Eigen::Vector3d(0.0, 60.0, 80.0);  // 100 N
  const int k0 = 250, k1 = 450, k2 = kN - 2;  // start, end, the last sample before the run ends
  for (int k = k0; k <= k1; ++k) {
    tr.tau_ext_true(k, 0) = 10.0;
    tr.tau_ext_hat(k, 0) = 9.0;
  }
  for (int k = k0; k < kN; ++k) {
    const double u = static_cast<double>(k - k0) / (k1 - k0);
    tr.q_true(k, 0) =
        k <= k1 ? 0.2 * std::sin(0.5 * M_PI * u) : 0.05 + 0.15 * std::exp(-(k - k1) * kDt / 0.1);
    tr.law_motion(k, 0) = k <= k1 ? 0.04 * u : 0.04;
  }
  tr.q_true(k2, 0) = 0.05;
  const Eigen::VectorXd Cd = Eigen::VectorXd::Constant(kJoints, 60.0);
  RunFigures f;
  const std::vector<PushRecord> pushes =
      PushFigures(tr, &reference, {push}, {Eigen::MatrixXd::Identity(kJoints, kJoints)}, Cd, &f);
  ASSERT_EQ(pushes.size(), 1u);
  const PushRecord& p = pushes[0];
  EXPECT_DOUBLE_EQ(p.peak_force_n, 100.0);
  EXPECT_DOUBLE_EQ(p.peak_tau_ext_true_nm[0], 10.0);
  EXPECT_DOUBLE_EQ(p.peak_tau_ext_hat_nm[0], 9.0);
  EXPECT_DOUBLE_EQ(p.peak_tau_ext_true_nm[1], 0.0);
  EXPECT_NEAR(p.observer_rms_error_nm, 1.0, 1e-12);  // 1 N m on every sample of the push
  EXPECT_NEAR(p.observer_rms_error_fraction, 0.1, 1e-12);
  ASSERT_TRUE(p.displacement && p.commanded && p.plastic);
  EXPECT_NEAR(p.displacement->peak_rad, 0.2, 1e-12);
  EXPECT_NEAR(p.displacement->settled_rad, 0.05, 1e-12);
  EXPECT_NEAR(p.displacement->settle_time_s, (k2 - k1) * kDt, 1e-12);
  EXPECT_NEAR(p.commanded->offset_rad, 0.04, 1e-12);
  EXPECT_NEAR(p.commanded->ratio, 0.05 / 0.04, 1e-12);
  // the law's prediction: (1 / Cd) int tau dt, through the projector (here the identity)
  const double predicted = 10.0 * (k1 - k0 + 1) * kDt / 60.0;
  EXPECT_NEAR(p.plastic->predicted_offset_rad, predicted, 1e-12);
  EXPECT_NEAR(p.plastic->predicted_offset_vector_rad[0], predicted, 1e-12);
  EXPECT_NEAR(p.plastic->plastic_ratio, 0.05 / predicted, 1e-9);
  EXPECT_NEAR(p.plastic->ringing_ratio, 0.2 / 0.05, 1e-9);
  // the run's figures are the worst push's
  EXPECT_NEAR(f.max_observer_rms_error_fraction, 0.1, 1e-12);
  EXPECT_NEAR(f.max_peak_displacement_rad, 0.2, 1e-12);
  EXPECT_NEAR(f.max_settled_displacement_rad, 0.05, 1e-12);
  EXPECT_NEAR(f.max_plastic_ratio, 0.05 / predicted, 1e-9);
  // the estimate's range in the push (the other joints read 0), the response
  EXPECT_DOUBLE_EQ(p.tau_ext_hat_min_nm, 0.0);
  EXPECT_DOUBLE_EQ(p.tau_ext_hat_max_nm, 9.0);
  EXPECT_DOUBLE_EQ(f.push_tau_ext_hat_max_nm, 9.0);
  ASSERT_TRUE(p.response);
  EXPECT_EQ(p.response->loaded_joint, 1);
  EXPECT_NEAR(p.response->peak_rad, 0.2, 1e-12);
  EXPECT_NEAR(p.response->settled_rad, 0.05, 1e-12);
  // 0.2 sin(pi u / 2) passes 1 mrad on the first sample after the start
  EXPECT_NEAR(p.response->delay_s, kDt, 1e-12);
  EXPECT_NEAR(f.response_delay_mean_s, kDt, 1e-12);
  EXPECT_DOUBLE_EQ(f.displacement_with_torque_fraction, 1.0);
  EXPECT_DOUBLE_EQ(f.settled_with_torque_fraction, 1.0);
  // an arm that moves against the push, and comes back past its start
  Trace against = tr;
  against.q_true.col(0) *= -1.0;
  against.q_true(k2, 0) = 0.01;
  RunFigures a;
  PushFigures(against, &reference, {push}, {}, Eigen::VectorXd(), &a);
  EXPECT_DOUBLE_EQ(a.displacement_with_torque_fraction, 0.0);
  EXPECT_DOUBLE_EQ(a.settled_with_torque_fraction, 1.0);
  EXPECT_NEAR(a.response_delay_mean_s, kDt, 1e-12);

  // a projector that blocks joint 1 predicts nothing there
  Eigen::MatrixXd P = Eigen::MatrixXd::Identity(kJoints, kJoints);
  P(0, 0) = 0.0;
  RunFigures g;
  EXPECT_NEAR(PushFigures(tr, &reference, {push}, {P}, Cd, &g)[0].plastic->predicted_offset_rad,
              0.0, 1e-15);
  // without the push-free run there is no displacement, without a law no prediction
  RunFigures h;
  const PushRecord alone = PushFigures(tr, nullptr, {push}, {}, Eigen::VectorXd(), &h)[0];
  EXPECT_FALSE(alone.displacement || alone.commanded || alone.plastic);
  EXPECT_NEAR(alone.observer_rms_error_fraction, 0.1, 1e-12);
}

// Pushes that overlap in time, in time order: two that start together (A, B) and one that starts
// while A acts (C), then a last one (E). A push settles until the next push that starts after
// it has ended, so A, which C overlaps, settles until E, as C does, and B until C.
TEST(Figures, OverlappingPushesSettleUntilTheNextPushAfterTheirEnd) {
  Trace tr = Synthetic(), reference = Synthetic();
  auto push = [](double start, double duration, const char* body) {
    PushSpec p;
    p.start_s = start;
    p.duration_s = duration;
    p.body = body;
    p.force_n = Eigen::Vector3d(0.0, 50.0, 0.0);
    return p;
  };
  const std::vector<PushSpec> pushes = {
      push(0.5, 0.4, "iiwa_link_4"), push(0.5, 0.2, "iiwa_link_3"), push(0.8, 0.4, "iiwa_link_4"),
      push(1.5, 0.2, "iiwa_link_4")};
  for (int k = 250; k < kN; ++k) {
    tr.tau_ext_true(k, 0) = k < 600 ? 5.0 : 0.0;
    tr.q_true(k, 0) = 1e-4 * (k - 249);  // (a different displacement at every sample)
  }
  RunFigures f;
  const std::vector<PushRecord> records = PushFigures(tr, &reference, pushes, {}, {}, &f);
  ASSERT_EQ(records.size(), 4u);
  for (const PushRecord& r : records) ASSERT_TRUE(r.displacement) << r.start_s;
  // A: from its end (0.9 s, k = 450) to the sample before E's start (k = 749)
  EXPECT_NEAR(records[0].displacement->settle_time_s, (749 - 450) * kDt, 1e-12);
  EXPECT_NEAR(records[0].displacement->settled_rad, 1e-4 * (749 - 250), 1e-12);
  // B: from its end (0.7 s, k = 350) to the sample before C's start (k = 399)
  EXPECT_NEAR(records[1].displacement->settle_time_s, (399 - 350) * kDt, 1e-12);
  EXPECT_NEAR(records[1].displacement->settled_rad, 1e-4 * (399 - 250), 1e-12);
  // C: from its end (1.2 s, k = 600) to the same sample as A
  EXPECT_NEAR(records[2].displacement->settle_time_s, (749 - 600) * kDt, 1e-12);
  EXPECT_NEAR(records[2].displacement->settled_rad, 1e-4 * (749 - 400), 1e-12);
  // E, the last: until the run's last sample but one
  EXPECT_NEAR(records[3].displacement->settle_time_s, (kN - 2 - 850) * kDt, 1e-12);
}

TEST(Figures, TheSpreadOfAFigureOverRuns) {
  RunSummary a, b, c, crashed;
  a.figures.circle_error_rms_m = 1.0, b.figures.circle_error_rms_m = 2.0,
  c.figures.circle_error_rms_m = 6.0;
  crashed.complete = false;  // a run that died has no figures: it does not count
  const Spread s = SpreadOf({&a, &b, &c, &crashed}, "circle_error_rms_m");
  EXPECT_EQ(s.count, 3);
  EXPECT_DOUBLE_EQ(s.mean, 3.0);
  EXPECT_DOUBLE_EQ(s.min, 1.0);
  EXPECT_DOUBLE_EQ(s.max, 6.0);
  EXPECT_DOUBLE_EQ(s.Get("max"), 6.0);
  EXPECT_EQ(SpreadOf({&a}, "no_such_figure").count, 0);
}

}  // namespace figures_test
}  // namespace sim
