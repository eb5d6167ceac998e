#include "sim/app/tables.h"

#include <yaml-cpp/yaml.h>

#include <cmath>
#include <filesystem>
#include <map>
#include <set>
#include <stdexcept>

#include "sim/app/sweep.h"
#include "sim/experiment/figures.h"
#include "sim/experiment/results.h"
#include "sim/experiment/run_summary.h"
#include "sim/files/atomic.h"

namespace fs = std::filesystem;

namespace sim {
namespace {

struct RunRecord {
  std::string point, case_name;
  int rep = 0;
  RunSummary summary;
};

std::vector<RunRecord> CollectRuns(const fs::path& dir, const std::string& point) {
  std::vector<RunRecord> runs;
  for (const RunLocation& run : FindRuns(dir)) {
    runs.push_back({point, run.case_name, run.rep, ReadRunSummaryAt(run)});
  }
  return runs;
}

// numeric top-level figures, in a stable order: every figure of kFigures, given by a run or not
// (the figures' columns do not depend on which runs a table holds), and the other numbers the
// runs give (the circle's radius, the timings: those of the runs that finished)
std::set<std::string> Figures(const std::vector<RunRecord>& runs) {
  std::set<std::string> figures;
  for (size_t i = 0; i < kFigureCount; ++i) figures.insert(kFigures[i].key);
  for (const RunRecord& r : runs) {
    for (const auto& [key, value] : r.summary.Numbers()) figures.insert(key);
  }
  return figures;
}

std::string Cell(const std::string& s) {
  if (s.find_first_of(",\"\n") == std::string::npos) return s;
  std::string out = "\"";
  for (char c : s) out += c == '"' ? std::string("\"\"") : std::string(1, c);
  return out + "\"";
}

}  // namespace

void CheckResultsFolder(const std::string& out_dir) {
  if (fs::exists(out_dir) && !fs::is_directory(out_dir))
    throw std::runtime_error(out_dir + ": is a file, not a results directory");
  if (!fs::is_directory(out_dir)) throw std::runtime_error(out_dir + ": no such results directory");
  const fs::path out(out_dir);
  // (one level too deep: a case's or a run's folder, not the results that hold it; its name
  // without a trailing slash)
  fs::path normal = fs::path(out_dir).lexically_normal();
  if (normal.filename().empty()) normal = normal.parent_path();
  const std::string name = normal.filename().string();
  const fs::path up = normal.parent_path();
  if (name.rfind("case_", 0) == 0 && FindRuns(out).empty() && !FindRuns(up).empty()) {
    throw std::runtime_error(
        out_dir + ": is a case's folder; give the results folder that holds it, " + up.string());
  }
  if (name.rfind("rep_", 0) == 0 && fs::exists(out / "summary.json")) {
    throw std::runtime_error(out_dir +
                             ": is a run's folder; give the results folder that holds it, " +
                             up.parent_path().string());
  }
}

std::string WriteBatchSummary(const std::string& out_dir) {
  CheckResultsFolder(out_dir);
  const fs::path out(out_dir);

  // the runs, per sweep point if this is a sweep
  std::vector<std::pair<std::string, YAML::Node>> points;  // name, parameters
  if (fs::exists(out / "sweep.yaml")) {
    // (written by the batch; read as a file a user may have broken)
    const std::string path = (out / "sweep.yaml").string();
    const std::string expected =
        ": expected the sweep's list of points, as testbed batch "
        "writes it ({point: point_NNN, parameters: {key: value}})";
    YAML::Node record;
    try {
      record = YAML::LoadFile(path);
    } catch (const YAML::Exception& e) {
      throw std::runtime_error(path + ": malformed YAML (" + e.msg + ")" + expected);
    }
    if (!record.IsSequence() || record.size() == 0) throw std::runtime_error(path + expected);
    for (const YAML::Node& p : record) {
      if (!p.IsMap() || !p["point"] || !p["point"].IsScalar() || p["point"].Scalar().empty() ||
          !p["parameters"] || !p["parameters"].IsMap()) {
        throw std::runtime_error(path + expected);
      }
      points.emplace_back(p["point"].Scalar(), p["parameters"]);
    }
  } else {
    points.emplace_back("", YAML::Node());
  }
  std::vector<RunRecord> runs;
  for (const auto& [name, params] : points) {
    const fs::path dir = name.empty() ? out : out / name;
    if (!fs::is_directory(dir)) continue;
    for (RunRecord& r : CollectRuns(dir, name)) runs.push_back(std::move(r));
  }
  if (runs.empty()) {
    throw std::runtime_error(
        out_dir + ": no runs here (no case_*/rep_*/summary.json" +
        std::string(points.front().first.empty() ? "" : " in its sweep points") + ")");
  }
  const std::set<std::string> figures = Figures(runs);
  const bool is_sweep = !points.front().first.empty();
  std::vector<std::string> keys;
  if (is_sweep) {
    for (const auto& kv : points.front().second) keys.push_back(kv.first.as<std::string>());
  }

  // summary.csv: per (point,) case, mean/min/max over the repetitions
  std::string csv = is_sweep ? "point," : "";
  for (const std::string& k : keys) csv += Cell(k) + ",";
  csv += "case,reps,failed,tracking_failed";
  for (const std::string& f : figures) csv += "," + f + "_mean," + f + "_min," + f + "_max";
  csv += ",first_failure,first_tracking_failure\n";
  std::map<std::pair<std::string, std::string>, std::vector<const RunRecord*>> groups;
  for (const RunRecord& r : runs) groups[{r.point, r.case_name}].push_back(&r);
  std::map<std::string, YAML::Node> params_of;
  for (const auto& [name, params] : points) params_of[name] = params;
  for (const auto& [key, reps] : groups) {
    if (is_sweep) {
      csv += key.first + ",";
      for (const std::string& k : keys) csv += Cell(ValueText(params_of[key.first][k])) + ",";
    }
    int failed = 0, untracked = 0;
    std::string first_failure;  // the first failed repetition and its recorded reason
    std::string first_untracked;
    std::vector<const RunSummary*> summaries;
    for (const RunRecord* r : reps) {
      if (!r->summary.ok() && failed++ == 0)
        first_failure = RepDirectoryName(r->rep) + ": " + r->summary.status;
      if (r->summary.ok() && !r->summary.tracked() && untracked++ == 0)
        first_untracked = RepDirectoryName(r->rep) + ": " + r->summary.tracking;
      // the statistics are of the runs that finished: a stopped run's figures cover only the
      // part it ran (it is counted in `failed`)
      if (r->summary.ok()) summaries.push_back(&r->summary);
    }
    csv += key.second + "," + std::to_string(reps.size()) + "," + std::to_string(failed) + "," +
           std::to_string(untracked);
    for (const std::string& f : figures) {
      const Spread spread = SpreadOf(summaries, f);
      const bool any = spread.count > 0;
      for (double v : {spread.mean, spread.min, spread.max}) {
        csv += ',';
        if (any) AppendNumber(csv, v);  // (empty: no repetition gave the figure)
      }
    }
    csv += ',';
    csv += Cell(first_failure);
    csv += ',';
    csv += Cell(first_untracked);
    csv += '\n';
  }
  const std::string path = (out / "summary.csv").string();
  WriteFileAtomic(path, csv);

  // sweep.csv: tidy, one row per point and repetition
  if (is_sweep) {
    std::string tidy = "point,";
    for (const std::string& k : keys) tidy += Cell(k) + ",";
    tidy += "case,rep,seed,status,tracking";
    for (const std::string& f : figures) tidy += "," + f;
    tidy += "\n";
    for (const RunRecord& r : runs) {
      tidy += r.point + ",";
      for (const std::string& k : keys) tidy += Cell(ValueText(params_of[r.point][k])) + ",";
      tidy += r.case_name + "," + std::to_string(r.rep) + "," + std::to_string(r.summary.seed) +
              "," + Cell(r.summary.status) + "," + Cell(r.summary.tracking);
      for (const std::string& f : figures) {
        tidy += ',';
        if (const std::optional<double> v = r.summary.Number(f)) AppendNumber(tidy, *v);
      }
      tidy += "\n";
    }
    WriteFileAtomic((out / "sweep.csv").string(), tidy);
    return path + " and " + (out / "sweep.csv").string();
  }
  return path;
}

}  // namespace sim
