#include "sim/app/report.h"

#include <sys/wait.h>
#include <yaml-cpp/yaml.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <map>
#include <optional>
#include <set>
#include <sstream>
#include <stdexcept>
#include <vector>

#include "sim/app/batch.h"
#include "sim/app/set_up.h"
#include "sim/app/source_paths.h"
#include "sim/experiment/results.h"
#include "sim/experiment/run_summary.h"
#include "sim/experiment/scenario_reader.h"
#include "sim/files/atomic.h"
#include "sim/files/digest.h"
#include "sim/render/whiteboard.h"

namespace fs = std::filesystem;

namespace sim {
namespace {

const char* kCases[] = {"I", "II", "III", "IV", "V", "VI"};

// The report's words: sim/app/report_template.yaml
class Template {
 public:
  Template() {
    try {
      root_ = YAML::LoadFile(kReportTemplate);
    } catch (const YAML::Exception& e) {
      throw std::runtime_error(std::string(kReportTemplate) +
                               ": cannot read the report template: " + e.msg);
    }
  }
  // block `name` with {key} replaced by its value
  std::string Fill(const std::string& name,
                   const std::map<std::string, std::string>& values = {}) const {
    if (!root_[name] || !root_[name].IsScalar()) {
      throw std::runtime_error(std::string(kReportTemplate) + ": no block '" + name + "'");
    }
    std::string text = root_[name].as<std::string>();
    for (const auto& [key, value] : values) {
      const std::string tag = "{" + key + "}";
      for (size_t at = text.find(tag); at != std::string::npos;
           at = text.find(tag, at + value.size())) {
        text.replace(at, tag.size(), value);
      }
    }
    return text + "\n";
  }
  std::string Entry(const std::string& map, const std::string& key,
                    const std::string& fallback) const {
    return root_[map] && root_[map][key] ? root_[map][key].as<std::string>() : fallback;
  }

 private:
  YAML::Node root_;
};

std::map<std::string, std::map<std::string, std::string>> ReadSummaryCsv(const fs::path& path) {
  std::ifstream in(path);
  std::string line;
  std::getline(in, line);
  std::vector<std::string> header;
  std::stringstream hs(line);
  for (std::string c; std::getline(hs, c, ',');) header.push_back(c);
  std::map<std::string, std::map<std::string, std::string>> rows;
  while (std::getline(in, line)) {
    std::stringstream ls(line);
    std::map<std::string, std::string> row;
    std::string cell;
    // (a cell left empty, a figure no run gave, is not in the row: the tables show a dash)
    for (size_t i = 0; i < header.size() && std::getline(ls, cell, ','); ++i) {
      if (!cell.empty()) row[header[i]] = cell;
    }
    rows[row["case"]] = row;
  }
  return rows;
}

std::string Sci(double v) {
  char buf[32];
  std::snprintf(buf, sizeof(buf), "%.3g", v);
  return buf;
}

std::string Sci(const std::string& value) { return Sci(std::strtod(value.c_str(), nullptr)); }

// The per-push figures of one run (SPEC section 7) as Markdown table rows; empty without pushes.
std::string PushRows(const fs::path& run) {
  if (!fs::exists(run / "summary.json")) return "";
  const RunSummary summary = ReadRunSummary((run / "summary.json").string());
  std::ostringstream md;
  int k = 0;
  const std::string dash = "—";
  for (const PushRecord& p : summary.pushes) {
    double largest = 0.0;  // on the joint the push torques most
    for (double v : p.peak_tau_ext_true_nm) largest = std::max(largest, std::abs(v));
    // a figure the run did not reach (it failed before the push settled, or ran without its
    // push-free twin) is a dash
    md << "| " << ++k << " | " << Sci(p.start_s) << " s | " << p.body << " | "
       << (p.peak_tau_ext_true_nm.empty() ? dash : Sci(largest) + " N·m") << " | "
       << Sci(100.0 * p.observer_rms_error_fraction) << " % | "
       << (p.displacement ? Sci(p.displacement->peak_rad) + " rad" : dash) << " | "
       << (p.displacement ? Sci(p.displacement->settled_rad) + " rad" : dash) << " | "
       << (p.plastic ? Sci(p.plastic->predicted_offset_rad) + " rad" : dash) << " | "
       << (p.plastic ? Sci(p.plastic->plastic_ratio) : dash) << " | "
       << (p.plastic ? Sci(p.plastic->ringing_ratio) : dash) << " |\n";
  }
  return md.str();
}

// the hands' contacts of every run under dir (e.g. results/human), one row each
std::string ContactRows(const fs::path& dir) {
  std::ostringstream md;
  for (const RunLocation& run : FindRuns(dir)) {
    const RunSummary summary = ReadRunSummaryAt(run);
    for (const ContactRecord& c : summary.contacts) {
      const bool press = c.kind == "press";
      const double limit = press ? c.quasi_static_limit_n : c.transient_limit_n;
      md << "| " << summary.case_name << " | " << c.kind << " | " << c.body << " | "
         << Sci(c.peak_force_n) << " N | "
         << (press ? Sci(c.hold_end_force_n) + " N" : std::string("—"))
         << (c.predicted ? " / " + Sci(c.predicted->hold_end_force_n) + " N" : std::string())
         << " | " << (c.decay_time_s >= 0.0 ? Sci(c.decay_time_s) + " s" : std::string("—"))
         << (c.predicted && c.predicted->decay_time_s >= 0.0
                 ? " / " + Sci(c.predicted->decay_time_s) + " s"
                 : std::string())
         << " | " << (press ? std::to_string(c.returns) : std::string("—"))
         << (c.predicted ? " / " + std::to_string(c.predicted->returns) : std::string()) << " | "
         << Sci(c.impulse_after_peak_n_s) << " N·s | " << Sci(c.energy_returned_j) << " J | "
         << Sci(limit) << " N (" << (press ? "quasi-static" : "transient") << ") | "
         << summary.status << " |\n";
    }
  }
  return md.str();
}

// the whiteboards of all cases side by side (first repetition of each), into `figures`
void DrawCases(const fs::path& dir, const fs::path& figures) {
  std::vector<DrawnRun> runs;
  std::vector<std::string> drawn;
  Eigen::Vector2d center = Eigen::Vector2d::Zero();
  for (const char* c : kCases) {
    const fs::path run = dir / CaseDirectoryName(c) / RepDirectoryName(0);
    if (!HasTimeseries(run.string())) continue;
    const RunSummary summary = ReadRunSummary((run / "summary.json").string());
    if (runs.empty())
      center = Eigen::Vector2d(summary.circle_center_m.at(0), summary.circle_center_m.at(1));
    runs.push_back(ReadDrawnRun(run.string(), summary.board_z_m));
    drawn.push_back(c);
  }
  if (runs.empty()) return;
  std::vector<CasePanel> panels;
  for (size_t i = 0; i < runs.size(); ++i) panels.push_back({drawn[i], &runs[i]});
  BoardView view;
  view.center = center;
  WritePng((figures / "whiteboard_cases.png").string(), DrawCaseGrid(view, panels));
}

// a run's task levels in a few words, highest priority first, from its scenario.yaml ("circle,
// joint-1 wag, Maxwell"): what the case ran, whatever its name promises; "" where it has none.
// `null_space_wag`: whether a wag runs below the first level.
std::string TaskLevels(const fs::path& run, bool* null_space_wag) {
  YAML::Node scenario;
  try {
    scenario = YAML::LoadFile((run / "scenario.yaml").string());
  } catch (const YAML::Exception&) {
    return "";
  }
  std::string levels;
  *null_space_wag = false;
  for (const YAML::Node& task : scenario["tasks"]) {
    const std::string type = task["type"] ? task["type"].as<std::string>("") : "";
    const std::string path = scenario["lemniscate"] ? "lemniscate" : "circle";
    const std::string level =
        type == "tip_position" ? path
        : type == "tip_pose"   ? path + " with the pen's orientation"
        : type == "joint_tracking"
            ? "joint-" + (task["joint"] ? task["joint"].as<std::string>("?") : "?") + " wag"
        : type == "voigt"   ? "Voigt"
        : type == "maxwell" ? "Maxwell"
                            : type;
    if (!levels.empty() && type == "joint_tracking") *null_space_wag = true;
    levels += (levels.empty() ? "" : ", ") + level;
  }
  return levels;
}

// The frames in `renders_dir` of the first repetition of each case of `dir`, per case the camera
// folders whose run.json names that run: its folder (or its path from the frames, where results
// and frames moved together), its seed and its scenario (the digest of its scenario.yaml,
// sim/render/renderer.h), so that frames another batch or an earlier run of another scenario left
// there are not taken for its own. A camera folder of another run is said so in `notes`.
std::map<std::string, std::vector<fs::path>> FramesOf(const fs::path& dir,
                                                      const std::string& renders_dir,
                                                      std::string* notes) {
  std::map<std::string, std::vector<fs::path>> frames;
  if (renders_dir.empty()) return frames;
  std::error_code ec;
  for (const char* c : kCases) {
    const fs::path run = dir / CaseDirectoryName(c) / RepDirectoryName(0);
    if (!fs::is_directory(run)) continue;
    uint64_t seed = 0;
    std::string scenario;
    try {
      seed = ReadRunSummary((run / "summary.json").string()).seed;
      std::ifstream in(run / "scenario.yaml", std::ios::binary);
      scenario = ContentDigest(std::string(std::istreambuf_iterator<char>(in), {}));
    } catch (const std::exception&) {
      continue;  // (a run without its record has no frames to be matched with)
    }
    // (another run may be replacing these folders as they are read: errors end the search)
    for (fs::directory_iterator camera(fs::path(renders_dir) / CaseDirectoryName(c), ec), end;
         !ec && camera != end; camera.increment(ec)) {
      if (!fs::exists(camera->path() / "run.json")) continue;
      std::string why;  // why they are not the run's ("" where they are)
      try {
        const YAML::Node made_by = YAML::LoadFile((camera->path() / "run.json").string());
        const fs::path moved =  // (results and frames moved together)
            (fs::absolute(camera->path()) / made_by["from_frames"].as<std::string>(""))
                .lexically_normal();
        if (!fs::equivalent(made_by["run"].as<std::string>(""), run, ec) &&
            !(made_by["from_frames"] && fs::equivalent(moved, run, ec))) {
          why = "another run's (" + made_by["run"].as<std::string>("?") + ")";
        } else if (made_by["seed"].as<uint64_t>(0) != seed) {
          why = "of another seed";
        } else if (!made_by["scenario"]) {
          why = "rendered without the digest of their scenario (by an older testbed)";
        } else if (made_by["scenario"].as<std::string>("") != scenario) {
          why = "of another scenario (an earlier run in its place)";
        }
      } catch (const YAML::Exception&) {
        why = "their run.json cannot be read";
      }
      if (why.empty()) {
        frames[c].push_back(camera->path());
      } else {
        *notes += "report: the frames in " + camera->path().string() + " are not of " +
                  run.string() + ": " + why + "; not used\n";
      }
    }
  }
  return frames;
}

// Per case of the paper's names among `runs` whose runs are not the paper's experiment, why (a
// case whose runs are, or none of whose runs recorded its scenario, has no entry): the paper's
// experiment is the repository's scenario of the case (scenarios/case_*.yaml) up to the
// robot's set-up (set_up.h: a profile, the board's contact, the periods and the noise may differ;
// not the robot's model, its start, the controller, the path, the pushes or the length). An iiwa
// 7 run, a 3 s run or a lemniscate named III is not the paper's case III, and gets none of its
// figures beside it.
std::map<std::string, std::string> NotThePapers(const std::vector<RunLocation>& runs) {
  std::map<std::string, std::pair<std::string, ScenarioValues>> papers;  // file, experiment
  for (const auto& e : fs::directory_iterator(kScenariosDir)) {
    const std::string name = e.path().filename().string();
    if (name.rfind("case_", 0) != 0 || e.path().extension() != ".yaml") continue;
    const Scenario s = LoadScenario(e.path().string());
    papers[s.case_name] = {"scenarios/" + name, ExperimentOf(YAML::Load(ResolvedText(s)))};
  }
  // per case, its runs that recorded their scenario (the record of a run that failed before it
  // ran has none: a case with no such run is taken as named)
  std::map<std::string, std::vector<fs::path>> recorded;
  for (const RunLocation& run : runs) {
    if (papers.count(run.case_name) && fs::exists(run.dir / "scenario.yaml"))
      recorded[run.case_name].push_back(run.dir / "scenario.yaml");
  }
  std::map<std::string, std::string> why;
  for (const auto& [name, scenarios] : recorded) {
    const auto& [file, expected] = papers.at(name);
    size_t differing = 0;
    std::string named, paper;  // the first differing run's "key is value", the paper's value
    for (const fs::path& scenario : scenarios) {
      const ScenarioValues ran = ExperimentOf(YAML::LoadFile(scenario.string()));
      // (a key the run lacks is not compared: an older testbed ran it)
      std::vector<std::string> differ;
      for (const auto& [key, value] : ran) {
        const auto it = expected.find(key);
        if (it == expected.end() || it->second != value) differ.push_back(key);
      }
      if (differ.empty()) continue;
      if (differing++ > 0) continue;
      // (the robot's model named first where it differs: the rest follows from it)
      std::stable_partition(differ.begin(), differ.end(),
                            [](const std::string& k) { return k == "robot.urdf"; });
      const std::string& key = differ.front();
      const auto it = expected.find(key);
      named = key + " is " + ran.at(key);
      paper = (it == expected.end() ? "unset" : it->second) + " in " + file +
              (differ.size() > 1 ? " (and " + std::to_string(differ.size() - 1) + " more)" : "");
    }
    if (differing == 0) continue;
    const std::string in =
        differing == scenarios.size()
            ? "its runs"
            : std::to_string(differing) + " of its " + std::to_string(scenarios.size()) + " runs";
    why[name] = named + " in " + in + ", " + paper;
  }
  return why;
}

}  // namespace

std::string WriteReport(const std::string& results_dir, const std::string& renders_dir) {
  const fs::path dir(results_dir);
  if (!fs::is_directory(dir)) throw std::runtime_error(results_dir + ": no such results directory");
  if (IsSweepResults(dir)) {
    throw std::runtime_error(results_dir +
                             ": a sweep's results (sweep.yaml): a report is of one batch's; report "
                             "one point (" +
                             (dir / PointDirectoryName(0)).string() +
                             ", ...) or read the sweep's table, sweep.csv");
  }
  const Template words;
  WriteBatchSummary(results_dir);
  // the figures are drawn beside the last report's and take their place with the new report, so
  // that none of the last is left among them and a report that fails leaves the last as it was
  const fs::path figures = dir / "figures", staging = dir / ".figures.partial";
  fs::remove_all(staging);
  fs::create_directories(staging);
  struct Cleanup {
    fs::path staging;
    ~Cleanup() {
      std::error_code ec;
      fs::remove_all(staging, ec);
    }
  } cleanup{staging};
  DrawCases(dir, staging);
  auto drawn = [&](const std::string& name) { return fs::exists(staging / name); };

  // the cases of the paper's names whose runs are another experiment: none of its figures
  const std::vector<RunLocation> runs = FindRuns(dir);
  std::set<std::string> names;
  for (const RunLocation& run : runs) names.insert(run.case_name);
  const std::map<std::string, std::string> not_the_papers = NotThePapers(runs);
  auto papers = [&](const std::string& name) { return !not_the_papers.count(name); };
  std::string paper_cases;  // (for Fig. 12's squares)
  for (const std::string& name : names) {
    if (papers(name)) paper_cases += (paper_cases.empty() ? "" : ",") + name;
  }

  // the plots
  // Debian's interpreter, where python3-matplotlib is installed (not a python3 earlier on PATH)
  const std::string python = fs::exists("/usr/bin/python3") ? "/usr/bin/python3" : "python3";
  std::string command = python + " '" + kToolsDir + "/figures.py' '" + dir.string() + "' --out '" +
                        staging.string() + "' --paper-cases '" + paper_cases + "'";
  std::string notes;
  const auto frames = FramesOf(dir, renders_dir, &notes);
  std::fprintf(stderr, "%s", notes.c_str());
  for (const auto& [name, cameras] : frames) {  // the contact sheets, from the overview's frames
    for (const fs::path& camera : cameras) {
      if (camera.filename() == "overview")
        command += " --frames " + name + "='" + fs::absolute(camera).string() + "'";
    }
  }
  if (const int status = std::system(command.c_str()); status != 0) {
    // (2: it found a results file it could not read, and said which)
    if (WIFEXITED(status) && WEXITSTATUS(status) == 2)
      throw std::runtime_error(dir.string() + ": the plotting step refused the results (above)");
    throw std::runtime_error("the plotting step failed (" + command +
                             "); it needs python3-matplotlib, which tools/setup.sh installs");
  }

  // the table of every case, and its RMS error with the wag in the null space and without
  const auto rows = ReadSummaryCsv(dir / "summary.csv");
  std::ostringstream table;
  std::map<bool, std::pair<std::string, std::pair<double, double>>> by_wag;  // cases, range
  std::map<std::string, std::string> levels_of;  // per case, for its section below too
  for (const auto& entry : rows) {
    const std::string& name = entry.first;
    const auto& r = entry.second;  // (clang 14 lambdas cannot capture structured bindings)
    bool null_space_wag = false;
    const std::string levels = levels_of[name] =
        TaskLevels(dir / CaseDirectoryName(name) / RepDirectoryName(0), &null_space_wag);
    const double mean = r.count("circle_error_rms_m_mean")
                            ? std::strtod(r.at("circle_error_rms_m_mean").c_str(), nullptr)
                            : NAN;
    if (!levels.empty() && std::isfinite(mean)) {  // (no mean where every run stopped)
      auto& [cases, range] = by_wag[null_space_wag];
      range = cases.empty() ? std::pair{mean, mean}
                            : std::pair{std::min(range.first, mean), std::max(range.second, mean)};
      cases += (cases.empty() ? "" : ", ") + name;
    }
    auto get = [&](const std::string& key) {
      return r.count(key) ? Sci(r.at(key)) : std::string("—");
    };
    const std::string obs =
        r.count("max_observer_rms_error_fraction_max") &&
                std::strtod(r.at("max_observer_rms_error_fraction_max").c_str(), nullptr) > 0
            ? Sci(100.0 *
                  std::strtod(r.at("max_observer_rms_error_fraction_max").c_str(), nullptr)) +
                  " %"
            : "—";
    table << "| " << name << " | " << (levels.empty() ? "—" : levels) << " | "
          << get("circle_error_rms_m_mean") << " (" << get("circle_error_rms_m_min") << " – "
          << get("circle_error_rms_m_max") << ") | "
          << (papers(name) ? words.Entry("paper_fig12", name, "—") : "—") << " | "
          << get("circle_error_max_m_max") << " | " << obs << " | " << get("max_torque_ratio_max")
          << " | " << std::stoi(r.at("reps")) - std::stoi(r.at("failed")) << " / " << r.at("reps")
          << " |\n";
  }
  std::string table_rows = table.str();
  if (!table_rows.empty()) table_rows.pop_back();

  // the paper's other figures, for the cases with pushes
  std::ostringstream paper;
  for (const auto& entry : rows) {
    const auto& r = entry.second;
    if (words.Entry("paper_tau_range", entry.first, "").empty() || !papers(entry.first) ||
        !r.count("push_tau_ext_hat_min_nm_min")) {
      continue;
    }
    auto fixed = [&](const std::string& key, int digits) {
      if (!r.count(key) || r.at(key).empty()) return std::string("—");  // (--no-push-free)
      char buf[32];
      std::snprintf(buf, sizeof(buf), "%.*f", digits, std::strtod(r.at(key).c_str(), nullptr));
      return std::string(buf);
    };
    paper << "| " << entry.first << " | " << fixed("push_tau_ext_hat_min_nm_min", 1) << " … "
          << fixed("push_tau_ext_hat_max_nm_max", 1) << " | "
          << words.Entry("paper_tau_range", entry.first, "—") << " | "
          << fixed("response_delay_mean_s_mean", 3) << " | "
          << words.Entry("paper_delay", entry.first, "—") << " | "
          << fixed("displacement_with_torque_fraction_mean", 2) << " | "
          << fixed("settled_with_torque_fraction_mean", 2) << " | "
          << words.Entry("paper_direction", entry.first, "—") << " |\n";
  }
  std::string paper_rows = paper.str();
  if (!paper_rows.empty()) paper_rows.pop_back();

  // the repetitions each case ran ("10", or "2 to 10" where the cases differ)
  int fewest = 0, most = 0;
  for (const auto& [name, r] : rows) {
    const int reps = std::stoi(r.at("reps"));
    fewest = fewest == 0 ? reps : std::min(fewest, reps), most = std::max(most, reps);
  }
  const std::string reps =
      std::to_string(fewest) + (most > fewest ? " to " + std::to_string(most) : "");
  std::ostringstream md;
  md << words.Fill(
      "header",
      {{"dir", dir.string()}, {"version", TESTBED_VERSION}, {"reps", reps}, {"table", table_rows}});
  if (drawn("fig12_circle_error.png")) {
    auto range = [&](bool wag) {  // "3.87e-05 to 3.99e-05 m"
      const auto& r = by_wag.at(wag).second;
      return Sci(r.first) + (r.second > r.first ? " to " + Sci(r.second) : "") + " m";
    };
    auto cases = [&](bool wag) {  // "(cases II, V, VI)"
      const std::string& names = by_wag.at(wag).first;
      return "(case" + std::string(names.find(',') != std::string::npos ? "s " : " ") + names + ")";
    };
    const std::string wag = by_wag.count(true) && by_wag.count(false)
                                ? "The mean RMS error is " + range(true) +
                                      " with the wag in the null space " + cases(true) + ", " +
                                      range(false) + " without it " + cases(false) + "."
                                : "";
    std::string squares;  // "cases III and V"
    for (const char* c : {"III", "V"}) {
      if (rows.count(c) && papers(c)) squares += std::string(squares.empty() ? "" : " and ") + c;
    }
    if (!squares.empty()) {
      squares = ", with the paper's published values for case" +
                std::string(squares.size() > 3 ? "s " : " ") + squares + " (squares)";
    }
    md << words.Fill("fig12", {{"wag", wag}, {"papers", squares}});
  }
  if (!not_the_papers.empty()) {
    std::string cases;
    for (const auto& [name, why] : not_the_papers) {
      cases += (cases.empty() ? "" : "; ") + std::string("case ") + name + " (" + why + ")";
      std::fprintf(stderr,
                   "report: case %s is not the paper's experiment (%s): no paper figures beside "
                   "it\n",
                   name.c_str(), why.c_str());
    }
    md << words.Fill("not_the_papers", {{"cases", cases}});
  }
  {
    // the cases of the results that are not the paper's: in the table, not in the figures
    std::string others;
    for (const auto& entry : rows) {  // (sorted by name)
      if (std::find(std::begin(kCases), std::end(kCases), entry.first) == std::end(kCases))
        others += (others.empty() ? "" : ", ") + entry.first;
    }
    if (!others.empty()) {
      md << words.Fill("other_cases", {{"cases", others}, {"dir", dir.string()}});
      std::fprintf(stderr,
                   "report: case(s) %s are not the paper's: in the table only (tools/figures.py "
                   "--run draws a run's figures)\n",
                   others.c_str());
    }
  }
  {
    // the paper's cases whose first repetition wrote no time series: no figures of them, said so
    std::string without;
    for (const char* c : kCases) {
      const fs::path run = dir / CaseDirectoryName(c) / RepDirectoryName(0);
      if (fs::exists(run / "summary.json") && !HasTimeseries(run.string()))
        without += (without.empty() ? "" : ", ") + std::string(c);
    }
    if (!without.empty()) {
      md << words.Fill("no_timeseries", {{"cases", without}});
      std::fprintf(stderr,
                   "report: the first repetition of case(s) %s wrote no time series "
                   "(--no-timeseries): no figures of them but Fig. 12\n",
                   without.c_str());
    }
  }
  if (drawn("whiteboard_cases.png")) md << words.Fill("whiteboards");
  if (drawn("fig11_radial_error.png")) md << words.Fill("fig11_radial");
  if (!paper_rows.empty()) md << words.Fill("paper_figures", {{"paper_table", paper_rows}});
  for (const char* c : kCases) {
    const std::string base = std::string("figures/case_") + c;
    const std::string name = std::string("case_") + c;
    if (!drawn(name + "_joints.png")) continue;
    const std::map<std::string, std::string> values{
        {"case", c}, {"tasks", levels_of[c]}, {"base", base}};
    md << words.Fill("case_joints", values);
    if (drawn(name + "_torques.png")) md << words.Fill("case_torques", values);
    if (drawn(name + "_pushes.png")) md << words.Fill("case_sheet", values);
    std::string pushes = PushRows(dir / CaseDirectoryName(c) / RepDirectoryName(0));
    if (!pushes.empty()) {
      pushes.pop_back();
      md << words.Fill("case_pushes", {{"push_table", pushes}});
    }
    md << words.Fill("case_path", values);
  }
  if (drawn("voigt_vs_maxwell.png")) md << words.Fill("voigt_vs_maxwell");
  if (drawn("kd_under_the_wag.png")) md << words.Fill("kd_under_the_wag");
  if (fs::is_directory(dir / "human")) {  // the main job's hands (scenarios/human)
    std::string rows = ContactRows(dir / "human");
    if (!rows.empty()) {
      rows.pop_back();
      md << words.Fill("contacts", {{"contact_table", rows}});
      if (drawn("hand_force.png")) md << words.Fill("contacts_figure");
    }
  }
  if (fs::exists(dir / "ablation" / "ablation.md")) {  // tools/ablation.sh DIR/ablation
    std::ifstream in(dir / "ablation" / "ablation.md");
    std::stringstream ablation;
    ablation << in.rdbuf();
    std::string rows = ablation.str();
    while (!rows.empty() && rows.back() == '\n') rows.pop_back();
    md << words.Fill("ablation", {{"ablation_table", rows}});
  }
  if (!frames.empty()) md << words.Fill("frames", {{"renders", renders_dir}});
  // in place: the figures, then the report
  CommitAtomicDirectory(staging.string(), figures.string());
  const std::string path = (dir / "report.md").string();
  WriteFileAtomic(path, md.str());
  return path;
}

}  // namespace sim
