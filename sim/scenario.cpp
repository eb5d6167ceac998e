#include "sim/scenario.h"

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <limits>
#include <map>
#include <set>
#include <sstream>

namespace sim {
namespace {

constexpr double kDeg = M_PI / 180.0;

int EditDistance(const std::string& a, const std::string& b) {
  std::vector<int> prev(b.size() + 1), cur(b.size() + 1);
  for (size_t j = 0; j <= b.size(); ++j) prev[j] = static_cast<int>(j);
  for (size_t i = 1; i <= a.size(); ++i) {
    cur[0] = static_cast<int>(i);
    for (size_t j = 1; j <= b.size(); ++j) {
      cur[j] = std::min({prev[j] + 1, cur[j - 1] + 1, prev[j - 1] + (a[i - 1] != b[j - 1])});
    }
    std::swap(prev, cur);
  }
  return prev[b.size()];
}

// Reads one YAML map strictly: every key read is recorded; Finish() rejects the others.
// Every value read (or defaulted) is written to `resolved`.
class MapReader {
 public:
  MapReader(const std::string& file, YAML::Node node, std::string path, YAML::Node resolved)
      : file_(file), node_(node), path_(std::move(path)), resolved_(resolved) {
    if (node_ && !node_.IsNull() && !node_.IsMap()) Fail(node_, "", "expected a mapping");
  }

  [[noreturn]] void Fail(const YAML::Node& at, const std::string& key,
                         const std::string& what) const {
    std::ostringstream msg;
    msg << file_;
    const YAML::Mark mark = at ? at.Mark() : node_.Mark();
    if (mark.line >= 0) msg << ":" << mark.line + 1;
    const std::string full = Path(key);
    msg << ": " << (full.empty() ? "" : "'" + full + "': ") << what;
    throw ScenarioError(msg.str());
  }

  std::string Path(const std::string& key) const {
    if (key.empty()) return path_;
    return path_.empty() ? key : path_ + "." + key;
  }

  bool Has(const std::string& key) const { return node_ && node_.IsMap() && node_[key]; }

  YAML::Node Raw(const std::string& key) {
    used_.insert(key);
    return Has(key) ? node_[key] : YAML::Node();
  }

  template <typename T>
  T Get(const std::string& key, const T& fallback) {
    used_.insert(key);
    T value = fallback;
    if (Has(key)) value = Convert<T>(node_[key], key);
    resolved_[key] = value;
    return value;
  }

  template <typename T>
  T Require(const std::string& key) {
    if (!Has(key)) Fail(node_, key, "required key is missing");
    return Get<T>(key, T{});
  }

  // a number in [lo, hi] (open at the ends if `open`)
  double Number(const std::string& key, double fallback, double lo, double hi,
                const std::string& expected) {
    const double v = Get<double>(key, fallback);
    if (!(v >= lo && v <= hi) || !std::isfinite(v)) Fail(At(key), key, "expected " + expected);
    return v;
  }

  double Positive(const std::string& key, double fallback) {
    const double v = Get<double>(key, fallback);
    if (!(v > 0.0) || !std::isfinite(v)) Fail(At(key), key, "expected a number > 0");
    return v;
  }

  double NonNegative(const std::string& key, double fallback) {
    return Number(key, fallback, 0.0, std::numeric_limits<double>::max(), "a number >= 0");
  }

  YAML::Node At(const std::string& key) const { return Has(key) ? node_[key] : node_; }

  MapReader Child(const std::string& key) {
    used_.insert(key);
    YAML::Node sub = resolved_[key];
    if (!sub.IsMap()) sub = YAML::Node(YAML::NodeType::Map);
    resolved_[key] = sub;
    return MapReader(file_, Has(key) ? node_[key] : YAML::Node(), Path(key), resolved_[key]);
  }

  void Finish() const {
    if (!node_ || !node_.IsMap()) return;
    for (const auto& kv : node_) {
      if (!kv.first.IsScalar()) {
        std::ostringstream msg;
        msg << file_ << ":" << kv.first.Mark().line + 1 << ": "
            << (path_.empty() ? std::string("a key") : "'" + path_ + "': a key")
            << " must be a plain name, not a list or a mapping";
        throw ScenarioError(msg.str());
      }
      const std::string key = kv.first.as<std::string>();
      if (used_.count(key)) continue;
      std::string best;
      int best_distance = 3;
      for (const std::string& known : used_) {
        const int d = EditDistance(key, known);
        if (d < best_distance) best = known, best_distance = d;
      }
      std::string what = "unknown key";
      if (!best.empty()) what += " (did you mean '" + Path(best) + "'?)";
      what += "; known keys here: ";
      bool first = true;
      for (const std::string& known : used_) what += (first ? "" : ", ") + known, first = false;
      std::ostringstream msg;
      msg << file_ << ":" << kv.first.Mark().line + 1 << ": '" << Path(key) << "': " << what;
      throw ScenarioError(msg.str());
    }
  }

  const std::string& file() const { return file_; }

  // replaces what the resolved scenario records for `key`
  template <typename T>
  void Record(const std::string& key, const T& value) {
    resolved_[key] = value;
  }

 private:
  template <typename T>
  T Convert(const YAML::Node& n, const std::string& key) const {
    try {
      if constexpr (std::is_same_v<T, std::vector<double>>) {
        if (!n.IsSequence()) Fail(n, key, "expected a list of numbers");
      } else {
        if (!n.IsScalar()) Fail(n, key, std::string("expected ") + TypeName<T>());
      }
      return n.as<T>();
    } catch (const YAML::Exception&) {
      Fail(n, key, std::string("expected ") + TypeName<T>() + ", got '" + Dump(n) + "'");
    }
  }

  static std::string Dump(const YAML::Node& n) {
    YAML::Emitter e;
    e << YAML::Flow << n;
    return e.c_str();
  }

  template <typename T>
  static const char* TypeName() {
    if constexpr (std::is_same_v<T, double>) return "a number";
    if constexpr (std::is_same_v<T, int>) return "an integer";
    if constexpr (std::is_same_v<T, uint64_t>) return "a non-negative integer";
    if constexpr (std::is_same_v<T, bool>) return "true or false";
    if constexpr (std::is_same_v<T, std::string>) return "a string";
    return "a list of numbers";
  }

  std::string file_;
  YAML::Node node_;
  std::string path_;
  YAML::Node resolved_;
  std::set<std::string> used_;
};

// a list of exactly n numbers, or one number for all
Eigen::VectorXd PerJoint(MapReader& r, const std::string& key, const Eigen::VectorXd& fallback,
                         int n, double scale, bool positive) {
  Eigen::VectorXd v = fallback;
  if (r.Has(key)) {
    const YAML::Node node = r.At(key);
    std::vector<double> values;
    if (node.IsScalar()) {
      values.assign(n, r.Get<double>(key, 0.0));
    } else {
      values = r.Get<std::vector<double>>(key, {});
    }
    if (static_cast<int>(values.size()) != n) {
      r.Fail(node, key, "expected " + std::to_string(n) + " numbers (one per joint) or one number");
    }
    v = Eigen::Map<Eigen::VectorXd>(values.data(), n) * scale;
  } else {
    r.Get<std::vector<double>>(key, std::vector<double>(fallback.data(),
                                                        fallback.data() + fallback.size()));
  }
  for (int i = 0; i < v.size(); ++i) {
    if (!std::isfinite(v(i)) || (positive && !(v(i) > 0.0))) {
      r.Fail(r.At(key), key, positive ? "expected numbers > 0" : "expected finite numbers");
    }
  }
  return v;
}

Eigen::Vector3d Vector3(MapReader& r, const std::string& key, const Eigen::Vector3d& fallback) {
  const std::vector<double> v =
      r.Get<std::vector<double>>(key, {fallback.x(), fallback.y(), fallback.z()});
  if (v.size() != 3 || !std::all_of(v.begin(), v.end(), [](double x) { return std::isfinite(x); })) {
    r.Fail(r.At(key), key, "expected a list of 3 numbers");
  }
  return Eigen::Vector3d(v[0], v[1], v[2]);
}

controller::TaskSpec ReadTask(MapReader& r, int n) {
  using Type = controller::TaskSpec::Type;
  static const std::map<std::string, Type> kTypes = {{"tip_position", Type::kTipPosition},
                                                     {"tip_pose", Type::kTipPose},
                                                     {"joint_tracking", Type::kJointTracking},
                                                     {"voigt", Type::kVoigt},
                                                     {"maxwell", Type::kMaxwell}};
  controller::TaskSpec t;
  const std::string type = r.Require<std::string>("type");
  auto it = kTypes.find(type);
  if (it == kTypes.end()) {
    r.Fail(r.At("type"), "type",
           "expected one of tip_position, tip_pose, joint_tracking, voigt, maxwell; got '" +
               type + "'");
  }
  t.type = it->second;
  switch (t.type) {
    case Type::kTipPosition:
      t.gain_per_s = r.NonNegative("gain_per_s", 50.0);
      break;
    case Type::kTipPose:
      t.gain_per_s = r.NonNegative("gain_per_s", 50.0);
      t.orientation_gain_per_s = r.NonNegative("orientation_gain_per_s", 50.0);
      break;
    case Type::kJointTracking: {
      const int joint = r.Require<int>("joint");
      if (joint < 1 || joint > n) {
        r.Fail(r.At("joint"), "joint", "expected a joint number from 1 to " + std::to_string(n));
      }
      t.joint = joint - 1;
      t.amplitude_rad = r.Number("amplitude_deg", 60.0, 0.0, 360.0, "a number in [0, 360]") * kDeg;
      t.omega_rad_per_s = r.NonNegative("omega_rad_per_s", 2.0);
      t.gain_per_s = r.NonNegative("gain_per_s", 10.0);
      t.fade_in_s = r.NonNegative("fade_in_s", 1.0);
      t.offset_from_start = !r.Has("offset_deg");
      t.offset_rad = r.Get<double>("offset_deg", 0.0) * kDeg;
      break;
    }
    case Type::kVoigt:
    case Type::kMaxwell: {
      t.viscoelastic.Md = PerJoint(r, "Md", Eigen::VectorXd::Constant(n, 2.0), n, 1.0, true);
      t.viscoelastic.Cd = PerJoint(r, "Cd", Eigen::VectorXd::Constant(n, 60.0), n, 1.0, true);
      t.viscoelastic.Kd = PerJoint(r, "Kd", Eigen::VectorXd::Constant(n, 100.0), n, 1.0, true);
      t.joint_limit_spring = r.Get<bool>("joint_limit_spring", true);
      t.spring_sigma_rad = r.Number("spring_sigma_deg", 10.0, 1e-6, 90.0, "a number in (0, 90]") *
                           kDeg;
      break;
    }
  }
  r.Finish();
  return t;
}

// applies "a.b.0.c=value" to the tree
void ApplyOverride(YAML::Node root, const std::string& file, const std::string& assignment) {
  const size_t eq = assignment.find('=');
  if (eq == std::string::npos || eq == 0) {
    throw ScenarioError(file + ": --set '" + assignment + "': expected key.path=value");
  }
  const std::string path = assignment.substr(0, eq);
  YAML::Node value;
  try {
    value = YAML::Load(assignment.substr(eq + 1));
  } catch (const YAML::Exception& e) {
    throw ScenarioError(file + ": --set '" + path + "': the value is not valid YAML: " + e.msg);
  }
  std::vector<std::string> parts;
  std::stringstream ss(path);
  for (std::string part; std::getline(ss, part, '.');) parts.push_back(part);

  // walk down, creating maps for keys that are absent (the strict reader rejects unknown ones)
  std::vector<YAML::Node> chain{root};
  for (size_t i = 0; i + 1 < parts.size(); ++i) {
    YAML::Node cur = chain.back();
    YAML::Node next;
    if (cur.IsSequence()) {
      const bool numeric = !parts[i].empty() && std::all_of(parts[i].begin(), parts[i].end(), ::isdigit);
      const size_t index = numeric ? std::stoul(parts[i]) : cur.size();
      if (!numeric || index >= cur.size()) {
        throw ScenarioError(file + ": --set '" + path + "': '" + parts[i] +
                            "' is not an index of the list (0 to " +
                            std::to_string(cur.size() ? cur.size() - 1 : 0) + ")");
      }
      next = cur[index];
    } else {
      if (!cur[parts[i]]) cur[parts[i]] = YAML::Node(YAML::NodeType::Map);
      next = cur[parts[i]];
    }
    chain.push_back(next);
  }
  YAML::Node parent = chain.back();
  if (parent.IsSequence()) {
    const std::string& last = parts.back();
    const bool numeric = !last.empty() && std::all_of(last.begin(), last.end(), ::isdigit);
    if (!numeric || std::stoul(last) >= parent.size()) {
      throw ScenarioError(file + ": --set '" + path + "': '" + last + "' is not an index of the list");
    }
    parent[std::stoul(last)] = value;
  } else {
    parent[parts.back()] = value;
  }
}

}  // namespace

Scenario ParseScenarioTree(const std::string& text, const std::string& path,
                           const std::vector<std::string>& overrides);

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
  for (const std::string& o : overrides) ApplyOverride(root, path, o);

  s.resolved = YAML::Node(YAML::NodeType::Map);
  MapReader top(path, root, "", s.resolved);
  s.case_name = top.Require<std::string>("case");
  if (s.case_name.empty() ||
      s.case_name.find_first_not_of("ABCDEFGHIJKLMNOPQRSTUVWXYZabcdefghijklmnopqrstuvwxyz0123456789_-") !=
          std::string::npos) {
    top.Fail(top.At("case"), "case", "expected letters, digits, '_' or '-'");
  }
  s.description = top.Get<std::string>("description", "");

  // robot
  MapReader robot = top.Child("robot");
  const std::string urdf = robot.Require<std::string>("urdf");
  const std::filesystem::path base = std::filesystem::path(path).parent_path();
  s.urdf = std::filesystem::path(urdf).is_absolute() ? urdf : (base / urdf).lexically_normal().string();
  std::error_code ec;
  if (!std::filesystem::is_regular_file(s.urdf, ec)) {
    robot.Fail(robot.At("urdf"), "urdf",
               "model file '" + s.urdf + "' does not exist" + (ec ? " (" + ec.message() + ")" : ""));
  }
  const std::filesystem::path absolute = std::filesystem::absolute(s.urdf, ec);
  robot.Record("urdf", (ec ? std::filesystem::path(s.urdf) : absolute).lexically_normal().string());
  s.tool_link = robot.Get<std::string>("tool_link", "pen_tip");
  const std::vector<double> q0 = robot.Require<std::vector<double>>("start_q_deg");
  s.q0 = Eigen::Map<const Eigen::VectorXd>(q0.data(), q0.size()) * kDeg;
  const int n = static_cast<int>(q0.size());
  if (n == 0) robot.Fail(robot.At("start_q_deg"), "start_q_deg", "expected one angle per joint");
  MapReader servo = robot.Child("servo");
  s.servo_kp = PerJoint(servo, "kp", Eigen::VectorXd::Constant(n, 20000.0), n, 1.0, true);
  s.servo_kd = PerJoint(servo, "kd", Eigen::VectorXd::Constant(n, 400.0), n, 1.0, true);
  servo.Finish();
  robot.Finish();

  // simulation
  MapReader simulation = top.Child("simulation");
  s.duration_s = simulation.Number("duration_s", 17.3, 1e-3, 3600.0, "a duration in (0, 3600] s");
  s.controller.period_s =
      simulation.Number("control_period_s", 0.002, 1e-4, 0.1, "a period in [0.0001, 0.1] s");
  s.physics_timestep_s =
      simulation.Number("physics_timestep_s", 0.0005, 1e-5, 0.01, "a timestep in [1e-5, 0.01] s");
  const double ratio = s.controller.period_s / s.physics_timestep_s;
  if (std::abs(ratio - std::round(ratio)) > 1e-6) {
    simulation.Fail(simulation.At("physics_timestep_s"), "physics_timestep_s",
                    "expected a whole fraction of control_period_s");
  }
  s.seed = simulation.Get<uint64_t>("seed", 1);
  MapReader noise = simulation.Child("noise");
  s.noise.q_std_rad = noise.NonNegative("q_std_rad", s.noise.q_std_rad);
  s.noise.q_quantum_rad = noise.NonNegative("q_quantum_rad", s.noise.q_quantum_rad);
  s.noise.qd_std_rad_s = noise.NonNegative("qd_std_rad_s", s.noise.qd_std_rad_s);
  s.noise.tau_std_nm = noise.NonNegative("tau_std_nm", s.noise.tau_std_nm);
  s.noise.tau_quantum_nm = noise.NonNegative("tau_quantum_nm", s.noise.tau_quantum_nm);
  noise.Finish();
  simulation.Finish();

  // the circle
  MapReader circle = top.Child("circle");
  s.controller.circle.radius_m = circle.Number("radius_m", 0.1, 1e-4, 2.0, "a radius in (0, 2] m");
  s.controller.circle.heading = Vector3(circle, "heading", Eigen::Vector3d::UnitX());
  if (std::hypot(s.controller.circle.heading.x(), s.controller.circle.heading.y()) < 1e-9) {
    circle.Fail(circle.At("heading"), "heading", "expected a direction with a horizontal part");
  }
  s.controller.circle.counter_clockwise = circle.Get<bool>("counter_clockwise", true);
  s.controller.circle.duration_s =
      circle.Number("duration_s", s.duration_s, 1e-3, 3600.0, "a duration in (0, 3600] s");
  circle.Finish();

  // controller
  MapReader ctrl = top.Child("controller");
  s.controller.observer_gain_per_s = ctrl.Positive("observer_gain_per_s", 100.0);
  if (s.controller.observer_gain_per_s * s.controller.period_s >= 1.0) {
    ctrl.Fail(ctrl.At("observer_gain_per_s"), "observer_gain_per_s",
              "expected a gain below 1 / control_period_s");
  }
  s.controller.velocity_limit_fraction =
      ctrl.Number("velocity_limit_fraction", 0.95, 1e-3, 1.0, "a fraction in (0, 1]");
  if (ctrl.Has("acceleration_limits_rad_s2")) {
    s.controller.acceleration_limits =
        PerJoint(ctrl, "acceleration_limits_rad_s2", Eigen::VectorXd(), n, 1.0, true);
  } else {
    ctrl.Get<std::vector<double>>("acceleration_limits_rad_s2", {});
  }
  MapReader dls = ctrl.Child("dls");
  s.controller.dls.epsilon = dls.NonNegative("epsilon", s.controller.dls.epsilon);
  s.controller.dls.lambda_max = dls.NonNegative("lambda_max", s.controller.dls.lambda_max);
  dls.Finish();
  ctrl.Finish();

  // tasks, highest priority first
  if (!top.Has("tasks")) top.Fail(root, "tasks", "required key is missing");
  const YAML::Node tasks = top.Raw("tasks");
  if (!tasks.IsSequence() || tasks.size() == 0) {
    top.Fail(tasks, "tasks", "expected a list of task levels, highest priority first");
  }
  YAML::Node resolved_tasks(YAML::NodeType::Sequence);
  for (size_t i = 0; i < tasks.size(); ++i) {
    YAML::Node rt(YAML::NodeType::Map);
    MapReader r(path, tasks[i], "tasks." + std::to_string(i), rt);
    s.controller.tasks.push_back(ReadTask(r, n));
    resolved_tasks.push_back(rt);
  }
  s.resolved["tasks"] = resolved_tasks;
  try {
    for (size_t i = 0; i < s.controller.tasks.size(); ++i) {
      const controller::TaskSpec& t = s.controller.tasks[i];
      if (i == 0 && t.type != controller::TaskSpec::Type::kTipPosition &&
          t.type != controller::TaskSpec::Type::kTipPose) {
        throw std::invalid_argument("the first level must be tip_position or tip_pose");
      }
      if (i > 0 && (t.type == controller::TaskSpec::Type::kTipPosition ||
                    t.type == controller::TaskSpec::Type::kTipPose)) {
        throw std::invalid_argument("only the first level may be the circle task");
      }
      if (t.is_compliance() && i + 1 != s.controller.tasks.size()) {
        throw std::invalid_argument("a compliance level (voigt, maxwell) must be the last level");
      }
    }
  } catch (const std::invalid_argument& e) {
    top.Fail(tasks, "tasks", e.what());
  }

  // pushes
  const YAML::Node pushes = top.Raw("pushes");
  YAML::Node resolved_pushes(YAML::NodeType::Sequence);
  if (pushes && !pushes.IsNull()) {
    if (!pushes.IsSequence()) top.Fail(pushes, "pushes", "expected a list of pushes");
    for (size_t i = 0; i < pushes.size(); ++i) {
      YAML::Node rp(YAML::NodeType::Map);
      MapReader r(path, pushes[i], "pushes." + std::to_string(i), rp);
      PushSpec p;
      p.start_s = r.Number("start_s", 0.0, 0.0, 3600.0, "a time in [0, 3600] s");
      p.duration_s = r.Number("duration_s", 0.45, 1e-3, 60.0, "a duration in (0, 60] s");
      p.body = r.Require<std::string>("body");
      p.point_m = Vector3(r, "point_m", Eigen::Vector3d::Zero());
      p.force_n = Vector3(r, "force_n", Eigen::Vector3d::Zero());
      if (p.force_n.norm() > 2000.0) {
        r.Fail(r.At("force_n"), "force_n", "expected a force of at most 2000 N");
      }
      p.profile = r.Get<std::string>("profile", "half_sine");
      if (p.profile != "half_sine" && p.profile != "constant") {
        r.Fail(r.At("profile"), "profile", "expected half_sine or constant");
      }
      r.Finish();
      s.pushes.push_back(p);
      resolved_pushes.push_back(rp);
    }
  }
  s.resolved["pushes"] = resolved_pushes;

  // repetitions
  MapReader reps = top.Child("repetitions");
  MapReader jitter = reps.Child("jitter");
  s.jitter.time_s = jitter.Number("time_s", 0.10, 0.0, 10.0, "a time in [0, 10] s");
  s.jitter.amplitude_fraction =
      jitter.Number("amplitude_fraction", 0.10, 0.0, 0.99, "a fraction in [0, 0.99]");
  s.jitter.direction_deg =
      jitter.Number("direction_deg", 10.0, 0.0, 180.0, "an angle in [0, 180] deg");
  jitter.Finish();
  reps.Finish();
  top.Finish();
  return s;
}

void ValidateAgainstRobot(const Scenario& s, const controller::RobotModel& robot) {
  if (s.q0.size() != robot.n) {
    throw ScenarioError(s.file + ": 'robot.start_q_deg': expected " + std::to_string(robot.n) +
                        " angles, one per joint of " + s.urdf + "; got " +
                        std::to_string(s.q0.size()));
  }
  for (int i = 0; i < robot.n; ++i) {
    const auto& lim = robot.limits[i];
    if (s.q0(i) <= lim.lower || s.q0(i) >= lim.upper) {
      std::ostringstream msg;
      msg << s.file << ": 'robot.start_q_deg': joint " << i + 1 << " at " << s.q0(i) / kDeg
          << " deg is outside its range (" << lim.lower / kDeg << ", " << lim.upper / kDeg
          << ") deg";
      throw ScenarioError(msg.str());
    }
  }
  for (size_t k = 0; k < s.pushes.size(); ++k) {
    if (!robot.has_frame(s.pushes[k].body)) {
      std::string bodies;
      for (const std::string& b : robot.body_links) bodies += (bodies.empty() ? "" : ", ") + b;
      throw ScenarioError(s.file + ": 'pushes." + std::to_string(k) + ".body': '" +
                          s.pushes[k].body + "' is not a link of the robot; links: " + bodies);
    }
  }
  if (!robot.has_frame(s.tool_link)) {
    throw ScenarioError(s.file + ": 'robot.tool_link': '" + s.tool_link + "' is not a link of " +
                        s.urdf);
  }
}

}  // namespace sim
