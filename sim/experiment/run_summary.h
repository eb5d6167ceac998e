// A run's summary.json, typed: written by the run, read back by the batch's tables, the
// regression gate and the report. kFigures is the one table of its scalar figures: their key,
// unit and meaning (the README's list is this table).
#pragma once

#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "sim/experiment/results.h"
#include "sim/plant/hands.h"

namespace sim {

// The figures of one push (SPEC section 7).
struct PushRecord {
  double start_s = 0.0, duration_s = 0.0;
  std::string body;
  double peak_force_n = 0.0;
  std::vector<double> peak_tau_ext_true_nm, peak_tau_ext_hat_nm;  // signed, per joint
  double observer_rms_error_nm = 0.0, observer_rms_error_fraction = 0.0;
  // whether it ended before the run did (a push still acting at the end has no settled figures:
  // nothing against the push-free run)
  bool ended = true;
  // against the same run without pushes (when it ran)
  struct Displacement {
    double peak_rad = 0.0, settled_rad = 0.0, settle_time_s = 0.0;
    std::vector<double> settled_offset_rad;
  };
  std::optional<Displacement> displacement;
  // with a compliance level: the law's own motion through the projector, and the prediction
  struct Commanded {
    double offset_rad = 0.0, ratio = 0.0;
  };
  std::optional<Commanded> commanded;
  struct Plastic {
    std::vector<double> predicted_offset_vector_rad;
    double predicted_offset_rad = 0.0, plastic_ratio = 0.0, ringing_ratio = 0.0;
  };
  std::optional<Plastic> plastic;
  // the estimate's range in the push, over every joint (the paper's "amplitude" per case)
  double tau_ext_hat_min_nm = 0.0, tau_ext_hat_max_nm = 0.0;
  // against the push-free run: the joint the push loads most (largest true peak torque), its
  // displacement at its extreme and just before the next push (signed), and the time from the
  // push's start until any joint is 1 mrad from the push-free run (the paper's response times)
  struct Response {
    int loaded_joint = 0;  // 1-based
    double peak_rad = 0.0, settled_rad = 0.0;
    double delay_s = -1.0;  // -1: never
  };
  std::optional<Response> response;
};

// the tracking verdict of a run that stopped (or crashed)
inline constexpr const char* kTrackingNotJudged = "not judged: the run stopped";

// The scalar figures of a run.
struct RunFigures {
  double circle_error_rms_m = 0.0, circle_error_mean_m = 0.0, circle_error_max_m = 0.0;
  double radial_error_rms_m = 0.0, radial_error_max_m = 0.0;
  double main_task_min_scale = 1.0;
  double max_velocity_ratio = 0.0, max_measured_velocity_ratio = 0.0, max_torque_ratio = 0.0;
  double min_range_margin_rad = 0.0, min_command_range_margin_rad = 0.0;
  double acceleration_limited_periods = 0.0, acceleration_overridden_periods = 0.0;
  double observer_rms_error_run_nm = 0.0;
  double max_observer_rms_error_fraction = 0.0, max_peak_displacement_rad = 0.0;
  double max_settled_displacement_rad = 0.0, max_plastic_ratio = 0.0;
  double law_final_displacement_rad = 0.0;
  double push_tau_ext_hat_min_nm = 0.0, push_tau_ext_hat_max_nm = 0.0;
  double response_delay_mean_s = 0.0;
  double displacement_with_torque_fraction = 0.0, settled_with_torque_fraction = 0.0;
  double contact_peak_force_max_n = 0.0, contact_hold_end_force_max_n = 0.0;
  double contact_limit_ratio_max = 0.0;
  double board_contact_fraction = 0.0, board_lift_offs = 0.0, board_normal_force_mean_n = 0.0;
};

struct FigureInfo {
  const char* key;
  double RunFigures::*value;
  bool integer;  // written as an integer
  const char* unit;
  const char* meaning;
};
extern const FigureInfo kFigures[];
extern const size_t kFigureCount;

struct RunSummary {
  std::string case_name, scenario, status = "ok", testbed_version;
  // the build that made it (sim/files/build_id.h); "" in a file from before it was kept
  std::string testbed_build;
  // whether the run did its job, beside whether it kept its limits (status): "ok", or
  // "tracking_failed: ..." (the main task scaled, or the circle error past the scenario's bound);
  // "not judged" for a run that stopped
  std::string tracking = "ok";
  int rep = 0;
  uint64_t seed = 0;
  // false for the record of a run that died before it wrote its own: status and rep only
  bool complete = true;
  double duration_s = 0.0;  // simulated
  RunFigures figures;
  std::vector<PushRecord> pushes;
  std::vector<ContactRecord> contacts;  // the hands' (sim/plant/hands.h); none: not written
  double board_z_m = 0.0;
  std::vector<double> circle_center_m;    // the reference's centre
  std::optional<double> circle_radius_m;  // the circle's radius (none for another shape)
  // timing: the simulation's wall time (the run and its push-free reference, rendering apart)
  // and its real-time factor; the rendering's own wall time (its context, frames and PNGs)
  double wall_time_s = 0.0, realtime_factor = 0.0, render_wall_time_s = 0.0;
  // the share of the frames' pixels drawn again (1: every frame drawn whole; 0: no frames)
  double render_redrawn_share = 0.0;

  bool ok() const { return status == "ok"; }
  bool tracked() const { return tracking == "ok"; }
  // every numeric top-level value by key (figures, duration, geometry, timing), for the tables
  std::vector<std::pair<std::string, double>> Numbers() const;
  std::optional<double> Number(const std::string& key) const;
};

// the keys of summary.json that differ between two runs of the same scenario and seed: the
// timing, and how its frames were drawn
extern const std::vector<std::string> kTimingKeys;

std::string SummaryJson(const RunSummary& summary);  // the file's text
// Throws std::runtime_error naming the file if it is not a summary.
RunSummary ReadRunSummary(const std::string& path);
// the summary.json of the run at `run`, refused where there is none, or where it names another
// case or repetition than its folder (a run copied or moved there, which the tables would count as
// that one; the record of a run that stopped names its repetition alone)
RunSummary ReadRunSummaryAt(const RunLocation& run);

}  // namespace sim
