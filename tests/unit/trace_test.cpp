#include "sim/experiment/trace.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <limits>
#include <sstream>
#include <string>
#include <vector>

#include "sim/experiment/address_sanitizer.h"

namespace sim {
namespace trace_test {

std::vector<std::string> Split(const std::string& line) {
  std::vector<std::string> cells;
  std::stringstream ss(line);
  std::string cell;
  while (std::getline(ss, cell, ',')) cells.push_back(cell);
  return cells;
}

// The text a cell must hold: the value rounded to single precision, read back exactly.
void ExpectCell(const std::string& cell, double value, int row, int column) {
  const float f = static_cast<float>(value);
  if (std::isnan(f)) {
    EXPECT_EQ(cell, "nan") << "row " << row << ", column " << column;
  } else if (std::isinf(f)) {
    EXPECT_EQ(cell, f > 0 ? "inf" : "-inf") << "row " << row << ", column " << column;
  } else {
    EXPECT_EQ(std::stof(cell), f) << "row " << row << ", column " << column;
  }
}

// A trace whose every cell differs (by block, row and column, over twelve decades, with a NaN and
// infinities): each cell reads back to its value rounded to single precision, in its own column,
// row after row across the writer's chunks, with the reference's columns last.
TEST(TimeSeries, EveryCellReadsBackToItsSinglePrecisionRoundingInItsColumn) {
  const int samples = 20000, n = 7, levels = 3;  // about 3 MB of text: several chunks
  Trace trace(samples, n, levels), reference(samples, n, levels);
  trace.size = reference.size = samples;
  std::vector<Trace::Matrix*> blocks{&trace.q,           &trace.qd,     &trace.q_cmd,
                                     &trace.qd_cmd,      &trace.tau,    &trace.tau_ext_true,
                                     &trace.tau_ext_hat, &trace.q_true, &trace.p_desired,
                                     &trace.p_tip,       &trace.p_true, &trace.push_force};
  auto value = [](int block, int k, int j) {
    return std::sin(0.37 * k + 1.3 * j + 2.1 * block) * std::pow(10.0, (k + j + block) % 12 - 8);
  };
  for (int k = 0; k < samples; ++k) {
    trace.t(k) = 0.002 * k;
    trace.error(k) = value(20, k, 0);
    for (size_t b = 0; b < blocks.size(); ++b) {
      for (int j = 0; j < blocks[b]->cols(); ++j)
        (*blocks[b])(k, j) = value(static_cast<int>(b), k, j);
    }
    for (int j = 0; j < levels; ++j) {
      trace.scale(k, j) = value(21, k, j);
      trace.sigma_min(k, j) = value(22, k, j);
    }
    for (int j = 0; j < n; ++j) {
      trace.law_dq(k, j) = value(24, k, j);
      trace.law_integral(k, j) = value(25, k, j);
      reference.q_true(k, j) = value(23, k, j);
    }
  }
  trace.q(5, 2) = std::numeric_limits<double>::quiet_NaN();
  trace.tau(6, 0) = std::numeric_limits<double>::infinity();
  trace.qd(7, 1) = -std::numeric_limits<double>::infinity();
  trace.p_tip(8, 2) = 1e300;  // beyond single precision: infinity

  std::ostringstream out;
  trace.WriteCsv(out, &reference);
  std::istringstream in(out.str());
  std::string line;
  ASSERT_TRUE(std::getline(in, line));
  const std::vector<std::string> header = Split(line);
  ASSERT_EQ(header.size(), 1u + 8 * n + 13 + 2 * levels + 2 * n + n);
  EXPECT_EQ(header[1], "q1");
  EXPECT_EQ(header[1 + 8 * n + 3], "p_tip_x");
  EXPECT_EQ(header[1 + 8 * n + 12], "error");
  EXPECT_EQ(header[1 + 8 * n + 13 + 2 * levels], "law_dq1");
  EXPECT_EQ(header[1 + 8 * n + 13 + 2 * levels + n], "law_int1");
  EXPECT_EQ(header.back(), "q_ref7");
  int row = 0;
  while (std::getline(in, line)) {
    ASSERT_LT(row, samples);
    const std::vector<std::string> cells = Split(line);
    ASSERT_EQ(cells.size(), header.size()) << "row " << row;
    std::vector<double> expected{trace.t(row)};
    for (const Trace::Matrix* m : blocks) {
      for (int j = 0; j < m->cols(); ++j) expected.push_back((*m)(row, j));
    }
    expected.push_back(trace.error(row));
    for (int j = 0; j < levels; ++j) expected.push_back(trace.scale(row, j));
    for (int j = 0; j < levels; ++j) expected.push_back(trace.sigma_min(row, j));
    for (int j = 0; j < n; ++j) expected.push_back(trace.law_dq(row, j));
    for (int j = 0; j < n; ++j) expected.push_back(trace.law_integral(row, j));
    for (int j = 0; j < n; ++j) expected.push_back(reference.q_true(row, j));
    for (size_t c = 0; c < cells.size(); ++c)
      ExpectCell(cells[c], expected[c], row, static_cast<int>(c));
    if (::testing::Test::HasFailure()) return;  // one broken row says enough
    ++row;
  }
  EXPECT_EQ(row, samples);
  // the special values are where they were put
  EXPECT_EQ(Split(out.str().substr(out.str().find("\n0.01,") + 1)).at(1 + 2), "nan");
}

// every column of a trace, in its order
std::vector<std::pair<const double*, Eigen::Index>> Extents(const Trace& tr) {
  std::vector<std::pair<const double*, Eigen::Index>> out;
  tr.ForEachColumn([&](const auto& c) { out.emplace_back(c.data(), c.size()); });
  return out;
}

// A trace's columns share one block: each starts on 64 bytes and none overlaps another, for a
// trace of a few rows (from the heap) as for a run's (its own mapping); a copy holds the rows
// filled.
// a time series the testbed did not write so is refused naming its line, not read short or long
TEST(TimeSeries, AMalformedRowIsNamedByItsLine) {
  const std::string dir = ::testing::TempDir() + "/trace_test_malformed";
  std::filesystem::create_directories(dir);
  for (const auto& [rows, line] :
       std::vector<std::pair<std::string, int>>{{"0,1,2\n0.1,1,x\n", 3},
                                                {"0,1,2\n0.1,1\n", 3},
                                                {"0,1,2\n0.1,1,2,3\n", 3},
                                                {"0,1,,2\n", 2},
                                                {"0;1;2\n", 2}}) {
    std::ofstream(dir + "/timeseries.csv") << "t,a,b\n" << rows;
    try {
      ReadTimeseries(dir);
      ADD_FAILURE() << rows;
    } catch (const std::runtime_error& e) {
      EXPECT_EQ(std::string(e.what()).rfind(dir + "/timeseries.csv:" + std::to_string(line) +
                                                ": a malformed row: expected 3 numbers",
                                            0),
                0u)
          << e.what();
    }
  }
  std::ofstream(dir + "/timeseries.csv") << "t,a,b\n0,1,2\n0.1,-1e-3,nan\n";
  const TimeseriesTable table = ReadTimeseries(dir);
  ASSERT_EQ(table.values.rows(), 2);
  EXPECT_EQ(table.values(1, 1), -1e-3);
  std::filesystem::remove_all(dir);
}

TEST(Trace, ItsColumnsAreAlignedAndApartInOneBlock) {
  for (int samples : {3, 8650}) {
    Trace tr(samples, 7, 3, 2);
    auto extents = Extents(tr);
    // every column: t and error, 11 of n joints, 4 of 3, 2 of the levels, 2 of the hands
    Eigen::Index cells = 0;
    for (const auto& extent : extents) cells += extent.second;
    EXPECT_EQ(extents.size(), 21u);
    EXPECT_EQ(cells, samples * (2 + 11 * 7 + 4 * 3 + 2 * 3 + 2 * 2));
    for (const auto& [data, size] : extents) {
      EXPECT_EQ(reinterpret_cast<uintptr_t>(data) % 64, 0u) << samples << " rows";
      EXPECT_EQ(size % samples, 0) << samples << " rows";
    }
#if defined(TESTBED_ASAN)
    // under AddressSanitizer the gap after a column to its next 64 bytes is unreadable
    if (samples % 8 != 0) EXPECT_TRUE(__asan_address_is_poisoned(tr.t.data() + samples));
    EXPECT_FALSE(__asan_address_is_poisoned(tr.t.data() + samples - 1));
#endif
    std::sort(extents.begin(), extents.end());
    for (size_t c = 1; c < extents.size(); ++c)
      EXPECT_LE(extents[c - 1].first + extents[c - 1].second, extents[c].first)
          << samples << " rows";
    // every cell its own value, read back after all are written (an overlap overwrites one)
    int value = 0;
    for (const auto& [data, size] : Extents(tr)) {
      for (Eigen::Index i = 0; i < size; ++i) const_cast<double*>(data)[i] = value++;
    }
    tr.size = samples;
    const Trace copy(tr);
    value = 0;
    for (const auto& extent : {Extents(tr), Extents(copy)}) {
      value = 0;
      for (const auto& [data, size] : extent) {
        for (Eigen::Index i = 0; i < size; ++i) ASSERT_EQ(data[i], value++) << samples << " rows";
      }
    }
  }
}

// A run's trace (8650 rows of 97 values, 6.7 MB) is one mapping on 2 MB boundaries that the
// kernel may back with transparent huge pages (it says so in /proc/self/smaps): a period writes
// to every column, and in 4 kB pages that is a hundred pages a period and 1700 page faults a run.
TEST(Trace, ARunsTraceIsOneMappingTheKernelMayBackWithHugePages) {
  std::ifstream policy("/sys/kernel/mm/transparent_hugepage/enabled");
  std::string modes;
  std::getline(policy, modes);
  if (!policy || modes.find("[never]") != std::string::npos)
    GTEST_SKIP() << "transparent huge pages are off on this system: " << modes;
  Trace tr(8650, 7, 3, 0);
  const auto extents = Extents(tr);
  const uintptr_t first = reinterpret_cast<uintptr_t>(tr.t.data());
  uintptr_t last = first;
  for (const auto& [data, size] : extents)
    last = std::max(last, reinterpret_cast<uintptr_t>(data + size));
  std::ifstream smaps("/proc/self/smaps");
  std::string line;
  bool inside = false, found = false;
  while (std::getline(smaps, line)) {
    // a mapping's line: "begin-end perms offset device inode [path]"; its fields follow, "Name:
    // value"
    const std::string head = line.substr(0, line.find(' '));
    uintptr_t begin = 0, end = 0;
    if (head.find(':') == std::string::npos &&
        std::sscanf(head.c_str(), "%lx-%lx", &begin, &end) == 2) {
      inside = begin <= first && first < end;
      if (inside) {
        found = true;
        EXPECT_EQ(begin % (uintptr_t{2} << 20), 0u) << line;
        EXPECT_EQ(end % (uintptr_t{2} << 20), 0u) << line;
        EXPECT_LE(last, end) << "the columns run past their mapping: " << line;
      }
    } else if (inside && line.rfind("THPeligible:", 0) == 0) {
      EXPECT_NE(line.find('1'), std::string::npos) << line;
    }
  }
  EXPECT_TRUE(found) << "no mapping holds the trace";
}

}  // namespace trace_test
}  // namespace sim
