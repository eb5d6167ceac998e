// Closed-loop regressions: the paper's six cases and their figures, each held within a factor of
// about two of what it measures (repetition 0), from above and, where a figure could collapse,
// from below: switching the main task's CLIK feedback off (case I 5.8e-5 m) or breaking a law
// moves a figure out of its band, and a figure that vanishes is as suspect as one that grows.
#include <gtest/gtest.h>

#include "sim/experiment/run.h"
#include "sim/experiment/scenario_reader.h"
#include "support/source_paths.h"

namespace sim {
namespace case_figures_test {

std::string Scenario(const std::string& name) {
  return std::string(testing_support::kSourceDir) + "/scenarios/" + name;
}

RunResult RunQuietly(const std::string& path, const std::vector<std::string>& overrides = {}) {
  RunOptions options;
  options.write = false;
  return RunScenario(LoadScenario(path, overrides), options);
}

// a figure within [measured / 2, 2 measured]
void ExpectNearMeasured(double value, double measured, const std::string& what) {
  EXPECT_GT(value, 0.5 * measured) << what << " (measured " << measured << ")";
  EXPECT_LT(value, 2.0 * measured) << what << " (measured " << measured << ")";
}

struct Measured {
  const char* file;
  double rms, max, radial;  // circle error RMS and largest, radial RMS (m)
  double observer;          // the observer's error: worst push fraction, or (no push) RMS N m
  double torque;            // largest servo torque / limit
};

// repetition 0 of each case, measured 2026-12-13
constexpr Measured kCases[] = {
    {"case_1.yaml", 2.81e-6, 8.5e-6, 1.98e-6, 0.0739, 0.221},
    {"case_2.yaml", 3.87e-5, 1.54e-4, 1.56e-5, 0.086, 0.372},
    {"case_3.yaml", 9.58e-6, 3.81e-5, 6.74e-6, 0.0394, 0.294},
    {"case_4.yaml", 1.6e-5, 9.57e-5, 8.56e-6, 0.0462, 0.302},
    {"case_5.yaml", 3.97e-5, 1.54e-4, 1.7e-5, 0.0432, 0.375},
    {"case_6.yaml", 4.01e-5, 1.6e-4, 1.65e-5, 0.0548, 0.371},
};

TEST(PaperCases, EachCasesFiguresStayWithinAFactorOfTwoOfWhatTheyMeasure) {
  for (const Measured& m : kCases) {
    const RunResult r = RunQuietly(Scenario(m.file));
    ASSERT_TRUE(r.ok()) << m.file << ": " << r.status;
    const RunFigures& f = r.summary.figures;
    const std::string file = m.file;
    ExpectNearMeasured(f.circle_error_rms_m, m.rms, file + " circle_error_rms_m");
    ExpectNearMeasured(f.circle_error_max_m, m.max, file + " circle_error_max_m");
    ExpectNearMeasured(f.radial_error_rms_m, m.radial, file + " radial_error_rms_m");
    ExpectNearMeasured(f.max_torque_ratio, m.torque, file + " max_torque_ratio");
    if (r.summary.pushes.empty()) {
      // no push: whatever the observer reads is model, sensor and discretization error
      ExpectNearMeasured(f.observer_rms_error_run_nm, m.observer,
                         file + " observer_rms_error_run_nm");
    } else {
      ExpectNearMeasured(f.max_observer_rms_error_fraction, m.observer,
                         file + " max_observer_rms_error_fraction");
    }
    // the limits: never above them, the main task never scaled, the acceleration limits kept
    EXPECT_LE(f.max_velocity_ratio, 0.95 + 1e-9) << file;
    EXPECT_LE(f.max_measured_velocity_ratio, 1.0) << file;
    EXPECT_GT(f.min_range_margin_rad, 0.1) << file;
    EXPECT_DOUBLE_EQ(f.main_task_min_scale, 1.0) << file;
    EXPECT_EQ(f.acceleration_overridden_periods, 0.0) << file;
    EXPECT_NEAR(r.summary.duration_s, 17.3, 1e-9) << file;
  }
}

TEST(PaperCases, PushesOfThePapersSizeAndAnObserverThatTracksThem) {
  for (const char* file : {"case_3.yaml", "case_4.yaml", "case_5.yaml", "case_6.yaml"}) {
    const RunResult r = RunQuietly(Scenario(file));
    ASSERT_TRUE(r.ok()) << file << ": " << r.status;
    ASSERT_GE(r.summary.pushes.size(), 5u) << file;
    for (const PushRecord& p : r.summary.pushes) {
      double peak = 0.0;
      for (double v : p.peak_tau_ext_true_nm) peak = std::max(peak, std::abs(v));
      EXPECT_GT(peak, 15.0) << file;  // the paper's tens of newton-metres
      EXPECT_LT(peak, 60.0) << file;
      // the observer's error in each push: a few per cent, not zero (it has a lag) and not more
      EXPECT_GT(p.observer_rms_error_fraction, 0.01) << file;
      EXPECT_LT(p.observer_rms_error_fraction, 0.10) << file;
      ASSERT_TRUE(p.displacement) << file;
      EXPECT_GT(p.displacement->peak_rad, 1e-3) << file;  // the law yielded to every push
    }
  }
}

TEST(PaperCases, WithoutTheMainTasksFeedbackCaseOneLeavesItsBand) {
  // the check above must notice a controller that stops correcting its drift
  const RunResult r = RunQuietly(Scenario("case_1.yaml"), {"tasks.0.gain_per_s=0"});
  ASSERT_TRUE(r.ok()) << r.status;
  EXPECT_GT(r.summary.figures.circle_error_rms_m, 2.0 * kCases[0].rms);
}

}  // namespace case_figures_test
}  // namespace sim
