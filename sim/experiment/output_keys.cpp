#include "sim/experiment/output_keys.h"

#include <sstream>

#include "sim/experiment/run_summary.h"

namespace sim {

const std::vector<KeyInfo> kSummaryKeys = {
    {"status", "", "ok, or why the run stopped: limit_violation: ..., unstable: ..., error: ..."},
    {"tracking", "",
     "ok, or tracking_failed: ... (the main task was scaled, or the RMS circle error passed "
     "simulation.max_circle_error_m); not judged for a run that stopped"},
    {"rep", "", "the repetition k (seed = simulation.seed + k)"},
    {"case", "", "the scenario's case name"},
    {"scenario", "", "the scenario file as given"},
    {"seed", "", "the seed of the noise and the pushes' jitter"},
    {"testbed_version", "", "the testbed's version that wrote the file"},
    {"testbed_build", "",
     "the build of the testbed that wrote it (its executable's GNU build ID): batch --resume and "
     "--reuse keep a run of this build alone"},
    {"duration_s", "s", "simulated time (shorter than the scenario's if the run stopped)"},
    {"pushes", "",
     "one record per push that started before the run ended, in time order (see below)"},
    {"contacts", "", "one record per hand (see below); only in a run with hands"},
    {"board_z_m", "m",
     "height of the pen tip's start: the board's surface (with board.contact the surface is "
     "board.preload_m higher)"},
    {"circle_center_m", "m", "the reference path's centre (x, y, z)"},
    {"circle_radius_m", "m", "the circle's radius (not for another shape)"},
    {"wall_time_s", "s",
     "wall time of the simulation: the run and its push-free reference, rendering apart"},
    {"realtime_factor", "1", "duration_s / wall_time_s"},
    {"render_wall_time_s", "s", "wall time of the frames: context, rendering and PNGs (0: none)"},
    {"render_redrawn_share", "1",
     "share of the frames' pixels whose scene was drawn again, the others kept from the frame "
     "before (1: every frame drawn whole; 0: no frames)"},
};

const std::vector<KeyInfo> kPushKeys = {
    {"start_s", "s", "start (jittered for the repetition)"},
    {"duration_s", "s", "duration"},
    {"body", "", "the link pushed"},
    {"peak_force_n", "N", "peak force"},
    {"peak_tau_ext_true_nm", "N m", "per joint: the true external torque of largest magnitude"},
    {"peak_tau_ext_hat_nm", "N m", "per joint: the same of the observer's estimate"},
    {"observer_rms_error_nm", "N m", "RMS of |tau_ext_hat - tau_ext_true| during the push"},
    {"observer_rms_error_fraction", "1", "the same / the push's peak |tau_ext_true|"},
    {"ended", "",
     "it ended before the run did (false: still acting at the end; the figures below, which need "
     "what follows it, are left out)"},
    {"peak_displacement_rad", "rad",
     "largest |q - q_ref| change from the push's start until the next push (q_ref: the push-free "
     "run)"},
    {"settled_displacement_rad", "rad",
     "|q - q_ref| change just before the next push that starts after this one ends (pushes that "
     "overlap are measured together)"},
    {"settled_offset_rad", "rad", "per joint: the same, signed"},
    {"settle_time_s", "s", "from the push's end to the moment settled_* is taken"},
    {"tau_ext_hat_range_nm", "N m", "smallest and largest estimated torque of any joint in it"},
    {"loaded_joint", "", "the joint with the largest true peak torque (1-based)"},
    {"loaded_peak_displacement_rad", "rad", "that joint's signed displacement at its extreme"},
    {"loaded_settled_displacement_rad", "rad", "that joint's signed displacement before the next"},
    {"response_delay_s", "s", "from the push's start until a joint is 1 mrad off (-1: never)"},
    {"commanded_offset_rad", "rad", "|the compliance law's motion through its projector| over it"},
    {"commanded_ratio", "1", "settled_displacement_rad / commanded_offset_rad"},
    {"predicted_plastic_offset_vector_rad", "rad", "per joint: P (1/Cd) int tau_ext_true dt"},
    {"predicted_plastic_offset_rad", "rad", "its norm: Maxwell's predicted plastic offset"},
    {"plastic_ratio", "1", "settled_displacement_rad / predicted_plastic_offset_rad"},
    {"ringing_ratio", "1", "peak_displacement_rad / settled_displacement_rad"},
};

const std::vector<KeyInfo> kContactKeys = {
    {"kind", "", "press (push and hold) or impact"},
    {"body", "", "the link touched"},
    {"region", "",
     "the ISO/TS 15066 body region the hand stands for: a label (the stiffness and limits are "
     "the entry's own keys)"},
    {"start_s", "s", "start of the approach"},
    {"reached", "", "the press force was reached, or the impact touched the link"},
    {"peak_force_n", "N", "largest force on the hand"},
    {"peak_time_s", "s", "its time"},
    {"max_penetration_m", "m", "deepest penetration of the hand's surface"},
    {"hold_start_force_n", "N",
     "press: the force when the hand stopped (this key and the next three: a press's alone)"},
    {"hold_end_force_n", "N", "press: the force a person still feels at the end of the hold"},
    {"decay_time_s", "s", "press: time to 1/e of the way to the end force (-1: none)"},
    {"returns", "", "press: times the arm came back at the held hand"},
    {"impulse_after_peak_n_s", "N s", "integral of the force after its peak"},
    {"energy_returned_j", "J", "the robot's work on the hand while it withdraws"},
    {"quasi_static_limit_n", "N", "ISO/TS 15066's quasi-static limit for the region"},
    {"transient_limit_n", "N", "its transient limit"},
    {"predicted_kappa_m2", "m^2",
     "a press under a law: j^T P j as the hand starts (the touched point's motion per unit of "
     "the law's state along j = Jc^T u)"},
    {"predicted_decay_time_s", "s", "the law's prediction of decay_time_s (README)"},
    {"predicted_hold_end_force_n", "N", "its prediction of hold_end_force_n"},
    {"predicted_returns", "", "its prediction of returns"},
};

const std::vector<KeyInfo> kTimeseriesColumns = {
    {"t", "s", "time of the control period"},
    {"q<j>", "rad", "measured joint position (noise, quantum; the motor's with elastic joints)"},
    {"qd<j>", "rad/s", "measured joint speed"},
    {"q_cmd<j>", "rad", "commanded joint position"},
    {"qd_cmd<j>", "rad/s", "commanded joint speed"},
    {"tau<j>", "N m", "measured joint torque"},
    {"tau_ext_true<j>", "N m",
     "true external torque J^T F of the pushes and hands (and with board.contact, of the board "
     "on the pen)"},
    {"tau_ext_hat<j>", "N m", "the momentum observer's estimate"},
    {"q_true<j>", "rad", "true (link) joint position"},
    {"p_desired_x", "m", "the reference path: x, then y, z"},
    {"p_desired_y", "m", ""},
    {"p_desired_z", "m", ""},
    {"p_tip_x", "m", "the tip from the forward kinematics of the measured q: x, y, z"},
    {"p_tip_y", "m", ""},
    {"p_tip_z", "m", ""},
    {"p_true_x", "m", "the simulated tip at the same instant as q_true: x, y, z"},
    {"p_true_y", "m", ""},
    {"p_true_z", "m", ""},
    {"push_force_x", "N",
     "the force of the pushes and hands (and with board.contact, of the board) on the arm (world "
     "frame): x, y, z"},
    {"push_force_y", "N", ""},
    {"push_force_z", "N", ""},
    {"error", "m", "circle error |p_tip - p_desired|"},
    {"scale<l>", "1",
     "task level l's scale factor (1: not scaled; l from 1, the first task, where --set counts "
     "tasks.0)"},
    {"sigma_min<l>", "m/rad or 1",
     "smallest singular value of level l's projected Jacobian (m/rad for a tip position level, "
     "1 for a joint level; 0 for the compliance law's "
     "level: its Jacobian is the identity over every joint, of which the null space above "
     "leaves fewer directions)"},
    {"law_dq<j>", "rad", "the compliance law's displacement state dq (0 without a law)"},
    {"law_int<j>", "N m s", "Maxwell's int tau_ext_hat dt (0 otherwise)"},
    {"q_ref<j>", "rad", "the push-free run's true joint position (runs with pushes or hands)"},
    {"hand_force<h>", "N",
     "hand h's normal force (MuJoCo's contact) at the period's last physics step (runs with "
     "hands)"},
    {"hand_depth<h>", "m", "hand h's deepest penetration into the link, the same step"},
};

const std::vector<KeyInfo> kSummaryCsvColumns = {
    {"point", "", "sweep point (only in a sweep's table), then one column per swept key"},
    {"case", "", "case name"},
    {"reps", "", "repetitions found"},
    {"failed", "", "runs whose status is not ok"},
    {"tracking_failed", "", "runs that kept their limits but did not track their path"},
    {"<figure>_mean", "as the figure",
     "mean over the repetitions that finished ok of each number of summary.json (empty: none)"},
    {"<figure>_min", "as the figure", "smallest of the same"},
    {"<figure>_max", "as the figure", "largest of the same"},
    {"first_failure", "", "the first failed repetition and its status"},
    {"first_tracking_failure", "", "the first repetition that did not track, and why"},
};

const std::vector<KeyInfo> kSweepCsvColumns = {
    {"point", "", "sweep point, then one column per swept key (its value)"},
    {"case", "", "case name"},
    {"rep", "", "repetition"},
    {"seed", "", "the run's seed"},
    {"status", "", "the run's status"},
    {"tracking", "", "the run's tracking verdict"},
    {"<figure>", "as the figure", "each number of summary.json"},
};

std::vector<std::string> ExpandColumns(const std::vector<KeyInfo>& table, int n, int levels,
                                       int hands) {
  std::vector<std::string> out;
  for (const KeyInfo& k : table) {
    const std::string key = k.key;
    const size_t joint = key.find("<j>"), level = key.find("<l>"), hand = key.find("<h>");
    const size_t at = joint != std::string::npos   ? joint
                      : level != std::string::npos ? level
                                                   : hand;
    const int count = joint != std::string::npos ? n : level != std::string::npos ? levels : hands;
    if (at == std::string::npos) {
      out.push_back(key);
    } else {
      for (int i = 1; i <= count; ++i) out.push_back(key.substr(0, at) + std::to_string(i));
    }
  }
  return out;
}

namespace {

std::string Cell(const std::string& text) {  // a '|' of the text must not end the cell
  std::string out;
  for (char c : text) out += c == '|' ? std::string("\\|") : std::string(1, c);
  return out;
}

void Table(std::ostringstream& out, const std::vector<KeyInfo>& keys) {
  out << "| key | unit | meaning |\n|---|---|---|\n";
  for (const KeyInfo& k : keys) {
    out << "| `" << k.key << "` | " << k.unit << " | " << Cell(k.meaning) << " |\n";
  }
}

}  // namespace

std::string OutputKeysMarkdown() {
  std::ostringstream out;
  out << "`summary.json`, the run's figures (each also a column of every table, empty where no run "
         "gave it):\n\n";
  std::vector<KeyInfo> figures;
  for (size_t i = 0; i < kFigureCount; ++i)
    figures.push_back({kFigures[i].key, kFigures[i].unit, kFigures[i].meaning});
  Table(out, figures);
  out << "\nA figure of the pushes is `null` where no push gave it: in a run without pushes, or "
         "whose pushes all came after its end; the figures measured against the push-free run "
         "(the displacements, the plastic ratio, the responses) also in a run without that run "
         "(`--no-push-free`) and where every push was still acting at the end, each such push's "
         "keys left out. A push that started before the end is one of the run's pushes.\n";
  out << "\n`summary.json`, the rest:\n\n";
  Table(out, kSummaryKeys);
  out << "\nEach of `pushes` (the displacements against the push-free run, the last five with a "
         "compliance level):\n\n";
  Table(out, kPushKeys);
  out << "\nEach of `contacts`:\n\n";
  Table(out, kContactKeys);
  out << "\n`timeseries.csv`, one row per control period (`<j>`: one column per joint, `<l>`: "
         "per task level, `<h>`: per hand; with `--timeseries-format npy`, the fields of "
         "`timeseries.npy`):\n\n";
  Table(out, kTimeseriesColumns);
  out << "\n`summary.csv`, one row per case (and sweep point):\n\n";
  Table(out, kSummaryCsvColumns);
  out << "\n`sweep.csv`, one row per sweep point, case and repetition:\n\n";
  Table(out, kSweepCsvColumns);
  return out.str();
}

}  // namespace sim
