#include "sim/experiment/trace.h"

#include <sys/mman.h>

#include <algorithm>
#include <array>
#include <charconv>
#include <cmath>
#include <cstdint>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <new>
#include <sstream>
#include <stdexcept>
#include <string>
#include <type_traits>
#include <vector>

#include "sim/experiment/address_sanitizer.h"
#if defined(TESTBED_ASAN)
#define TESTBED_POISON(p, bytes) ASAN_POISON_MEMORY_REGION(p, bytes)
#define TESTBED_UNPOISON(p, bytes) ASAN_UNPOISON_MEMORY_REGION(p, bytes)
#else
#define TESTBED_POISON(p, bytes) ((void)(p), (void)(bytes))
#define TESTBED_UNPOISON(p, bytes) ((void)(p), (void)(bytes))
#endif

namespace sim {

namespace {

constexpr size_t kHugePage = size_t{2} << 20;
constexpr size_t kAlignDoubles = 8;  // 64 bytes

size_t RoundUp(size_t value, size_t to) { return (value + to - 1) / to * to; }

}  // namespace

size_t ColumnBlock::Footprint(Eigen::Index count) {
  return RoundUp(static_cast<size_t>(count), kAlignDoubles);
}

void ColumnBlock::Reserve(size_t doubles) {
  if (base_ != nullptr) throw std::logic_error("ColumnBlock: reserved twice");
  bytes_ = doubles * sizeof(double);
  if (bytes_ >= kHugePage) {
    // a mapping a huge page larger, trimmed to start and end on huge pages
    const size_t bytes = RoundUp(bytes_, kHugePage);
    void* raw = mmap(nullptr, bytes + kHugePage, PROT_READ | PROT_WRITE,
                     MAP_PRIVATE | MAP_ANONYMOUS, -1, 0);
    if (raw == MAP_FAILED) throw std::bad_alloc();
    const uintptr_t start = reinterpret_cast<uintptr_t>(raw);
    const uintptr_t aligned = RoundUp(start, kHugePage);
    if (aligned > start) munmap(raw, aligned - start);
    munmap(reinterpret_cast<void*>(aligned + bytes), start + kHugePage - aligned);  // never empty
    base_ = reinterpret_cast<void*>(aligned);
    bytes_ = bytes;
    mapped_ = true;
    madvise(base_, bytes_, MADV_HUGEPAGE);  // advice: where it is refused, 4 kB pages
  } else {
    bytes_ = RoundUp(std::max<size_t>(bytes_, 64), 64);
    base_ = std::aligned_alloc(64, bytes_);
    if (base_ == nullptr) throw std::bad_alloc();
  }
  // under AddressSanitizer what no column takes stays unreadable, as past a heap block's end
  TESTBED_POISON(base_, bytes_);
}

ColumnBlock::~ColumnBlock() {
  if (base_ == nullptr) return;
  TESTBED_UNPOISON(base_, bytes_);
  if (mapped_) {
    munmap(base_, bytes_);
  } else {
    std::free(base_);
  }
}

double* ColumnBlock::Take(Eigen::Index count) {
  double* p = static_cast<double*>(base_) + used_;
  used_ += Footprint(count);
  if (used_ * sizeof(double) > bytes_) throw std::logic_error("ColumnBlock: taken beyond its size");
  TESTBED_UNPOISON(p, static_cast<size_t>(count) * sizeof(double));
  return p;
}

Trace::Trace(int samples, int n, int levels, int hands)
    : t(nullptr, samples),
      q(nullptr, samples, n),
      qd(nullptr, samples, n),
      q_cmd(nullptr, samples, n),
      qd_cmd(nullptr, samples, n),
      tau(nullptr, samples, n),
      tau_ext_true(nullptr, samples, n),
      tau_ext_hat(nullptr, samples, n),
      q_true(nullptr, samples, n),
      p_desired(nullptr, samples, 3),
      p_tip(nullptr, samples, 3),
      p_true(nullptr, samples, 3),
      push_force(nullptr, samples, 3),
      scale(nullptr, samples, levels),
      sigma_min(nullptr, samples, levels),
      error(nullptr, samples),
      law_motion(nullptr, samples, n),
      law_dq(nullptr, samples, n),
      law_integral(nullptr, samples, n),
      hand_force(nullptr, samples, hands),
      hand_depth(nullptr, samples, hands) {
  // the columns' shapes above, their storage carved from one block (a Map is re-seated by
  // constructing it again in place, as Eigen documents)
  size_t doubles = 0;
  ForEachColumn([&](const auto& c) { doubles += ColumnBlock::Footprint(c.size()); });
  block_.Reserve(doubles);
  ForEachColumn([&](auto& c) {
    using Column = std::remove_reference_t<decltype(c)>;
    new (&c) Column(block_.Take(c.size()), c.rows(), c.cols());
  });
}

Trace::Trace(const Trace& other)
    : Trace(static_cast<int>(other.t.size()), static_cast<int>(other.q.cols()),
            static_cast<int>(other.scale.cols()), static_cast<int>(other.hand_force.cols())) {
  size = other.size;
  std::vector<const double*> from;
  other.ForEachColumn([&](const auto& c) { from.push_back(c.data()); });
  size_t i = 0;
  ForEachColumn([&](auto& c) {
    const Eigen::Map<const Eigen::MatrixXd> source(from[i++], c.rows(), c.cols());
    c.topRows(size) = source.topRows(size);
  });
}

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

const char* TimeseriesFile(TimeseriesFormat format) {
  return format == TimeseriesFormat::kNpy ? "timeseries.npy" : "timeseries.csv";
}

std::vector<std::string> Trace::Columns(bool with_reference) const {
  const int n = static_cast<int>(q.cols());
  const int levels = static_cast<int>(scale.cols());
  std::vector<std::string> names = {"t"};
  auto numbered = [&](const char* prefix, int count) {
    for (int i = 1; i <= count; ++i) names.push_back(prefix + std::to_string(i));
  };
  numbered("q", n);
  numbered("qd", n);
  numbered("q_cmd", n);
  numbered("qd_cmd", n);
  numbered("tau", n);
  numbered("tau_ext_true", n);
  numbered("tau_ext_hat", n);
  numbered("q_true", n);
  for (const char* name :
       {"p_desired_x", "p_desired_y", "p_desired_z", "p_tip_x", "p_tip_y", "p_tip_z", "p_true_x",
        "p_true_y", "p_true_z", "push_force_x", "push_force_y", "push_force_z", "error"}) {
    names.push_back(name);
  }
  numbered("scale", levels);
  numbered("sigma_min", levels);
  numbered("law_dq", n);
  numbered("law_int", n);
  if (with_reference) numbered("q_ref", n);
  numbered("hand_force", static_cast<int>(hand_force.cols()));
  numbered("hand_depth", static_cast<int>(hand_depth.cols()));
  return names;
}

template <class Put>
void Trace::Row(int k, const Trace* reference, Put&& put) const {
  auto block = [&](const Matrix& m) {
    for (Eigen::Index j = 0; j < m.cols(); ++j) put(m(k, j));
  };
  put(t(k));
  for (const Matrix* m : {&q, &qd, &q_cmd, &qd_cmd, &tau, &tau_ext_true, &tau_ext_hat, &q_true,
                          &p_desired, &p_tip, &p_true, &push_force}) {
    block(*m);
  }
  put(error(k));
  block(scale);
  block(sigma_min);
  block(law_dq);
  block(law_integral);
  if (reference != nullptr) block(reference->q_true);
  block(hand_force);
  block(hand_depth);
}

void Trace::Write(TimeseriesFormat format, std::ostream& out, const Trace* reference) const {
  if (format == TimeseriesFormat::kNpy) {
    WriteNpy(out, reference);
  } else {
    WriteCsv(out, reference);
  }
}

void Trace::WriteCsv(std::ostream& stream, const Trace* reference) const {
  if (reference != nullptr && reference->size != size) reference = nullptr;
  const std::vector<std::string> names = Columns(reference != nullptr);
  std::string header;
  for (const std::string& name : names) header += (header.empty() ? "" : ",") + name;
  header += '\n';
  stream.write(header.data(), static_cast<std::streamsize>(header.size()));

  // rows, formatted into one reused buffer that is flushed to the stream as it fills (64 kB: the
  // stream's writes cost the same per byte from 64 kB up, and each page of it is a page fault)
  const size_t row_bound = 16 * names.size();
  std::vector<char> buffer(std::max<size_t>(size_t{1} << 16, 4 * row_bound));
  char* const begin = buffer.data();
  char* const flush_at = begin + buffer.size() - row_bound;
  char* p = begin;
  for (int k = 0; k < size; ++k) {
    bool first = true;
    Row(k, reference, [&](double v) {
      if (!first) *p++ = ',';
      first = false;
      p = PutFloat(p, v);
    });
    *p++ = '\n';
    if (p >= flush_at) {
      stream.write(begin, p - begin);
      p = begin;
    }
  }
  stream.write(begin, p - begin);
}

void Trace::WriteNpy(std::ostream& stream, const Trace* reference) const {
  if (reference != nullptr && reference->size != size) reference = nullptr;
  const std::vector<std::string> names = Columns(reference != nullptr);
  // NumPy's format 1.0: magic, version, the header's length (2 bytes, little-endian), the header
  // (a Python dict literal, padded with spaces and a newline to a multiple of 64 bytes), data
  std::string header = "{'descr': [";
  for (const std::string& name : names) header += "('" + name + "', '<f4'), ";
  header += "], 'fortran_order': False, 'shape': (" + std::to_string(size) + ",), }";
  const size_t preamble = 10;
  header.append(63 - (preamble + header.size()) % 64, ' ');
  header += '\n';
  std::string start = "\x93NUMPY";
  start += '\x01';
  start += '\x00';
  start += static_cast<char>(header.size() & 0xff);
  start += static_cast<char>((header.size() >> 8) & 0xff);
  stream.write(start.data(), static_cast<std::streamsize>(start.size()));
  stream.write(header.data(), static_cast<std::streamsize>(header.size()));

  // rows of float32 (this machine's are little-endian, as the header says: static_assert below)
  static_assert(sizeof(float) == 4);
  std::vector<float> rows;
  rows.reserve(static_cast<size_t>(size) * names.size());
  for (int k = 0; k < size; ++k) {
    Row(k, reference, [&](double v) { rows.push_back(static_cast<float>(v)); });
  }
  stream.write(reinterpret_cast<const char*>(rows.data()),
               static_cast<std::streamsize>(rows.size() * sizeof(float)));
}

Eigen::VectorXd TimeseriesTable::Column(const std::string& name) const {
  const auto it = std::find(names.begin(), names.end(), name);
  if (it == names.end()) throw std::runtime_error(path + ": no column " + name);
  return values.col(it - names.begin());
}

namespace {

TimeseriesTable ReadNpy(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  TimeseriesTable table;
  table.path = path;
  char start[10];
  auto bad = [&](const std::string& what) {
    return std::runtime_error(path + ": not a time series in NumPy's format: " + what);
  };
  if (!in.read(start, 10) || std::string(start, 6) != "\x93NUMPY" || start[6] != 1)
    throw bad("expected format 1.0");
  const size_t length = static_cast<unsigned char>(start[8]) |
                        (static_cast<size_t>(static_cast<unsigned char>(start[9])) << 8);
  std::string header(length, '\0');
  if (!in.read(header.data(), static_cast<std::streamsize>(length))) throw bad("a short header");
  // the fields, each "('<name>', '<f4')"
  for (size_t at = header.find("('"); at != std::string::npos; at = header.find("('", at)) {
    const size_t end = header.find("', '<f4')", at);
    if (end == std::string::npos) throw bad("expected float32 fields");
    table.names.push_back(header.substr(at + 2, end - at - 2));
    at = end;
  }
  const size_t shape = header.find("'shape': (");
  if (table.names.empty() || shape == std::string::npos) throw bad("no fields or no shape");
  const long rows = std::strtol(header.c_str() + shape + 10, nullptr, 10);
  std::vector<float> data(static_cast<size_t>(rows) * table.names.size());
  if (!in.read(reinterpret_cast<char*>(data.data()),
               static_cast<std::streamsize>(data.size() * sizeof(float)))) {
    throw bad("fewer rows than its shape");
  }
  table.values.resize(rows, static_cast<Eigen::Index>(table.names.size()));
  for (long k = 0; k < rows; ++k) {
    for (size_t j = 0; j < table.names.size(); ++j)
      table.values(k, static_cast<Eigen::Index>(j)) = data[k * table.names.size() + j];
  }
  return table;
}

TimeseriesTable ReadCsv(const std::string& path) {
  std::ifstream in(path);
  if (!in) throw std::runtime_error(path + ": cannot open");
  TimeseriesTable table;
  table.path = path;
  std::string header;
  std::getline(in, header);
  std::stringstream hs(header);
  for (std::string name; std::getline(hs, name, ',');) table.names.push_back(name);
  std::vector<double> data;
  int number = 1;  // (the header's line)
  for (std::string line; std::getline(in, line);) {
    ++number;
    const char* p = line.c_str();
    for (size_t j = 0; j < table.names.size(); ++j) {
      char* end = nullptr;
      data.push_back(std::strtod(p, &end));
      const bool last = j + 1 == table.names.size();
      if (end == p || *end != (last ? '\0' : ',')) {
        throw std::runtime_error(path + ":" + std::to_string(number) +
                                 ": a malformed row: expected " +
                                 std::to_string(table.names.size()) +
                                 " numbers separated by commas, one for each column of the header");
      }
      p = end + 1;
    }
  }
  const Eigen::Index cols = static_cast<Eigen::Index>(table.names.size());
  table.values = Eigen::Map<Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, Eigen::RowMajor>>(
      data.data(), static_cast<Eigen::Index>(data.size()) / cols, cols);
  return table;
}

}  // namespace

bool HasTimeseries(const std::string& run_dir) {
  return std::filesystem::exists(std::filesystem::path(run_dir) / "timeseries.npy") ||
         std::filesystem::exists(std::filesystem::path(run_dir) / "timeseries.csv");
}

TimeseriesTable ReadTimeseries(const std::string& run_dir) {
  const std::filesystem::path dir(run_dir);
  if (std::filesystem::exists(dir / "timeseries.npy"))
    return ReadNpy((dir / "timeseries.npy").string());
  if (std::filesystem::exists(dir / "timeseries.csv"))
    return ReadCsv((dir / "timeseries.csv").string());
  throw std::runtime_error(run_dir + ": no timeseries.npy or timeseries.csv");
}

DrawnRun ReadDrawnRun(const std::string& run_dir, double board_z) {
  const TimeseriesTable table = ReadTimeseries(run_dir);
  auto xyz = [&](const std::string& prefix) {
    Eigen::MatrixXd m(table.values.rows(), 3);
    m << table.Column(prefix + "_x"), table.Column(prefix + "_y"), table.Column(prefix + "_z");
    return m;
  };
  return MakeDrawnRun(xyz("p_true"), xyz("p_desired"), board_z);
}

}  // namespace sim
