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

// The storage of a trace's columns: one block, carved in order. A control period writes one value
// to each of about 100 columns, a column's values apart from the next column's by the run's
// length: in 4 kB pages a period touches as many pages, and a run's trace is about 1700 pages,
// each faulted in. A block of 2 MB or more is aligned to 2 MB and asked to be backed by
// transparent huge pages (madvise; where the system allows them): a handful of pages a run.
class ColumnBlock {
 public:
  ColumnBlock() = default;  // empty until Reserve
  ~ColumnBlock();
  ColumnBlock(const ColumnBlock&) = delete;
  ColumnBlock& operator=(const ColumnBlock&) = delete;

  // the doubles a column of `count` values takes of a block (rounded up to 64 bytes)
  static size_t Footprint(Eigen::Index count);
  // makes the block hold `doubles` (once)
  void Reserve(size_t doubles);
  // the next `count` values of the block, 64-byte aligned
  double* Take(Eigen::Index count);

 private:
  void* base_ = nullptr;
  size_t bytes_ = 0, used_ = 0;
  bool mapped_ = false;  // from mmap (else from the heap)
};

// One row per control period, preallocated for the whole run (the columns as Eigen matrices over
// one ColumnBlock).
struct Trace {
  using Matrix = Eigen::Map<Eigen::MatrixXd, Eigen::Aligned16>;
  using Vector = Eigen::Map<Eigen::VectorXd, Eigen::Aligned16>;

  Trace(int samples, int n, int levels, int hands = 0);
  // the rows filled (a push-free run forked from its run copies the run's first part)
  Trace(const Trace& other);
  Trace& operator=(const Trace&) = delete;

  int size = 0;  // rows filled
  Vector t;
  Matrix q, qd, q_cmd, qd_cmd, tau, tau_ext_true, tau_ext_hat, q_true;  // size x n
  Matrix p_desired, p_tip, p_true, push_force;                          // size x 3
  Matrix scale, sigma_min;                                              // size x levels
  Vector error;  // |p_tip - p_desired|, p_tip from the measured q
  // the compliance law's motion as commanded: sum over steps of P_k (dq_law_k - dq_law_k-1)
  Matrix law_motion;  // size x n
  // the compliance law's state: its displacement dq (rad) and, for Maxwell, int tau_ext dt (N m s)
  Matrix law_dq, law_integral;  // size x n (zero without a compliance level)
  // each hand's contact at the period's last physics step (sim/plant/hands.h): MuJoCo's normal
  // force, N, and the deepest penetration, m
  Matrix hand_force, hand_depth;  // size x hands (no columns without hands)

  // calls f(column) for every column above (a Vector or a Matrix), in the block's order: the one
  // list of them (the constructors and the tests go through it)
  template <class F>
  void ForEachColumn(F&& f) {
    Visit(*this, f);
  }
  template <class F>
  void ForEachColumn(F&& f) const {
    Visit(*this, f);
  }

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
  template <class T, class F>
  static void Visit(T& tr, F& f) {
    f(tr.t);
    for (auto* m : {&tr.q, &tr.qd, &tr.q_cmd, &tr.qd_cmd, &tr.tau, &tr.tau_ext_true,
                    &tr.tau_ext_hat, &tr.q_true, &tr.p_desired, &tr.p_tip, &tr.p_true,
                    &tr.push_force, &tr.scale, &tr.sigma_min})
      f(*m);
    f(tr.error);
    for (auto* m : {&tr.law_motion, &tr.law_dq, &tr.law_integral, &tr.hand_force, &tr.hand_depth})
      f(*m);
  }

  // calls put(value) for each value of row k in the columns' order
  template <class Put>
  void Row(int k, const Trace* reference, Put&& put) const;

  ColumnBlock block_;  // the columns' storage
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
