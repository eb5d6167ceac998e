// What a run measured: one row per control period, preallocated for the whole run, and its
// time series file: timeseries.csv, or timeseries.npy (NumPy's format: one record per row, a
// float32 field per column, named as the CSV's header; `numpy.load` reads it, and
// `pandas.DataFrame(numpy.load(path))`).
#pragma once

#include <Eigen/Dense>
#include <ostream>
#include <string>
#include <vector>

#include "sim/render/whiteboard.h"

namespace sim {

enum class TimeseriesFormat { kCsv, kNpy };

// the file a run writes its time series to in that format
const char* TimeseriesFile(TimeseriesFormat format);

// One row per control period, preallocated for the whole run.
struct Trace {
  Trace(int samples, int n, int levels, int hands = 0);
  // the rows filled (a push-free run forked from its run copies the run's first part)
  Trace(const Trace& other);
  Trace& operator=(const Trace&) = delete;

  int size = 0;  // rows filled
  Eigen::VectorXd t;
  Eigen::MatrixXd q, qd, q_cmd, qd_cmd, tau, tau_ext_true, tau_ext_hat, q_true;  // size x n
  Eigen::MatrixXd p_desired, p_tip, p_true, push_force;                          // size x 3
  Eigen::MatrixXd scale, sigma_min;                                              // size x levels
  Eigen::VectorXd error;  // |p_tip - p_desired|, p_tip from the measured q
  // the compliance law's motion as commanded: sum over steps of P_k (dq_law_k - dq_law_k-1)
  Eigen::MatrixXd law_motion;  // size x n
  // the compliance law's state: its displacement dq (rad) and, for Maxwell, int tau_ext dt (N m s)
  Eigen::MatrixXd law_dq, law_integral;  // size x n (zero without a compliance level)
  // each hand's contact at the period's last physics step (sim/plant/hands.h): MuJoCo's normal
  // force, N, and the deepest penetration, m
  Eigen::MatrixXd hand_force, hand_depth;  // size x hands (no columns without hands)

  // the time series, header first, every value to single precision (7 significant digits,
  // the shortest text that reads back to the same float); with a reference (the same run
  // without pushes) also its joint positions q_ref1..n, for the displacement q_true - q_ref;
  // with hands, last, hand_force1.. and hand_depth1..
  void WriteCsv(std::ostream& out, const Trace* reference = nullptr) const;
  // the same columns and the same single-precision values as NumPy's .npy
  void WriteNpy(std::ostream& out, const Trace* reference = nullptr) const;
  void Write(TimeseriesFormat format, std::ostream& out, const Trace* reference = nullptr) const;

  // the columns' names, in their order
  std::vector<std::string> Columns(bool with_reference) const;

 private:
  // calls put(value) for each value of row k in the columns' order
  template <class Put>
  void Row(int k, const Trace* reference, Put&& put) const;
};

// A time series read back (either format): the columns' names and one row per period.
struct TimeseriesTable {
  std::vector<std::string> names;
  Eigen::MatrixXd values;  // rows x columns
  // the column of that name; throws std::runtime_error naming the file when there is none
  Eigen::VectorXd Column(const std::string& name) const;
  std::string path;
};

// Reads a run folder's timeseries.npy or, without one, its timeseries.csv; throws
// std::runtime_error naming the file when neither is there or it is malformed.
TimeseriesTable ReadTimeseries(const std::string& run_dir);
// whether a run folder holds a time series (either format)
bool HasTimeseries(const std::string& run_dir);
// what a run folder's time series drew (whiteboard.h), the board at board_z
DrawnRun ReadDrawnRun(const std::string& run_dir, double board_z);

}  // namespace sim
