#include "sim/app/gate.h"

#include <yaml-cpp/yaml.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <map>
#include <optional>
#include <sstream>
#include <vector>

#include "sim/app/set_up.h"
#include "sim/app/tables.h"
#include "sim/experiment/figures.h"
#include "sim/experiment/results.h"
#include "sim/experiment/run_summary.h"
#include "sim/experiment/yaml_reader.h"
#include "sim/files/atomic.h"

namespace fs = std::filesystem;

namespace sim {
namespace {

// A watched figure. `mean`: the mean over the repetitions, worse when it leaves
// value +/- tolerance either way (a figure that collapses is as suspect as one that grows; an
// improvement is taken in with --update, deliberately). `each`: a bound every run must keep.
struct Watch {
  std::string figure, statistic = "mean";
  double value = 0.0, tolerance = 0.0;
  double spread = 0.0;  // mean: the standard deviation over the repetitions it was measured from
  int reps = 0;         // ... and how many there were
};

// The figures watched by default. Means only, of figures whose spread over repetitions is small
// against their value: no largest-over-runs (it grows with the number of runs), no ratio of two
// small numbers (the plastic ratio under the wag scatters from 0.2 to 7). The tolerance of a
// mean is max(kSpreads x its spread, relative x value, floor): with 4 standard deviations a
// mean over 2 repetitions leaves it by chance once in 10^8.
struct DefaultWatch {
  const char* figure;
  const char* statistic;
  double relative, floor;  // mean: the smallest tolerance; each: the bound
};
constexpr double kSpreads = 4.0;
// a mean whose spread over repetitions is more than this fraction of it is not watched (its band
// would be wider than 40 % of it: case I's radial error, a micrometre of noise)
constexpr double kWellConditioned = 0.1;
constexpr DefaultWatch kDefaults[] = {
    {"circle_error_rms_m", "mean", 0.05, 1e-7},
    {"circle_error_max_m", "mean", 0.05, 5e-7},
    {"radial_error_rms_m", "mean", 0.05, 1e-7},
    {"observer_rms_error_run_nm", "mean", 0.05, 0.005},
    {"max_observer_rms_error_fraction", "mean", 0.05, 0.002},
    {"max_torque_ratio", "mean", 0.05, 0.005},
    {"max_velocity_ratio", "each", 0.0, 0.95},          // the commands' speed margin
    {"max_measured_velocity_ratio", "each", 0.0, 1.0},  // the true joint speeds
};

using SetUp = ScenarioValues;  // (set_up.h)

// where the runs' set-up differs from a recorded one: the first key with both values, and how
// many more ("" where they agree). A key the record lacks is not compared: the record was made
// before the testbed had it.
std::string Difference(const SetUp& runs, const SetUp& baseline,
                       const std::string& recorded_by = "the baseline") {
  std::vector<std::string> keys;
  for (const auto& [key, value] : runs) {
    const auto b = baseline.find(key);
    if (b != baseline.end() && b->second != value) keys.push_back(key);
  }
  for (const auto& [key, value] : baseline) {
    if (!runs.count(key)) keys.push_back(key);
  }
  if (keys.empty()) return "";
  std::sort(keys.begin(), keys.end());
  const auto shown = [](const SetUp& s, const std::string& key) {
    const auto it = s.find(key);
    return it == s.end() ? std::string("(none)") : it->second;
  };
  std::string text = keys.front() + " " + shown(runs, keys.front()) + " (" + recorded_by + ": " +
                     shown(baseline, keys.front()) + ")";
  if (keys.size() > 1) text += " and " + std::to_string(keys.size() - 1) + " more key(s)";
  return text;
}

using CaseRuns = std::map<std::string, std::vector<RunSummary>>;
// in the order of the runs (none for a run that stopped before it wrote its scenario: a crash's
// record, which fails its case)
using CaseSetUps = std::map<std::string, std::vector<std::optional<SetUp>>>;

CaseRuns ReadResults(const std::string& dir, CaseSetUps* setups) {
  try {
    CheckResultsFolder(dir);
  } catch (const std::runtime_error& e) {
    throw GateError(e.what());
  }
  CaseRuns cases;
  for (const RunLocation& run : FindRuns(dir)) {
    try {
      cases[run.case_name].push_back(ReadRunSummaryAt(run));
    } catch (const std::runtime_error& e) {
      throw GateError(e.what());
    }
    const fs::path scenario = run.dir / "scenario.yaml";
    if (!fs::exists(scenario) && !cases[run.case_name].back().ok()) {
      (*setups)[run.case_name].push_back(std::nullopt);
      continue;
    }
    if (!fs::exists(scenario)) throw GateError(run.dir.string() + ": no scenario.yaml");
    try {
      (*setups)[run.case_name].push_back(SetUpOf(YAML::LoadFile(scenario.string())));
    } catch (const YAML::Exception& e) {
      throw GateError(scenario.string() + ": cannot read the run's scenario (" + e.msg +
                      "): its set-up is compared with the baseline's");
    }
  }
  if (cases.empty() && IsSweepResults(dir)) {
    throw GateError(dir + ": a sweep's results (sweep.yaml): the gate judges one batch's; check " +
                    "each point (" + (fs::path(dir) / PointDirectoryName(0)).string() + ", ...)");
  }
  if (cases.empty()) throw GateError(dir + ": no results (no case_*/rep_*/summary.json)");
  return cases;
}

std::vector<const RunSummary*> Pointers(const std::vector<RunSummary>& runs) {
  std::vector<const RunSummary*> all;
  for (const RunSummary& r : runs) all.push_back(&r);
  return all;
}

// the figure's standard deviation over the runs (0 for fewer than two)
double StandardDeviation(const std::vector<RunSummary>& runs, const std::string& figure) {
  const Spread s = SpreadOf(Pointers(runs), figure);
  if (s.count < 2) return 0.0;
  double sum2 = 0.0;
  for (const RunSummary& r : runs) {
    if (const std::optional<double> v = r.Number(figure)) sum2 += (*v - s.mean) * (*v - s.mean);
  }
  return std::sqrt(sum2 / (s.count - 1));
}

// a baseline: per case its watched figures, and how long its runs simulated and on what set-up
// (where it says)
struct Baseline {
  std::map<std::string, std::vector<Watch>> cases;
  std::map<std::string, double> duration_s;
  std::map<std::string, SetUp> setup;
};

Baseline ReadBaseline(const std::string& path) {
  if (!fs::is_regular_file(path)) throw GateError(path + ": no such baseline file");
  YAML::Node root;
  try {
    root = YAML::LoadFile(path);
  } catch (const YAML::Exception& e) {
    throw GateError(path + ": cannot read the baseline: " + e.msg);
  }
  if (!root.IsMap() || !root["cases"] || !root["cases"].IsMap())
    throw GateError(path + ": expected a 'cases' mapping");
  Baseline baseline;
  for (const auto& c : root["cases"]) {
    const std::string name = c.first.as<std::string>();
    // a gate that watches nothing would pass whatever the runs did
    if (!c.second.IsMap() || c.second.size() == 0) {
      throw GateError(path + ":" + std::to_string(c.second.Mark().line + 1) + ": case '" + name +
                      "': expected a mapping of the figures it watches ({figure: {value, "
                      "tolerance}}), got " +
                      (c.second.IsMap() ? std::string("none") : "'" + FlowText(c.second) + "'"));
    }
    for (const auto& f : c.second) {
      Watch w;
      w.figure = f.first.as<std::string>();
      const std::string where = path + ":" + std::to_string(f.second.Mark().line + 1) + ": '" +
                                name + "." + w.figure + "'";
      try {
        w.value = f.second["value"].as<double>();
        w.tolerance = f.second["tolerance"].as<double>();
        w.statistic = f.second["statistic"] ? f.second["statistic"].as<std::string>() : "mean";
        if (f.second["spread"]) w.spread = f.second["spread"].as<double>();
        if (f.second["reps"]) w.reps = f.second["reps"].as<int>();
      } catch (const YAML::Exception&) {
        throw GateError(where +
                        ": expected {statistic, value: number, tolerance: number, spread, reps}");
      }
      if (w.statistic != "mean" && w.statistic != "each") {
        throw GateError(where +
                        ": statistic must be mean (over the repetitions) or each (a bound)");
      }
      if (!(w.tolerance >= 0.0)) throw GateError(where + ": tolerance must be >= 0");
      baseline.cases[name].push_back(w);
    }
  }
  for (const auto& c : root["measured"] ? root["measured"] : YAML::Node()) {
    const std::string name = c.first.as<std::string>();
    try {
      baseline.duration_s[name] = c.second["duration_s"].as<double>();
      if (const YAML::Node setup = c.second["setup"]) {
        if (!setup.IsMap()) throw YAML::Exception(setup.Mark(), "not a mapping");
        SetUp& recorded = baseline.setup[name];
        for (const auto& entry : setup)
          recorded[entry.first.as<std::string>()] = FlowText(entry.second);
      }
    } catch (const YAML::Exception&) {
      throw GateError(path + ":" + std::to_string(c.second.Mark().line + 1) + ": 'measured." +
                      name + "': expected {duration_s: seconds, setup: {key: value, ...}}");
    }
  }
  if (baseline.cases.empty()) {
    throw GateError(path + ": 'cases' watches no case; a gate needs at least one figure");
  }
  return baseline;
}

std::string Xml(const std::string& s) {
  std::string out;
  for (char c : s) {
    switch (c) {
      case '<':
        out += "&lt;";
        break;
      case '>':
        out += "&gt;";
        break;
      case '&':
        out += "&amp;";
        break;
      case '"':
        out += "&quot;";
        break;
      default:
        out += c;
    }
  }
  return out;
}

std::string Format(double v) {
  char buf[32];
  std::snprintf(buf, sizeof(buf), "%.4g", v);
  return buf;
}

// what a baseline may not be measured from: a run that stopped or did not track its path, or
// results without a case the baseline has (the update would drop it); the baseline is left as is
void RefuseToUpdateFrom(const GateOptions& o, const CaseRuns& cases, const CaseSetUps& setups) {
  const std::string kept = "; " + o.baseline + " is left as it was";
  // (the baseline records one set-up a case: its runs must share it)
  for (const auto& [name, runs] : cases) {
    const std::vector<std::optional<SetUp>>& each = setups.at(name);
    for (std::size_t i = 1; i < each.size(); ++i) {
      if (!each[i] || !each.front()) continue;  // (a crash: refused below)
      const std::string difference =
          Difference(*each[i], *each.front(), RepDirectoryName(runs.front().rep));
      if (difference.empty()) continue;
      throw GateError(o.results_dir + ": " + CaseDirectoryName(name) + "/" +
                      RepDirectoryName(runs[i].rep) + " ran on another set-up than " +
                      RepDirectoryName(runs.front().rep) + ": " + difference +
                      ": a baseline is measured from runs of one set-up" + kept);
    }
  }
  for (const auto& [name, runs] : cases) {
    for (const RunSummary& r : runs) {
      if (r.ok() && r.tracked()) continue;
      throw GateError(o.results_dir + ": " + CaseDirectoryName(name) + "/" +
                      RepDirectoryName(r.rep) + ": " + (r.ok() ? r.tracking : r.status) +
                      ": a baseline is measured from runs that finished ok and tracked their path" +
                      kept);
    }
  }
  if (!fs::exists(o.baseline)) return;
  Baseline last;
  try {
    last = ReadBaseline(o.baseline);
  } catch (const GateError&) {
    return;  // a baseline that cannot be read is replaced
  }
  std::string dropped;
  for (const auto& [name, watches] : last.cases) {
    if (!cases.count(name)) dropped += (dropped.empty() ? "" : ", ") + name;
  }
  if (!dropped.empty()) {
    throw GateError(o.results_dir + ": the baseline's case(s) " + dropped +
                    " have no results here, and an update would drop them from it (run every " +
                    "case of the baseline, or remove the file to start a new one)" + kept);
  }
  // a baseline of one set-up (the ideal robot, a profile's) is not overwritten with another's,
  // unless the set-up was meant to change (--new-setup)
  if (o.new_setup) return;
  for (const auto& [name, recorded] : last.setup) {
    if (!setups.count(name)) continue;
    const std::string difference = Difference(*setups.at(name).front(), recorded);
    if (difference.empty()) continue;
    throw GateError(o.results_dir + ": " + CaseDirectoryName(name) + "/" +
                    RepDirectoryName(cases.at(name).front().rep) +
                    " ran on another set-up than the baseline " + o.baseline +
                    " was measured on: " + difference +
                    ": an update would put another set-up's figures in its place (write that " +
                    "baseline to a file of its own; where the set-up itself was meant to change, "
                    "--update --new-setup)" +
                    kept);
  }
}

int Update(const GateOptions& o, const CaseRuns& cases, const CaseSetUps& setups,
           std::string* report) {
  RefuseToUpdateFrom(o, cases, setups);
  YAML::Emitter e;
  e.SetDoublePrecision(6);
  e << YAML::Comment(
      "Regression baseline of the testbed (testbed check --update). Per case and figure: mean,\n"
      "the mean over the repetitions (value), its standard deviation over the `reps` it was\n"
      "measured from (spread) and the tolerance derived from it (max(4 spread, 5 % of the\n"
      "value, a floor)): worse when the mean leaves value +/- tolerance; each, a bound every run\n"
      "must keep (worse when a run's figure is above value + tolerance).");
  e << YAML::BeginMap << YAML::Key << "cases" << YAML::Value << YAML::BeginMap;
  int fewest = 1 << 30;
  std::string skipped;
  for (const auto& [name, runs] : cases) {
    e << YAML::Key << name << YAML::Value << YAML::BeginMap;
    for (const DefaultWatch& d : kDefaults) {
      const Spread s = SpreadOf(Pointers(runs), d.figure);
      if (s.count == 0) continue;
      if (std::string(d.figure) == "max_observer_rms_error_fraction" && s.max == 0.0)
        continue;  // pushes of no force (a run without pushes has none: count 0)
      const double spread = StandardDeviation(runs, d.figure);
      if (std::string(d.statistic) == "mean" && spread > kWellConditioned * std::abs(s.mean)) {
        skipped += " " + name + "." + d.figure;
        continue;
      }
      e << YAML::Key << d.figure << YAML::Value << YAML::Flow << YAML::BeginMap << YAML::Key
        << "statistic" << YAML::Value << d.statistic;
      if (std::string(d.statistic) == "each") {
        e << YAML::Key << "value" << YAML::Value << d.floor << YAML::Key << "tolerance"
          << YAML::Value << 1e-9;
      } else {
        const double tolerance =
            std::max({kSpreads * spread, d.relative * std::abs(s.mean), d.floor});
        e << YAML::Key << "value" << YAML::Value << s.mean << YAML::Key << "tolerance"
          << YAML::Value << tolerance << YAML::Key << "spread" << YAML::Value << spread << YAML::Key
          << "reps" << YAML::Value << s.count;
        fewest = std::min(fewest, s.count);
      }
      e << YAML::EndMap;
    }
    e << YAML::EndMap;
  }
  e << YAML::EndMap;
  // what the figures were measured from: a check of runs of another length or set-up is refused
  e << YAML::Key << "measured" << YAML::Value << YAML::BeginMap;
  std::map<SetUp, std::string> written;  // a set-up written once, its anchor named by the case
  for (const auto& [name, runs] : cases) {
    const SetUp& setup = *setups.at(name).front();
    e << YAML::Key << name << YAML::Value << YAML::BeginMap << YAML::Key << "duration_s"
      << YAML::Value << runs.front().duration_s << YAML::Key << "setup" << YAML::Value;
    if (const auto same = written.find(setup); same != written.end()) {
      e << YAML::Alias(same->second) << YAML::EndMap;
      continue;
    }
    written[setup] = "setup_" + name;
    e << YAML::Anchor("setup_" + name) << YAML::BeginMap;
    for (const auto& [key, text] : setup) {
      const YAML::Node value = YAML::Load(text);
      e << YAML::Key << key << YAML::Value;
      if (!value.IsScalar()) e << YAML::Flow;
      e << value;
    }
    e << YAML::EndMap << YAML::EndMap;
  }
  e << YAML::EndMap << YAML::EndMap;
  WriteFileAtomic(o.baseline, std::string(e.c_str()) + "\n");
  *report = "baseline " + o.baseline + " rewritten from " + o.results_dir + " (" +
            std::to_string(cases.size()) + " cases)\n";
  if (!skipped.empty())
    *report += "not watched (spread over the repetitions above 10 % of the mean):" + skipped + "\n";
  if (fewest < 5) {
    *report += "note: a case had " + std::to_string(fewest) +
               " repetition(s); measure a baseline's spreads from 10 (--reps 10)\n";
  }
  return 0;
}

std::string JunitPath(const GateOptions& o) {
  return o.junit.empty() ? (fs::path(o.results_dir) / "junit.xml").string() : o.junit;
}

int Check(const GateOptions& o, std::string* report) {
  CaseSetUps setups;
  const CaseRuns cases = ReadResults(o.results_dir, &setups);
  if (o.update) return Update(o, cases, setups, report);
  const auto baseline = ReadBaseline(o.baseline);

  std::ostringstream table, junit;
  char line[256];
  std::snprintf(line, sizeof(line), "%-8s %-34s %-5s %12s %12s %12s  %s\n", "case", "figure",
                "stat", "baseline", "current", "tolerance", "result");
  table << line;
  int failed_cases = 0;
  junit << "<?xml version=\"1.0\" encoding=\"UTF-8\"?>\n";
  std::ostringstream cases_xml;
  // (every case the results lack, named at once)
  std::string missing;
  for (const auto& entry : baseline.cases) {
    if (!cases.count(entry.first)) missing += (missing.empty() ? "" : ", ") + entry.first;
  }
  if (missing.find(',') != std::string::npos) {
    throw GateError(
        o.results_dir + ": cases " + missing + " of the baseline " + o.baseline +
        " have no results (no case_<c>/rep_*/summary.json); give a baseline of the cases "
        "the results hold");
  }
  for (const auto& [name, watches] : baseline.cases) {
    auto it = cases.find(name);
    if (it == cases.end()) {
      throw GateError(o.results_dir + ": case " + name + " of the baseline " + o.baseline +
                      " has no results (no case_" + name + "/rep_*/summary.json)");
    }
    const auto& runs = it->second;
    if (const auto d = baseline.duration_s.find(name); d != baseline.duration_s.end()) {
      for (const RunSummary& r : runs) {
        if (!r.ok() || std::abs(r.duration_s - d->second) <= 1e-9 * std::max(1.0, d->second))
          continue;
        throw GateError(o.results_dir + ": " + CaseDirectoryName(name) + "/" +
                        RepDirectoryName(r.rep) + " simulated " + Format(r.duration_s) +
                        " s, and the baseline " + o.baseline + " was measured from runs of " +
                        Format(d->second) + " s: not comparable (run the case for as long)");
      }
    }
    if (const auto recorded = baseline.setup.find(name); recorded != baseline.setup.end()) {
      for (std::size_t i = 0; i < runs.size(); ++i) {
        if (!setups.at(name)[i]) continue;  // (a crash: its case fails below)
        const std::string difference = Difference(*setups.at(name)[i], recorded->second);
        if (difference.empty()) continue;
        throw GateError(o.results_dir + ": " + CaseDirectoryName(name) + "/" +
                        RepDirectoryName(runs[i].rep) + " ran on another set-up than the " +
                        "baseline " + o.baseline + " was measured on: " + difference +
                        ": not comparable (a profile, a --set of the robot's keys or changed "
                        "defaults; check them against a baseline measured on their set-up, or, "
                        "where the set-up itself was meant to change, measure this one again "
                        "with --update --new-setup)");
      }
    }
    std::vector<std::string> failures;
    int not_ok = 0, untracked = 0;
    std::string first_not_ok, first_untracked;
    for (const RunSummary& r : runs) {
      if (!r.ok() && not_ok++ == 0) first_not_ok = RepDirectoryName(r.rep) + ": " + r.status;
      if (r.ok() && !r.tracked() && untracked++ == 0)
        first_untracked = RepDirectoryName(r.rep) + ": " + r.tracking;
    }
    if (not_ok > 0) {
      failures.push_back(std::to_string(not_ok) + " run(s) did not finish ok (" + first_not_ok +
                         ")");
    }
    if (untracked > 0) {
      failures.push_back(std::to_string(untracked) + " run(s) did not track their path (" +
                         first_untracked + ")");
    }
    for (const Watch& w : watches) {
      const Spread s = SpreadOf(Pointers(runs), w.figure);
      const bool found = s.count > 0;
      // each: the largest over the runs against the bound; mean: the mean against the band
      const double current = found ? (w.statistic == "each" ? s.max : s.mean) : NAN;
      const bool above = found && current > w.value + w.tolerance;
      const bool below = found && w.statistic == "mean" && current < w.value - w.tolerance;
      const char* verdict = !found ? "MISSING" : above ? "WORSE" : below ? "CHANGED (lower)" : "ok";
      std::snprintf(line, sizeof(line), "%-8s %-34s %-5s %12s %12s %12s  %s\n", name.c_str(),
                    w.figure.c_str(), w.statistic.c_str(), Format(w.value).c_str(),
                    found ? Format(current).c_str() : "missing", Format(w.tolerance).c_str(),
                    verdict);
      table << line;
      if (!found || above || below) {
        failures.push_back(
            w.figure + " (" + w.statistic + ") " +
            (found ? Format(current) : std::string("missing")) + " against " + Format(w.value) +
            " +/- " + Format(w.tolerance) +
            (below ? " (lower than the baseline: if the change is meant, testbed check --update; "
                     "runs of another set-up, e.g. another profile, are checked against their "
                     "own baseline)"
                   : ""));
      }
    }
    cases_xml << "    <testcase classname=\"testbed.regression\" name=\"case_" << Xml(name)
              << "\">";
    if (!failures.empty()) {
      ++failed_cases;
      std::string text;
      for (const std::string& f : failures) text += f + "\n";
      cases_xml << "\n      <failure message=\"" << Xml(failures.front()) << "\">" << Xml(text)
                << "</failure>\n    ";
      table << "case " << name << " is worse: " << failures.front() << "\n";
    }
    cases_xml << "</testcase>\n";
  }
  // the results' cases the baseline does not have: not judged, and said so
  std::string unjudged;
  int skipped = 0;
  for (const auto& [name, runs] : cases) {
    if (baseline.cases.count(name)) continue;
    unjudged += (unjudged.empty() ? "" : ", ") + name;
    ++skipped;
    cases_xml << "    <testcase classname=\"testbed.regression\" name=\"case_" << Xml(name)
              << "\">\n      <skipped message=\"no baseline for case " << Xml(name) << " in "
              << Xml(o.baseline) << "\"/>\n    </testcase>\n";
  }
  if (!unjudged.empty()) {
    table << "note: case(s) " << unjudged << " of the results have no baseline in " << o.baseline
          << ": not judged\n";
  }
  junit << "<testsuites>\n  <testsuite name=\"testbed regression\" tests=\""
        << baseline.cases.size() + skipped << "\" failures=\"" << failed_cases << "\" skipped=\""
        << skipped << "\">\n"
        << cases_xml.str() << "  </testsuite>\n</testsuites>\n";
  const std::string junit_path = JunitPath(o);
  WriteFileAtomic(junit_path, junit.str());
  table << (failed_cases ? std::to_string(failed_cases) + " case(s) worse than the baseline"
                         : std::string("all ") + std::to_string(baseline.cases.size()) +
                               " cases within the baseline")
        << "; JUnit: " << junit_path << "\n";
  *report = table.str();
  return failed_cases ? 1 : 0;
}

}  // namespace

int CheckRegression(const GateOptions& o, std::string* report) {
  try {
    return Check(o, report);
  } catch (const GateError& e) {
    // a gate that cannot judge says so in its JUnit too: the last one (a pass, maybe) must not
    // stand for this check
    // (its default place, in the results folder, only where that holds runs or a JUnit: not
    // into a folder given by mistake)
    const fs::path junit = JunitPath(o);
    bool runs_here = false;
    try {
      runs_here = fs::is_directory(o.results_dir) && !FindRuns(o.results_dir).empty();
    } catch (const std::exception&) {
    }
    const bool in_place = !o.junit.empty() || fs::exists(junit) || runs_here;
    if (!o.update && in_place &&
        fs::is_directory(junit.parent_path().empty() ? "." : junit.parent_path())) {
      try {
        WriteFileAtomic(junit.string(),
                        "<?xml version=\"1.0\" encoding=\"UTF-8\"?>\n<testsuites>\n  <testsuite "
                        "name=\"testbed regression\" tests=\"1\" errors=\"1\">\n    <testcase "
                        "classname=\"testbed.regression\" name=\"gate\">\n      <error message=\"" +
                            Xml(e.what()) + "\">" + Xml(e.what()) +
                            "</error>\n    </testcase>\n  </testsuite>\n</testsuites>\n");
      } catch (const std::exception&) {
      }
    }
    throw;
  }
}

}  // namespace sim
