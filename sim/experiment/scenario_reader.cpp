#include "sim/experiment/scenario_reader.h"

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <functional>
#include <map>
#include <optional>
#include <set>
#include <sstream>

#include "sim/experiment/yaml_reader.h"

namespace sim {
namespace {

// the scenario's keys that hold lists (read by ReadList below)
const std::vector<std::string> kListKeys = {"tasks", "pushes", "hands"};

constexpr double kDeg = M_PI / 180.0;

// a default angle in radians as the degrees a scenario records (60, not 59.99999999999999);
// the run then uses the recorded degrees, so its scenario.yaml reruns it exactly
double DefaultDegrees(double rad) { return std::round(rad / kDeg * 1e9) / 1e9; }
using controller::ParameterError;

// numbers of a section, each defaulting to the value its struct holds
void ReadNumbers(MapReader& r, std::initializer_list<std::pair<const char*, double*>> fields) {
  for (const auto& [key, field] : fields) *field = r.Number(key, *field);
}

// a model file named in the scenario, relative to it; refused if it does not exist
std::string ResolveFile(MapReader& r, const std::string& key, const std::string& scenario_path) {
  const std::string file = r.Require<std::string>(key);
  const std::filesystem::path base = std::filesystem::path(scenario_path).parent_path();
  const std::string resolved =
      std::filesystem::path(file).is_absolute() ? file : (base / file).lexically_normal().string();
  std::error_code ec;
  if (!std::filesystem::is_regular_file(resolved, ec)) {
    // (a relative path is the scenario file's: a copy of one of scenarios/ elsewhere loses it)
    const std::string relative =
        std::filesystem::path(file).is_absolute()
            ? ""
            : "; '" + file + "' is relative to the scenario file's folder (testbed scenario " +
                  "FILE > copy.yaml writes a copy with the path made absolute)";
    if (std::filesystem::is_directory(resolved, ec)) {
      r.Fail(r.At(key), key, "model file '" + resolved + "' is a folder, not a file");
    }
    r.Fail(r.At(key), key,
           "model file '" + resolved + "' does not exist" + (ec ? " (" + ec.message() + ")" : "") +
               relative);
  }
  const std::filesystem::path absolute = std::filesystem::absolute(resolved, ec);
  r.Record(key, (ec ? std::filesystem::path(resolved) : absolute).lexically_normal().string());
  return resolved;
}

RobotSection ReadRobot(MapReader& robot, const std::string& path, controller::RobotModel* model) {
  RobotSection r;
  r.urdf = ResolveFile(robot, "urdf", path);
  r.tool_link = robot.Get<std::string>("tool_link", r.tool_link);
  try {
    *model = controller::LoadUrdf(r.urdf, r.tool_link);  // the joint count and the ranges
  } catch (const controller::UnknownToolLink& e) {
    robot.Fail(robot.At("tool_link"), "tool_link",
               e.what() + std::string(robot.Has("tool_link")
                                          ? ""
                                          : " (the default tool_link: give the URDF's own)"));
  } catch (const std::runtime_error& e) {
    robot.Fail(robot.At("urdf"), "urdf", e.what());
  }
  const int n = model->n;
  robot.SetRobot(std::filesystem::path(r.urdf).filename().string());

  const std::vector<double> q0 = robot.Require<std::vector<double>>("start_q_deg");
  if (static_cast<int>(q0.size()) != n) {
    robot.Fail(robot.At("start_q_deg"), "start_q_deg",
               "expected " + std::to_string(n) + " angles, one per joint of " + r.urdf + "; got " +
                   std::to_string(q0.size()));
  }
  r.start_q = Eigen::Map<const Eigen::VectorXd>(q0.data(), n) * kDeg;
  for (int i = 0; i < n; ++i) {
    const controller::JointLimits& lim = model->limits[i];
    if (!(r.start_q(i) > lim.lower && r.start_q(i) < lim.upper)) {
      std::ostringstream msg;
      msg << "joint " << i + 1 << " at " << q0[i] << " deg is outside its range ("
          << lim.lower / kDeg << ", " << lim.upper / kDeg << ") deg";
      robot.Fail(robot.At("start_q_deg"), "start_q_deg", msg.str());
    }
  }
  MapReader servo = robot.Child("servo");
  const ServoParams defaults = ServoParams::Uniform(n);
  r.servo.kp = servo.PerJoint("kp", defaults.kp, n);
  r.servo.kd = servo.PerJoint("kd", defaults.kd, n);
  servo.Check([&] { r.servo.Validate(n); });
  servo.Finish();
  robot.Finish();
  return r;
}

SimulationSection ReadSimulation(MapReader& simulation, int n) {
  SimulationSection s;
  ReadNumbers(simulation, {{"duration_s", &s.duration_s},
                           {"control_period_s", &s.control_period_s},
                           {"physics_timestep_s", &s.physics_timestep_s},
                           {"max_circle_error_m", &s.max_circle_error_m}});
  s.seed = simulation.Get<uint64_t>("seed", s.seed);
  MapReader noise = simulation.Child("noise");
  NoiseParams& p = s.noise;
  ReadNumbers(noise, {{"q_std_rad", &p.q_std_rad},
                      {"q_quantum_rad", &p.q_quantum_rad},
                      {"qd_std_rad_s", &p.qd_std_rad_s},
                      {"tau_std_nm", &p.tau_std_nm},
                      {"tau_quantum_nm", &p.tau_quantum_nm}});
  p.tau_offset_nm = noise.PerJoint("tau_offset_nm", Eigen::VectorXd::Zero(n), n);
  noise.Finish();
  simulation.Check([&] { s.Validate(); });
  simulation.Finish();
  return s;
}

InterfaceParams ReadInterface(MapReader& r, int n) {
  InterfaceParams p;
  p.command_delay_periods = r.Get<int>("command_delay_periods", p.command_delay_periods);
  const std::string ff = r.Get<std::string>("feedforward", "exact");
  if (ff != "exact" && ff != "own_model") {
    r.Fail(r.At("feedforward"), "feedforward", "expected exact or own_model; got '" + ff + "'");
  }
  p.feedforward = ff == "exact" ? Feedforward::kExact : Feedforward::kOwnModel;
  p.joint_stiffness = r.PerJoint("joint_stiffness_nm_rad", Eigen::VectorXd(), n);
  p.joint_damping = r.PerJoint("joint_damping_nm_s_rad", Eigen::VectorXd(), n);
  r.Check([&] { p.Validate(n); });
  r.Finish();
  return p;
}

ModelMismatch ReadPlant(MapReader& r, int n, const std::string& scenario_path,
                        const std::string& robot_urdf) {
  ModelMismatch p;
  p.urdf = r.Has("urdf") ? ResolveFile(r, "urdf", scenario_path) : robot_urdf;
  if (!r.Has("urdf")) {
    std::error_code ec;
    const std::filesystem::path absolute = std::filesystem::absolute(robot_urdf, ec);
    r.Record("urdf",
             (ec ? std::filesystem::path(robot_urdf) : absolute).lexically_normal().string());
  }
  // (the plant's URDF has the robot's joints: a list of another length names the plant's file)
  if (r.Has("urdf")) r.SetRobot(std::filesystem::path(p.urdf).filename().string());
  p.link_mass_scale = r.PerJoint("link_mass_scale", Eigen::VectorXd::Ones(n), n);
  ReadNumbers(r, {{"tool_mass_scale", &p.tool_mass_scale}, {"friction_scale", &p.friction_scale}});
  r.Check([&] { p.Validate(n); });
  r.Finish();
  return p;
}

// `circle:` (the default) or `lemniscate:`, one of them
controller::ReferenceParams ReadReference(MapReader& top, double duration_s) {
  top.AlsoKnown(top.Has("lemniscate") ? "circle" : "lemniscate");
  if (top.Has("lemniscate")) {
    if (top.Has("circle")) {
      // (named where it was given: the file's line, or the --set that added the other)
      const std::string key = top.Overridden("circle") ? "circle" : "lemniscate";
      top.Fail(top.At(key), key, "expected either circle or lemniscate, not both");
    }
    MapReader r = top.Child("lemniscate");
    controller::LemniscateParams p;
    p.half_width_m = r.Number("half_width_m", p.half_width_m);
    p.heading = r.Vector3("heading", p.heading);
    p.duration_s = r.Number("duration_s", duration_s);
    r.Check([&] { p.Validate(); });
    r.Finish();
    return p;
  }
  MapReader r = top.Child("circle");
  controller::CircleParams p;
  p.radius_m = r.Number("radius_m", p.radius_m);
  p.heading = r.Vector3("heading", p.heading);
  p.counter_clockwise = r.Get<bool>("counter_clockwise", p.counter_clockwise);
  p.duration_s = r.Number("duration_s", duration_s);
  r.Check([&] { p.Validate(); });
  r.Finish();
  return p;
}

controller::ControllerParams ReadController(MapReader& ctrl, int n, double period_s) {
  controller::ControllerParams p;
  p.observer_gain_per_s = ctrl.Number("observer_gain_per_s", p.observer_gain_per_s);
  p.velocity_limit_fraction = ctrl.Number("velocity_limit_fraction", p.velocity_limit_fraction);
  p.acceleration_limits = ctrl.PerJoint("acceleration_limits_rad_s2", Eigen::VectorXd(), n);
  MapReader dls = ctrl.Child("dls");
  ReadNumbers(
      dls,
      {{"epsilon", &p.dls.epsilon}, {"lambda_max", &p.dls.lambda_max}, {"lambda", &p.dls.lambda}});
  dls.Finish();
  ctrl.Check([&] { p.Validate(n, period_s); });
  ctrl.Finish();
  return p;
}

controller::TaskParams ReadTask(MapReader& r, int n) {
  const std::string type = r.Require<std::string>("type");
  controller::TaskParams task;
  if (type == "tip_position") {
    controller::TipPositionParams p;
    p.gain_per_s = r.Number("gain_per_s", p.gain_per_s);
    task = p;
  } else if (type == "tip_pose") {
    controller::TipPoseParams p;
    ReadNumbers(
        r, {{"gain_per_s", &p.gain_per_s}, {"orientation_gain_per_s", &p.orientation_gain_per_s}});
    task = p;
  } else if (type == "joint_tracking") {
    controller::JointTrackingParams p;
    p.joint = r.Require<int>("joint") - 1;
    p.amplitude_rad = r.Number("amplitude_deg", DefaultDegrees(p.amplitude_rad)) * kDeg;
    ReadNumbers(r, {{"omega_rad_per_s", &p.omega_rad_per_s},
                    {"gain_per_s", &p.gain_per_s},
                    {"fade_in_s", &p.fade_in_s}});
    if (r.Has("offset_deg")) p.offset_rad = r.Number("offset_deg", 0.0) * kDeg;
    r.Raw("offset_deg");
    task = p;
  } else if (type == "voigt" || type == "maxwell") {
    controller::ComplianceParams p;
    p.model = type == "voigt" ? controller::ViscoelasticModel::kVoigt
                              : controller::ViscoelasticModel::kMaxwell;
    const controller::ViscoelasticParams defaults = controller::ViscoelasticParams::Uniform(n);
    p.law.Md = r.PerJoint("Md", defaults.Md, n);
    p.law.Cd = r.PerJoint("Cd", defaults.Cd, n);
    p.law.Kd = r.PerJoint("Kd", defaults.Kd, n);
    p.joint_limit_spring = r.Get<bool>("joint_limit_spring", p.joint_limit_spring);
    p.spring_sigma_rad = r.Number("spring_sigma_deg", DefaultDegrees(p.spring_sigma_rad)) * kDeg;
    task = p;
  } else {
    r.Fail(r.At("type"), "type",
           "expected one of tip_position, tip_pose, joint_tracking, voigt, maxwell; got '" + type +
               "'");
  }
  r.Finish();
  return task;
}

PushSpec ReadPush(MapReader& r) {
  PushSpec p;
  ReadNumbers(r, {{"start_s", &p.start_s}, {"duration_s", &p.duration_s}});
  p.body = r.Require<std::string>("body");
  p.point_m = r.Vector3("point_m", p.point_m);
  p.force_n = r.Vector3("force_n", p.force_n);
  const std::string profile = r.Get<std::string>("profile", "half_sine");
  if (profile != "half_sine" && profile != "constant") {
    r.Fail(r.At("profile"), "profile", "expected half_sine or constant; got '" + profile + "'");
  }
  p.profile = profile == "constant" ? PushProfile::kConstant : PushProfile::kHalfSine;
  r.Check([&] { p.Validate(); });
  r.Finish();
  return p;
}

HandSpec ReadHand(MapReader& r) {
  HandSpec h;
  const std::string kind = r.Require<std::string>("kind");
  if (kind != "press" && kind != "impact") {
    r.Fail(r.At("kind"), "kind", "expected press (push and hold) or impact; got '" + kind + "'");
  }
  h.kind = kind == "press" ? HandKind::kPress : HandKind::kImpact;
  h.body = r.Require<std::string>("body");
  h.point_m = r.Vector3("point_m", h.point_m);
  const Eigen::Vector3d direction = r.Vector3("direction", h.direction);
  h.direction = direction.norm() > 0.0 ? Eigen::Vector3d(direction.normalized()) : direction;
  ReadNumbers(r, {{"radius_m", &h.radius_m},
                  {"start_s", &h.start_s},
                  {"gap_m", &h.gap_m},
                  {"link_radius_m", &h.link_radius_m},
                  {"speed_m_s", &h.speed_m_s},
                  {"force_n", &h.force_n},
                  {"mass_kg", &h.mass_kg},
                  {"hold_s", &h.hold_s},
                  {"approach_limit_s", &h.approach_limit_s},
                  {"stiffness_n_m", &h.stiffness_n_m},
                  {"damping_n_s_m", &h.damping_n_s_m},
                  {"quasi_static_limit_n", &h.quasi_static_limit_n},
                  {"transient_limit_n", &h.transient_limit_n}});
  h.region = r.Get<std::string>("region", h.region);
  r.Check([&] { h.Validate(); });
  r.Finish();
  return h;
}

// a list of mappings, each read by `read`
template <typename T, typename F>
std::vector<T> ReadList(MapReader& top, Scenario& s, const std::string& key, const YAML::Node& list,
                        F read) {
  std::vector<T> out;
  YAML::Node resolved(YAML::NodeType::Sequence);
  for (size_t i = 0; i < list.size(); ++i) {
    YAML::Node item(YAML::NodeType::Map);
    MapReader r(s.file, list[i], key + "." + std::to_string(i), item, &s.lines, &s.overridden,
                top.unknown());
    r.SetRobot(top.robot());
    out.push_back(read(r));
    resolved.push_back(item);
  }
  if (out.empty()) resolved.SetStyle(YAML::EmitterStyle::Flow);  // "pushes: []"
  top.Record(key, resolved);
  return out;
}

// an optional list of mappings (the pushes, the hands): absent or null is none
template <typename T, typename F>
std::vector<T> ReadOptionalList(MapReader& top, Scenario& s, const std::string& key, F read) {
  const YAML::Node list = top.Raw(key);
  if (list && !list.IsNull() && !list.IsSequence())
    top.Fail(list, key, "expected a list of " + key);
  return ReadList<T>(top, s, key,
                     list && list.IsSequence() ? list : YAML::Node(YAML::NodeType::Sequence), read);
}

Scenario ParseScenarioTree(const std::string& text, const std::string& path,
                           const std::vector<std::string>& overrides) {
  Scenario s;
  s.file = path;
  YAML::Node root;
  try {
    root = YAML::Load(text);
  } catch (const YAML::ParserException& e) {
    throw ScenarioError(path + ":" + std::to_string(e.mark.line + 1) +
                        ": malformed YAML: " + e.msg);
  }
  if (!root.IsMap()) throw ScenarioError(path + ": expected a mapping at the top level");
  // each key set, by what (--set, --seed, ...): a key set twice, or inside another that is set
  // (tasks.1.Cd and tasks.1), would lose one of the values
  struct Given {
    std::vector<std::string> parts;  // (indices without leading zeros: tasks.01 is tasks.1)
    std::string key, origin;
  };
  std::vector<Given> given;
  for (const std::string& o : overrides) {
    std::string key;
    ApplyOverride(root, path, o, &key, kListKeys);
    const std::string origin = SplitOrigin(o).first;
    Given g{KeyPathParts(key), key, origin};
    for (const Given& other : given) {
      const size_t common = std::min(g.parts.size(), other.parts.size());
      if (!std::equal(g.parts.begin(), g.parts.begin() + common, other.parts.begin())) continue;
      const std::string by =
          other.origin == origin ? std::string() : " (also by " + other.origin + ")";
      if (g.parts.size() == other.parts.size()) {
        throw ScenarioError(path + ": " + origin + " '" + key + "': given twice" + by +
                            "; a key may be set once");
      }
      const bool inside = g.parts.size() > other.parts.size();
      throw ScenarioError(path + ": " + origin + " '" + key + "': " +
                          (inside ? "inside '" + other.key + "', set as well"
                                  : "holds '" + other.key + "', set as well") +
                          by + ": the one would replace the other's value; set each once");
    }
    given.push_back(std::move(g));
    s.overridden.push_back(origin + "\t" + key);
  }

  s.resolved = YAML::Node(YAML::NodeType::Map);
  // the unknown keys of the whole file, in one message (a copied scenario's misspellings are
  // found at once, not one a run), before any other error found after them
  std::vector<std::string> unknown;
  auto with_unknown = [&unknown](const std::string& then) {
    std::string all;
    for (const std::string& message : unknown) all += message + "\n";
    return all + then;
  };
  MapReader top(path, root, "", s.resolved, &s.lines, &s.overridden, &unknown);
  try {
    s.case_name = top.Require<std::string>("case");
    if (s.case_name.empty() ||
        s.case_name.find_first_not_of(
            "ABCDEFGHIJKLMNOPQRSTUVWXYZabcdefghijklmnopqrstuvwxyz0123456789_-") !=
            std::string::npos) {
      top.Fail(top.At("case"), "case", "expected letters, digits, '_' or '-'");
    }
    s.description = top.Get<std::string>("description", "");

    MapReader robot = top.Child("robot");
    controller::RobotModel model;
    s.robot = ReadRobot(robot, path, &model);
    top.SetRobot(robot.robot());
    const int n = model.n;
    // the sections after the robot, in turn; after a section's error the later ones are still
    // read for their unknown keys (their own errors, which may follow from it, left unsaid), so
    // that a copied scenario's misspellings are all named with the first error
    std::optional<ScenarioError> first;
    auto section = [&first](const std::function<void()>& read) {
      try {
        read();
      } catch (const ScenarioError& e) {
        if (!first) first = e;
      } catch (const std::exception&) {
        if (!first) throw;
      }
    };
    section([&] {
      MapReader simulation = top.Child("simulation");
      s.simulation = ReadSimulation(simulation, n);
    });
    section([&] {
      MapReader interface = top.Child("interface");
      s.interface = ReadInterface(interface, n);
    });
    section([&] {
      MapReader plant = top.Child("plant");
      s.plant = ReadPlant(plant, n, path, s.robot.urdf);
    });
    section([&] {
      MapReader board = top.Child("board");
      s.board.contact = board.Get<bool>("contact", s.board.contact);
      ReadNumbers(board, {{"tip_stiffness_n_m", &s.board.tip_stiffness_n_m},
                          {"tip_damping_n_s_m", &s.board.tip_damping_n_s_m},
                          {"tip_radius_m", &s.board.tip_radius_m},
                          {"friction", &s.board.friction},
                          {"preload_m", &s.board.preload_m},
                          {"slip_speed_m_s", &s.board.slip_speed_m_s}});
      board.Check([&] { s.board.Validate(); });
      board.Finish();
    });
    section([&] { s.reference = ReadReference(top, s.simulation.duration_s); });
    section([&] {
      MapReader ctrl = top.Child("controller");
      s.controller = ReadController(ctrl, n, s.simulation.control_period_s);
    });

    // tasks, highest priority first
    section([&] {
      if (!top.Has("tasks"))
        top.Fail(root, "tasks", "required key is missing" + top.LookAlike("tasks"));
      const YAML::Node tasks = top.Raw("tasks");
      if (!tasks.IsSequence() || tasks.size() == 0) {
        top.Fail(tasks, "tasks", "expected a list of task levels, highest priority first");
      }
      s.tasks = ReadList<controller::TaskParams>(top, s, "tasks", tasks,
                                                 [n](MapReader& r) { return ReadTask(r, n); });
      top.Check([&] { controller::ValidateTaskStack(s.tasks, n); });
    });

    section([&] { s.pushes = ReadOptionalList<PushSpec>(top, s, "pushes", ReadPush); });
    section([&] { s.hands = ReadOptionalList<HandSpec>(top, s, "hands", ReadHand); });

    section([&] {
      MapReader reps = top.Child("repetitions");
      MapReader jitter = reps.Child("jitter");
      ReadNumbers(jitter, {{"time_s", &s.jitter.time_s},
                           {"amplitude_fraction", &s.jitter.amplitude_fraction},
                           {"direction_deg", &s.jitter.direction_deg}});
      jitter.Check([&] { s.jitter.Validate(); });
      jitter.Finish();
      reps.Finish();
    });
    section([&] { top.Finish(); });
    if (first) throw *first;
  } catch (const ScenarioError& e) {
    if (unknown.empty()) throw;
    throw ScenarioError(with_unknown(e.what()));
  }
  if (!unknown.empty()) {
    std::string all = with_unknown("");
    all.pop_back();
    throw ScenarioError(all);
  }
  return s;
}

}  // namespace

void SimulationSection::Validate() const {
  if (!(duration_s >= 1e-3 && duration_s <= 3600.0))
    throw ParameterError("duration_s", "expected a duration in [0.001, 3600] s");
  if (!(control_period_s >= 1e-4 && control_period_s <= 0.1)) {
    throw ParameterError("control_period_s", "expected a period in [0.0001, 0.1] s");
  }
  // (a run shorter than its period would run no period, and pass with no figure measured)
  if (duration_s < control_period_s) {
    throw ParameterError("duration_s",
                         "a run of " + controller::MessageNumber(duration_s) +
                             " s is shorter than one control period (" +
                             controller::MessageNumber(control_period_s) + " s, control_period_s)",
                         {"control_period_s"});
  }
  if (!(physics_timestep_s >= 1e-5 && physics_timestep_s <= 0.01)) {
    throw ParameterError("physics_timestep_s", "expected a timestep in [1e-5, 0.01] s");
  }
  if (!(max_circle_error_m > 0.0 && max_circle_error_m <= 1.0))
    throw ParameterError("max_circle_error_m", "expected a bound in (0, 1] m");
  const double ratio = control_period_s / physics_timestep_s;
  if (std::abs(ratio - std::round(ratio)) > 1e-6) {
    auto exact = [](double v) {  // six digits where they are the value (0.0005), else all
      const std::string six = controller::MessageNumber(v);
      return std::strtod(six.c_str(), nullptr) == v ? six : Shortest(v);
    };
    throw ParameterError("physics_timestep_s",
                         "the physics timestep (" + exact(physics_timestep_s) +
                             " s) must divide control_period_s (" + exact(control_period_s) +
                             " s) a whole number of times",
                         {"control_period_s"});
  }
  try {
    noise.Validate();
  } catch (const ParameterError& e) {
    throw e.Within("noise");
  }
}

void JitterParams::Validate() const {
  if (!(time_s >= 0.0 && time_s <= 10.0))
    throw ParameterError("time_s", "expected a time in [0, 10] s");
  if (!(amplitude_fraction >= 0.0 && amplitude_fraction <= 0.99)) {
    throw ParameterError("amplitude_fraction", "expected a fraction in [0, 0.99]");
  }
  if (!(direction_deg >= 0.0 && direction_deg <= 180.0)) {
    throw ParameterError("direction_deg", "expected an angle in [0, 180] deg");
  }
}

void Scenario::Fail(const std::string& key, const std::string& what) const {
  std::string at = key;
  while (!at.empty() && !lines.count(at))
    at = at.find('.') == std::string::npos ? "" : at.substr(0, at.rfind('.'));
  // (a key a --set or a profile gave is named by it, as the reader names it)
  throw ScenarioError(Locate(file, key, at.empty() ? -1 : lines.at(at) - 1, &overridden) + what);
}

std::string ResolvedText(const Scenario& s) {
  YAML::Emitter yaml;
  yaml << s.resolved;
  return std::string(yaml.c_str()) + "\n";
}

Scenario LoadScenario(const std::string& path, const std::vector<std::string>& overrides) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw ScenarioError(path + ": cannot open the scenario file");
  std::stringstream text;
  text << in.rdbuf();
  return ParseScenario(text.str(), path, overrides);
}

Scenario ParseScenario(const std::string& text, const std::string& path,
                       const std::vector<std::string>& overrides) {
  try {
    return ParseScenarioTree(text, path, overrides);
  } catch (const YAML::Exception& e) {
    // anything the reader did not name itself: still the file, the line and yaml-cpp's words
    throw ScenarioError(path + ":" + std::to_string(e.mark.line + 1) + ": " + e.msg);
  }
}

}  // namespace sim
