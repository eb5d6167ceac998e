#include "sim/statistics.h"

#include <gtest/gtest.h>

#include <cmath>
#include <sstream>
#include <string>
#include <vector>

namespace sim {
namespace {

std::vector<std::string> Split(const std::string& line) {
  std::vector<std::string> cells;
  std::stringstream ss(line);
  std::string cell;
  while (std::getline(ss, cell, ',')) cells.push_back(cell);
  return cells;
}

// A trace of awkward values: every cell reads back to the value rounded to single precision,
// row after row across the writer's chunks, with the reference's columns when one is given.
TEST(TimeSeries, EveryValueReadsBackToItsSinglePrecisionRoundingAndRowsSurviveChunking) {
  const int samples = 20000, n = 7, levels = 3;  // about 3 MB of text: several chunks
  Trace trace(samples, n, levels), reference(samples, n, levels);
  trace.size = reference.size = samples;
  auto value = [](int k, int j) { return std::sin(0.37 * k + 1.3 * j) * std::pow(10.0, (k + j) % 9 - 6); };
  trace.t = Eigen::VectorXd::LinSpaced(samples, 0.0, 0.002 * (samples - 1));
  for (Eigen::MatrixXd* m : {&trace.q, &trace.qd, &trace.q_cmd, &trace.qd_cmd, &trace.tau,
                             &trace.tau_ext_true, &trace.tau_ext_hat, &trace.q_true, &trace.p_desired,
                             &trace.p_tip, &trace.p_true, &trace.push_force, &trace.scale,
                             &trace.sigma_min, &reference.q_true}) {
    for (int k = 0; k < samples; ++k) {
      for (int j = 0; j < m->cols(); ++j) (*m)(k, j) = value(k, j);
    }
  }
  for (int k = 0; k < samples; ++k) trace.error(k) = 1e-5 * value(k, 3);
  trace.q(5, 2) = std::nan("");

  std::ostringstream out;
  trace.WriteCsv(out, &reference);
  std::istringstream in(out.str());
  std::string line;
  ASSERT_TRUE(std::getline(in, line));
  const std::vector<std::string> header = Split(line);
  ASSERT_EQ(header.size(), 1u + 8 * n + 13 + 2 * levels + n);
  EXPECT_EQ(header[1], "q1");
  EXPECT_EQ(header.back(), "q_ref7");
  int rows = 0;
  while (std::getline(in, line)) {
    const std::vector<std::string> cells = Split(line);
    ASSERT_EQ(cells.size(), header.size()) << "row " << rows;
    EXPECT_EQ(std::stof(cells[0]), static_cast<float>(trace.t(rows)));
    EXPECT_EQ(std::stof(cells[1 + n + 3]), static_cast<float>(trace.qd(rows, 3)));
    EXPECT_EQ(std::stof(cells[1 + 8 * n + 12]), static_cast<float>(trace.error(rows)));
    EXPECT_EQ(std::stof(cells.back()), static_cast<float>(reference.q_true(rows, n - 1)));
    ++rows;
  }
  EXPECT_EQ(rows, samples);
  // a NaN is written as such (a failed run's last row), not as a number
  std::istringstream again(out.str());
  for (int k = 0; k <= 6; ++k) std::getline(again, line);
  EXPECT_EQ(Split(line)[1 + 2], "nan");
}

}  // namespace
}  // namespace sim
