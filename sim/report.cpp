#include "sim/report.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <map>
#include <nlohmann/json.hpp>
#include <sstream>
#include <stdexcept>

#include "sim/batch.h"
#include "sim/results.h"
#include "sim/whiteboard.h"

namespace fs = std::filesystem;

namespace sim {
namespace {

const char* kCases[] = {"I", "II", "III", "IV", "V", "VI"};

// the paper's Fig. 12 (real robot), m
const std::map<std::string, std::string> kPaper = {
    {"III", "2.81e-5 (2.73e-5 – 2.93e-5)"}, {"V", "4.61e-5 (4.48e-5 – 4.67e-5)"}};

const std::map<std::string, std::string> kTasks = {
    {"I", "circle"},
    {"II", "circle, joint-1 wag"},
    {"III", "circle, Voigt"},
    {"IV", "circle, Maxwell"},
    {"V", "circle, wag, Voigt"},
    {"VI", "circle, wag, Maxwell"}};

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
    for (size_t i = 0; i < header.size() && std::getline(ls, cell, ','); ++i) row[header[i]] = cell;
    rows[row["case"]] = row;
  }
  return rows;
}

std::string Sci(const std::string& value) {
  char buf[32];
  std::snprintf(buf, sizeof(buf), "%.3g", std::strtod(value.c_str(), nullptr));
  return buf;
}

// The per-push figures of one run (SPEC section 7) as a Markdown table; empty without pushes.
std::string PushTable(const fs::path& run) {
  if (!fs::exists(run / "summary.json")) return "";
  const nlohmann::json summary = ReadJson((run / "summary.json").string());
  if (!summary.contains("pushes") || summary["pushes"].empty()) return "";
  auto text = [](double v) {
    char buf[32];
    std::snprintf(buf, sizeof(buf), "%.3g", v);
    return std::string(buf);
  };
  // a figure the run did not reach (it failed before the push settled) is a dash
  auto g = [&](const nlohmann::json& p, const char* key, double scale = 1.0) {
    return p.contains(key) && p[key].is_number() ? text(scale * p[key].get<double>()) : std::string("—");
  };
  std::ostringstream md;
  md << "| push | start | body | peak true τ_ext | observer error | peak displacement | before the "
        "next push | predicted \\|P ∫τ/Cd\\| | plastic_ratio | ringing_ratio |\n"
        "|---|---|---|---|---|---|---|---|---|---|\n";
  int k = 0;
  for (const auto& p : summary["pushes"]) {
    std::string peak = "—";  // on the joint the push torques most
    if (p.contains("peak_tau_ext_true_nm") && p["peak_tau_ext_true_nm"].is_array()) {
      double largest = 0.0;
      for (const auto& v : p["peak_tau_ext_true_nm"]) {
        if (v.is_number()) largest = std::max(largest, std::abs(v.get<double>()));
      }
      peak = text(largest);
    }
    md << "| " << ++k << " | " << g(p, "start_s") << " s | " << p.value("body", std::string("—"))
       << " | " << peak << " N·m | " << g(p, "observer_rms_error_fraction", 100.0) << " % | "
       << g(p, "peak_displacement_rad") << " rad | " << g(p, "settled_displacement_rad") << " rad | "
       << g(p, "predicted_plastic_offset_rad") << " rad | " << g(p, "plastic_ratio") << " | "
       << g(p, "ringing_ratio") << " |\n";
  }
  return md.str();
}

}  // namespace

std::string WriteReport(const std::string& results_dir, const std::string& renders_dir) {
  const fs::path dir(results_dir);
  if (!fs::is_directory(dir)) throw std::runtime_error(results_dir + ": no such results directory");
  WriteBatchSummary(results_dir);
  fs::create_directories(dir / "figures");

  // the whiteboards of all cases, overlaid (first repetition of each)
  std::vector<InkTrail> inks;
  std::vector<std::string> drawn;
  nlohmann::json first;
  for (const char* c : kCases) {
    const fs::path run = dir / (std::string("case_") + c) / "rep_00";
    if (!fs::exists(run / "timeseries.csv")) continue;
    const nlohmann::json summary = ReadJson((run / "summary.json").string());
    if (first.is_null()) first = summary;
    inks.push_back(InkFromTimeseries((run / "timeseries.csv").string(), summary["board_z_m"].get<double>()));
    drawn.push_back(c);
  }
  if (!first.is_null()) {
    std::vector<InkLayer> layers;
    for (size_t i = 0; i < inks.size(); ++i) layers.push_back({&inks[i], InkColour(drawn[i])});
    const auto& cc = first["circle_center_m"];
    const Eigen::Vector3d center(cc[0].get<double>(), cc[1].get<double>(), cc[2].get<double>());
    BoardView view;
    view.center = center.head<2>();
    WritePng((dir / "figures" / "whiteboard_cases.png").string(),
             DrawWhiteboard(view, center, first["circle_radius_m"].get<double>(), layers));
  }

  // the plots
  // Debian's interpreter, where python3-matplotlib is installed (not a python3 earlier on PATH)
  const std::string python = fs::exists("/usr/bin/python3") ? "/usr/bin/python3" : "python3";
  const std::string command = python + " '" + TESTBED_TOOLS_DIR + "/figures.py' '" + dir.string() + "'";
  if (std::system(command.c_str()) != 0) {
    throw std::runtime_error("the plotting step failed (" + command +
                             "); it needs python3-matplotlib, which tools/setup.sh installs");
  }

  // the report
  const auto rows = ReadSummaryCsv(dir / "summary.csv");
  std::ostringstream md;
  md << "# Null-space compliance testbed: the paper's cases\n\n"
     << "Results in `" << dir.string() << "`, made by testbed " << TESTBED_VERSION
     << ". Each case ran " << (rows.empty() ? 0 : std::stoi(rows.begin()->second.at("reps")))
     << " repetitions (seeded: sensor noise, push times, sizes and directions differ). Figures per "
        "case are of its first repetition.\n\n"
     << "## Figures of every case\n\n"
     << "RMS circle error: the root mean square over the run of |p(q) − p_d(t)|, with p from the "
        "measured joint positions (the paper's \"least-squares error\", Fig. 12), in metres: mean "
        "(min – max) over the repetitions. The paper's values are measurements on the real robot, "
        "shown for comparison only.\n\n"
     << "| case | tasks | RMS circle error | paper (Fig. 12) | max error | observer error, worst push | "
        "largest servo torque / limit | runs ok |\n|---|---|---|---|---|---|---|---|\n";
  for (const auto& entry : rows) {
    const std::string& name = entry.first;
    const auto& r = entry.second;
    auto get = [&](const std::string& key) { return r.count(key) ? Sci(r.at(key)) : std::string("—"); };
    const std::string obs = r.count("max_observer_rms_error_fraction_max") &&
                                    std::strtod(r.at("max_observer_rms_error_fraction_max").c_str(), nullptr) > 0
                                ? get("max_observer_rms_error_fraction_max")
                                : "—";
    md << "| " << name << " | " << (kTasks.count(name) ? kTasks.at(name) : "") << " | "
       << get("circle_error_rms_m_mean") << " (" << get("circle_error_rms_m_min") << " – "
       << get("circle_error_rms_m_max") << ") | " << (kPaper.count(name) ? kPaper.at(name) : "—")
       << " | " << get("circle_error_max_m_max") << " | " << obs << " | "
       << get("max_torque_ratio_max") << " | "
       << std::stoi(r.at("reps")) - std::stoi(r.at("failed")) << " / " << r.at("reps") << " |\n";
  }
  md << "\n![Fig. 12](figures/fig12_circle_error.png)\n\n"
     << "**Fig. 12.** The RMS circle error of each case over its repetitions (dots: mean, bars: min "
        "to max), on a log scale, with the paper's published values for cases III and V (squares). "
        "The error grows once the wag runs in the null space (cases II, V, VI).\n\n"
     << "## The whiteboard (Fig. 11)\n\n"
     << "![whiteboards](figures/whiteboard_cases.png)\n\n"
     << "**Fig. 11.** What the pen drew in each case (black: case I, blue: the two-level cases "
        "II–IV, red: the three-level cases V, VI), over the desired circle in thin grey, seen from "
        "above; one pixel is 0.5 mm. At this scale the drawings lie on the circle: the errors are "
        "micrometres. Each run's own drawing is `case_<c>/rep_<k>/whiteboard.png`.\n\n";
  for (const char* c : kCases) {
    const std::string base = std::string("figures/case_") + c;
    if (!fs::exists(dir / (base + "_joints.png"))) continue;
    md << "## Case " << c << " (" << kTasks.at(c) << ")\n\n"
       << "![joints](" << base << "_joints.png)\n\n"
       << "**Joint positions** over the run (Figs. 5a–10b); pushes shaded.\n\n";
    if (fs::exists(dir / (base + "_torques.png"))) {
      md << "![torques](" << base << "_torques.png)\n\n"
         << "**External joint torques** (Figs. 7a–10a): the momentum observer's estimate (dashed) "
            "against the true torque of the scripted pushes, J^T F (solid), for the joints a push "
            "reaches; pushes shaded.\n\n";
    }
    const std::string pushes = PushTable(dir / (std::string("case_") + c) / "rep_00");
    if (!pushes.empty()) {
      md << "**Per push** (first repetition): the peak true external joint torque, the observer's "
            "RMS error during the push against its peak, the displacement against the same run "
            "without pushes (peak, and just before the next push: the schedule leaves 1–4 s, too "
            "little to settle), the offset the law predicts, their ratio and how much the law "
            "rings (peak displacement / displacement before the next push).\n\n"
         << pushes << "\n";
    }
    md << "![path](" << base << "_path.png) ![error](" << base << "_error.png)\n\n"
       << "**Tip path** in the X–Y plane against the desired circle (Figs. 5b, 6b), and the "
          "**circle error** over time.\n\n";
  }
  if (fs::exists(dir / "figures" / "voigt_vs_maxwell.png")) {
    md << "## Voigt against Maxwell\n\n![voigt vs maxwell](figures/voigt_vs_maxwell.png)\n\n"
       << "**The same push under each law** (isolated push, circle + compliance): the joint's "
          "displacement against the same run without the push. The Voigt law yields and springs "
          "back (elastic); the Maxwell law yields, rings (the paper's coefficients give a damping "
          "ratio of about 0.12) and keeps an offset of about (1/Cd)∫τ dt (plastic).\n\n";
  }
  if (fs::exists(dir / "figures" / "kd_under_the_wag.png")) {
    md << "![kd under the wag](figures/kd_under_the_wag.png)\n\n"
       << "**One push under the wag** (three levels, as in cases V and VI; sweep over the laws' "
          "Kd, ten repetitions each): the settled offset against the law's prediction "
          "|P (1/Cd)∫τ dt|. The null space left to the law turns with the wagging joint 1; with "
          "the paper's Kd = 100 the laws settle slower than it turns (Maxwell rings at a damping "
          "ratio of 0.12, Voigt returns over Cd/Kd = 0.6 s), and the settled figure scatters. "
          "From Kd = 800 on, Voigt returns (below 0.1, green band) and Maxwell keeps its "
          "predicted offset (0.8 to 1.2, purple band).\n\n";
  }
  if (!renders_dir.empty() && fs::is_directory(renders_dir)) {
    md << "## Frames\n\nRendered image sequences: `" << renders_dir
       << "/case_<c>/<camera>/frame_NNNNN.png`.\n";
  }
  const std::string path = (dir / "report.md").string();
  WriteFileAtomic(path, md.str());
  return path;
}

}  // namespace sim
