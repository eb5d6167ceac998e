#include "sim/experiment/run_summary.h"

#include <cmath>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <stdexcept>

namespace sim {

using nlohmann::json;

const FigureInfo kFigures[] = {
    {"circle_error_rms_m", &RunFigures::circle_error_rms_m, false, "m",
     "RMS over the run of |p(q) - p_d(t)|, p from the measured q (the paper's least-squares "
     "error)"},
    {"circle_error_mean_m", &RunFigures::circle_error_mean_m, false, "m", "mean of the same"},
    {"circle_error_max_m", &RunFigures::circle_error_max_m, false, "m", "largest of the same"},
    {"radial_error_rms_m", &RunFigures::radial_error_rms_m, false, "m",
     "RMS horizontal deviation from the reference's path of the path the pen tip drew"},
    {"radial_error_max_m", &RunFigures::radial_error_max_m, false, "m", "largest of the same"},
    {"main_task_min_scale", &RunFigures::main_task_min_scale, false, "1",
     "smallest scale factor of the main task (1: never scaled)"},
    {"max_velocity_ratio", &RunFigures::max_velocity_ratio, false, "1",
     "largest |qd_cmd| / Table 1 speed"},
    {"max_measured_velocity_ratio", &RunFigures::max_measured_velocity_ratio, false, "1",
     "largest true |qd| / Table 1 speed"},
    {"max_torque_ratio", &RunFigures::max_torque_ratio, false, "1",
     "largest servo torque demanded / Table 1 torque (above 1 the run fails)"},
    {"min_range_margin_rad", &RunFigures::min_range_margin_rad, false, "rad",
     "smallest distance of a true joint position to its range's end"},
    {"min_command_range_margin_rad", &RunFigures::min_command_range_margin_rad, false, "rad",
     "smallest distance of a commanded joint position to its range's end"},
    {"acceleration_limited_periods", &RunFigures::acceleration_limited_periods, true, "periods",
     "control periods whose command was moved towards the new solution only as far as the "
     "acceleration limits allow"},
    {"acceleration_overridden_periods", &RunFigures::acceleration_overridden_periods, true,
     "periods", "periods where the main task alone needed more and was given priority over them"},
    {"observer_rms_error_run_nm", &RunFigures::observer_rms_error_run_nm, false, "N m",
     "RMS over the run of |tau_ext_hat - tau_ext_true|"},
    {"max_observer_rms_error_fraction", &RunFigures::max_observer_rms_error_fraction, false, "1",
     "worst push: the observer's RMS error during the push / the push's peak torque"},
    {"max_peak_displacement_rad", &RunFigures::max_peak_displacement_rad, false, "rad",
     "largest peak displacement of a push against the push-free run"},
    {"max_settled_displacement_rad", &RunFigures::max_settled_displacement_rad, false, "rad",
     "largest displacement just before the next push"},
    {"max_plastic_ratio", &RunFigures::max_plastic_ratio, false, "1",
     "largest settled displacement / the law's predicted plastic offset |P (1/Cd) int tau dt|"},
    {"law_final_displacement_rad", &RunFigures::law_final_displacement_rad, false, "rad",
     "largest |dq| of the compliance law's state at the run's end (Maxwell: the pushes' plastic "
     "offsets and any drift, e.g. from a torque offset; Voigt: near 0)"},
    {"push_tau_ext_hat_min_nm", &RunFigures::push_tau_ext_hat_min_nm, false, "N m",
     "smallest estimated external torque of any joint during the pushes"},
    {"push_tau_ext_hat_max_nm", &RunFigures::push_tau_ext_hat_max_nm, false, "N m",
     "largest of the same (the paper gives this range per case)"},
    {"response_delay_mean_s", &RunFigures::response_delay_mean_s, false, "s",
     "mean over the pushes that moved a joint 1 mrad from the push-free run of the time from "
     "their start until they did (null: none did)"},
    {"displacement_with_torque_fraction", &RunFigures::displacement_with_torque_fraction, false,
     "1",
     "pushes whose most loaded joint moves, at its extreme, in the direction of its true external "
     "torque"},
    {"settled_with_torque_fraction", &RunFigures::settled_with_torque_fraction, false, "1",
     "pushes whose most loaded joint stays, before the next push, displaced in that direction"},
    {"contact_peak_force_max_n", &RunFigures::contact_peak_force_max_n, false, "N",
     "largest peak force of the hands' contacts (summary.json `contacts` has each; null without "
     "hands)"},
    {"contact_hold_end_force_max_n", &RunFigures::contact_hold_end_force_max_n, false, "N",
     "largest force a holding hand still feels at the end of its hold"},
    {"contact_limit_ratio_max", &RunFigures::contact_limit_ratio_max, false, "1",
     "largest peak force over its ISO/TS 15066 limit (quasi-static for a press, transient for an "
     "impact; above 1: the limit is passed)"},
    {"board_contact_fraction", &RunFigures::board_contact_fraction, false, "1",
     "with the pen touching the board (board.contact): the share of periods its tip is in "
     "contact (null without board.contact)"},
    {"board_lift_offs", &RunFigures::board_lift_offs, true, "1",
     "times the tip left the board after first touching it (a gap in the line)"},
    {"board_normal_force_mean_n", &RunFigures::board_normal_force_mean_n, false, "N",
     "mean force of the tip's spring on the board while in contact (null if it never was)"},
};
const size_t kFigureCount = sizeof(kFigures) / sizeof(kFigures[0]);

namespace {

json PushJson(const PushRecord& p) {
  json j;
  j["start_s"] = p.start_s;
  j["duration_s"] = p.duration_s;
  j["body"] = p.body;
  j["peak_force_n"] = p.peak_force_n;
  j["peak_tau_ext_true_nm"] = p.peak_tau_ext_true_nm;
  j["peak_tau_ext_hat_nm"] = p.peak_tau_ext_hat_nm;
  j["observer_rms_error_nm"] = p.observer_rms_error_nm;
  j["observer_rms_error_fraction"] = p.observer_rms_error_fraction;
  j["ended"] = p.ended;
  if (p.displacement) {
    j["peak_displacement_rad"] = p.displacement->peak_rad;
    j["settled_displacement_rad"] = p.displacement->settled_rad;
    j["settled_offset_rad"] = p.displacement->settled_offset_rad;
    j["settle_time_s"] = p.displacement->settle_time_s;
  }
  j["tau_ext_hat_range_nm"] = {p.tau_ext_hat_min_nm, p.tau_ext_hat_max_nm};
  if (p.response) {
    j["loaded_joint"] = p.response->loaded_joint;
    j["loaded_peak_displacement_rad"] = p.response->peak_rad;
    j["loaded_settled_displacement_rad"] = p.response->settled_rad;
    j["response_delay_s"] = p.response->delay_s;
  }
  if (p.commanded) {
    j["commanded_offset_rad"] = p.commanded->offset_rad;
    j["commanded_ratio"] = p.commanded->ratio;
  }
  if (p.plastic) {
    j["predicted_plastic_offset_vector_rad"] = p.plastic->predicted_offset_vector_rad;
    j["predicted_plastic_offset_rad"] = p.plastic->predicted_offset_rad;
    j["plastic_ratio"] = p.plastic->plastic_ratio;
    j["ringing_ratio"] = p.plastic->ringing_ratio;
  }
  return j;
}

json ContactJson(const ContactRecord& c) {
  json j;
  j["kind"] = c.kind;
  j["body"] = c.body;
  j["region"] = c.region;
  j["start_s"] = c.start_s;
  j["reached"] = c.reached;
  j["peak_force_n"] = c.peak_force_n;
  j["peak_time_s"] = c.peak_time_s;
  j["max_penetration_m"] = c.max_penetration_m;
  if (c.kind == "press") {  // (an impact does not hold: its record has none of the hold's keys)
    j["hold_start_force_n"] = c.hold_start_force_n;
    j["hold_end_force_n"] = c.hold_end_force_n;
    j["decay_time_s"] = c.decay_time_s;
    j["returns"] = c.returns;
  }
  j["impulse_after_peak_n_s"] = c.impulse_after_peak_n_s;
  j["energy_returned_j"] = c.energy_returned_j;
  j["quasi_static_limit_n"] = c.quasi_static_limit_n;
  j["transient_limit_n"] = c.transient_limit_n;
  if (c.predicted) {
    j["predicted_kappa_m2"] = c.predicted->kappa_m2;
    j["predicted_decay_time_s"] = c.predicted->decay_time_s;
    j["predicted_hold_end_force_n"] = c.predicted->hold_end_force_n;
    j["predicted_returns"] = c.predicted->returns;
  }
  return j;
}

ContactRecord ReadContact(const json& j) {
  ContactRecord c;
  c.kind = j.at("kind").get<std::string>();
  c.body = j.at("body").get<std::string>();
  c.region = j.value("region", std::string());
  c.start_s = j.at("start_s").get<double>();
  c.reached = j.value("reached", false);
  c.returns = j.value("returns", 0);
  for (const auto& [key, field] :
       {std::pair{"peak_force_n", &c.peak_force_n}, std::pair{"peak_time_s", &c.peak_time_s},
        std::pair{"max_penetration_m", &c.max_penetration_m},
        std::pair{"hold_start_force_n", &c.hold_start_force_n},
        std::pair{"hold_end_force_n", &c.hold_end_force_n},
        std::pair{"decay_time_s", &c.decay_time_s},
        std::pair{"impulse_after_peak_n_s", &c.impulse_after_peak_n_s},
        std::pair{"energy_returned_j", &c.energy_returned_j},
        std::pair{"quasi_static_limit_n", &c.quasi_static_limit_n},
        std::pair{"transient_limit_n", &c.transient_limit_n}}) {
    *field = j.value(key, *field);
  }
  if (j.contains("predicted_kappa_m2")) {
    c.predicted = PredictedHold{
        j.at("predicted_kappa_m2").get<double>(), j.value("predicted_decay_time_s", -1.0),
        j.value("predicted_hold_end_force_n", 0.0), j.value("predicted_returns", 0)};
  }
  return c;
}

PushRecord ReadPush(const json& j) {
  PushRecord p;
  p.start_s = j.at("start_s").get<double>();
  p.duration_s = j.at("duration_s").get<double>();
  p.body = j.at("body").get<std::string>();
  p.peak_force_n = j.at("peak_force_n").get<double>();
  p.peak_tau_ext_true_nm = j.value("peak_tau_ext_true_nm", std::vector<double>{});
  p.peak_tau_ext_hat_nm = j.value("peak_tau_ext_hat_nm", std::vector<double>{});
  p.observer_rms_error_nm = j.at("observer_rms_error_nm").get<double>();
  p.observer_rms_error_fraction = j.at("observer_rms_error_fraction").get<double>();
  p.ended = j.value("ended", true);  // (an older testbed's record: every push ended)
  auto has = [&j](std::initializer_list<const char*> keys) {
    for (const char* k : keys) {
      if (!j.contains(k)) return false;
    }
    return true;
  };
  // a group of figures is there when all of it is (a record written by hand may lack some)
  if (has({"peak_displacement_rad", "settled_displacement_rad", "settle_time_s",
           "settled_offset_rad"})) {
    p.displacement = PushRecord::Displacement{
        j.at("peak_displacement_rad").get<double>(), j.at("settled_displacement_rad").get<double>(),
        j.at("settle_time_s").get<double>(), j.at("settled_offset_rad").get<std::vector<double>>()};
  }
  if (has({"commanded_offset_rad", "commanded_ratio"})) {
    p.commanded = PushRecord::Commanded{j.at("commanded_offset_rad").get<double>(),
                                        j.at("commanded_ratio").get<double>()};
  }
  if (has({"predicted_plastic_offset_vector_rad", "predicted_plastic_offset_rad", "plastic_ratio",
           "ringing_ratio"})) {
    p.plastic = PushRecord::Plastic{
        j.at("predicted_plastic_offset_vector_rad").get<std::vector<double>>(),
        j.at("predicted_plastic_offset_rad").get<double>(), j.at("plastic_ratio").get<double>(),
        j.at("ringing_ratio").get<double>()};
  }
  if (has({"tau_ext_hat_range_nm"})) {
    const auto range = j.at("tau_ext_hat_range_nm").get<std::vector<double>>();
    if (range.size() == 2) {
      p.tau_ext_hat_min_nm = range[0];
      p.tau_ext_hat_max_nm = range[1];
    }
  }
  if (has({"loaded_joint", "loaded_peak_displacement_rad", "loaded_settled_displacement_rad",
           "response_delay_s"})) {
    p.response = PushRecord::Response{j.at("loaded_joint").get<int>(),
                                      j.at("loaded_peak_displacement_rad").get<double>(),
                                      j.at("loaded_settled_displacement_rad").get<double>(),
                                      j.at("response_delay_s").get<double>()};
  }
  return p;
}

}  // namespace

std::vector<std::pair<std::string, double>> RunSummary::Numbers() const {
  std::vector<std::pair<std::string, double>> out;
  if (!complete) return out;
  for (const FigureInfo& f : kFigures) {
    if (!std::isnan(figures.*f.value)) out.emplace_back(f.key, figures.*f.value);
  }
  out.emplace_back("duration_s", duration_s);
  out.emplace_back("board_z_m", board_z_m);
  if (circle_radius_m) out.emplace_back("circle_radius_m", *circle_radius_m);
  out.emplace_back("wall_time_s", wall_time_s);
  out.emplace_back("realtime_factor", realtime_factor);
  out.emplace_back("render_wall_time_s", render_wall_time_s);
  out.emplace_back("render_redrawn_share", render_redrawn_share);
  return out;
}

std::optional<double> RunSummary::Number(const std::string& key) const {
  for (const auto& [k, v] : Numbers()) {
    if (k == key) return v;
  }
  return std::nullopt;
}

const std::vector<std::string> kTimingKeys = {"wall_time_s", "realtime_factor",
                                              "render_wall_time_s", "render_redrawn_share"};

std::string SummaryJson(const RunSummary& s) {
  json j;
  j["status"] = s.status;
  j["tracking"] = s.tracking;
  j["rep"] = s.rep;
  j["testbed_build"] = s.testbed_build;
  if (!s.complete && !s.case_name.empty()) {  // (a record of a run that died: what it was)
    j["case"] = s.case_name;
    j["seed"] = s.seed;
  }
  if (s.complete) {
    j["case"] = s.case_name;
    j["scenario"] = s.scenario;
    j["seed"] = s.seed;
    j["testbed_version"] = s.testbed_version;
    j["duration_s"] = s.duration_s;
    for (const FigureInfo& f : kFigures) {
      const double v = s.figures.*f.value;
      if (std::isnan(v)) {
        j[f.key] = nullptr;  // (no run gave it: none)
      } else if (f.integer) {
        j[f.key] = static_cast<int>(v);
      } else {
        j[f.key] = v;
      }
    }
    json pushes = json::array();
    for (const PushRecord& p : s.pushes) pushes.push_back(PushJson(p));
    j["pushes"] = pushes;
    if (!s.contacts.empty()) {
      json contacts = json::array();
      for (const ContactRecord& c : s.contacts) contacts.push_back(ContactJson(c));
      j["contacts"] = contacts;
    }
    j["board_z_m"] = s.board_z_m;
    j["circle_center_m"] = s.circle_center_m;
    if (s.circle_radius_m) j["circle_radius_m"] = *s.circle_radius_m;
    j["wall_time_s"] = s.wall_time_s;
    j["realtime_factor"] = s.realtime_factor;
    j["render_wall_time_s"] = s.render_wall_time_s;
    j["render_redrawn_share"] = s.render_redrawn_share;
  }
  return j.dump(2) + "\n";
}

namespace {

// nlohmann's message without its code, its value's place first: "/duration_s: type must be
// number, but is string"
std::string Said(const json::exception& e) {
  std::string text = e.what();
  if (const size_t code = text.find("] ");
      text.rfind("[json.exception.", 0) == 0 && code != std::string::npos)
    text.erase(0, code + 2);
  if (text.rfind("(/", 0) == 0) {
    if (const size_t end = text.find(") "); end != std::string::npos)
      text = text.substr(1, end - 1) + ": " + text.substr(end + 2);
  }
  return text;
}

}  // namespace

RunSummary ReadRunSummary(const std::string& path) {
  std::ifstream in(path);
  if (!in) throw std::runtime_error(path + ": cannot open");
  RunSummary s;
  json j;
  try {
    j = json::parse(in);
  } catch (const json::exception& e) {
    throw std::runtime_error(path + ": not valid JSON: " + Said(e));
  }
  try {
    s.status = j.at("status").get<std::string>();
    s.tracking = j.value("tracking", std::string("ok"));
    s.rep = j.at("rep").get<int>();
    s.complete = j.contains("circle_error_rms_m");
    s.testbed_build = j.value("testbed_build", std::string());
    if (!s.complete) {
      s.case_name = j.value("case", std::string());
      s.seed = j.value("seed", uint64_t{0});
      return s;
    }
    s.case_name = j.at("case").get<std::string>();
    s.scenario = j.at("scenario").get<std::string>();
    s.seed = j.at("seed").get<uint64_t>();
    s.testbed_version = j.at("testbed_version").get<std::string>();
    s.duration_s = j.at("duration_s").get<double>();
    // a figure the file lacks (written by an older testbed) or writes as null (not computed:
    // --no-push-free) is missing, not an error
    for (const FigureInfo& f : kFigures) {
      const auto it = j.find(f.key);
      s.figures.*f.value = it == j.end() || it->is_null() ? std::nan("") : it->get<double>();
    }
    for (const json& p : j.at("pushes")) s.pushes.push_back(ReadPush(p));
    if (j.contains("contacts")) {
      for (const json& c : j.at("contacts")) s.contacts.push_back(ReadContact(c));
    }
    s.board_z_m = j.at("board_z_m").get<double>();
    s.circle_center_m = j.at("circle_center_m").get<std::vector<double>>();
    if (j.contains("circle_radius_m")) s.circle_radius_m = j.at("circle_radius_m").get<double>();
    s.wall_time_s = j.at("wall_time_s").get<double>();
    s.realtime_factor = j.at("realtime_factor").get<double>();
    s.render_wall_time_s = j.value("render_wall_time_s", 0.0);
    s.render_redrawn_share = j.value("render_redrawn_share", 0.0);
  } catch (const json::exception& e) {
    throw std::runtime_error(path + ": not a run's summary.json: " + Said(e));
  }
  return s;
}

RunSummary ReadRunSummaryAt(const RunLocation& run) {
  const std::string path = (run.dir / "summary.json").string();
  if (!std::filesystem::exists(path)) {
    throw std::runtime_error(run.dir.string() +
                             ": no summary.json (a run's folder holds one once the run ended; "
                             "run it again, e.g. testbed batch --resume, or remove the folder)");
  }
  RunSummary s = ReadRunSummary(path);
  const std::string named = s.case_name.empty() ? run.case_name : s.case_name;
  if (RunDirectory("", named, s.rep) != RunDirectory("", run.case_name, run.rep)) {
    throw std::runtime_error(path + ": the run of case '" + named + "', repetition " +
                             std::to_string(s.rep) + ", in the folder of case '" + run.case_name +
                             "', repetition " + std::to_string(run.rep) +
                             ": a run copied or moved there would be counted as that one; put it "
                             "back where it belongs, or remove it");
  }
  return s;
}

}  // namespace sim
