#include "controller/tasks.h"

#include <algorithm>
#include <string>

#include "controller/parameter_error.h"

namespace controller {
namespace {

void NonNegative(double v, const char* key) {
  if (!(v >= 0.0) || !std::isfinite(v)) throw ParameterError(key, "expected a number >= 0");
}

}  // namespace

void TipPositionParams::Validate() const { NonNegative(gain_per_s, "gain_per_s"); }

void TipPoseParams::Validate() const {
  NonNegative(gain_per_s, "gain_per_s");
  NonNegative(orientation_gain_per_s, "orientation_gain_per_s");
}

void JointTrackingParams::Validate(int n) const {
  if (joint < 0 || joint >= n) {
    throw ParameterError("joint", "expected a joint number from 1 to " + std::to_string(n));
  }
  if (!(amplitude_rad >= 0.0 && amplitude_rad <= 2.0 * M_PI)) {
    throw ParameterError("amplitude_deg", "expected a number in [0, 360]");
  }
  NonNegative(omega_rad_per_s, "omega_rad_per_s");
  NonNegative(gain_per_s, "gain_per_s");
  NonNegative(fade_in_s, "fade_in_s");
  if (offset_rad && !std::isfinite(*offset_rad))
    throw ParameterError("offset_deg", "expected a number");
}

void ComplianceParams::Validate(int n) const {
  law.Validate(n);
  if (!(spring_sigma_rad >= 1e-6 * M_PI / 180.0 && spring_sigma_rad <= M_PI / 2.0)) {
    throw ParameterError("spring_sigma_deg", "expected a number in (0, 90]");
  }
}

int TaskDimension(const TaskParams& params) {
  switch (params.index()) {
    case 0:
      return 3;  // tip position
    case 1:
      return 6;  // tip pose
    case 2:
      return 1;  // joint tracking
    default:
      return 0;  // compliance
  }
}

bool IsReferenceTask(const TaskParams& params) {
  return std::holds_alternative<TipPositionParams>(params) ||
         std::holds_alternative<TipPoseParams>(params);
}

void ValidateTaskStack(const std::vector<TaskParams>& tasks, int n) {
  if (tasks.empty())
    throw ParameterError("tasks", "expected a list of task levels, highest priority first");
  for (size_t i = 0; i < tasks.size(); ++i) {
    if (i == 0 && !IsReferenceTask(tasks[i])) {
      throw ParameterError("tasks", "the first level must be tip_position or tip_pose");
    }
    if (i > 0 && IsReferenceTask(tasks[i])) {
      throw ParameterError("tasks", "only the first level may be the circle task");
    }
    if (std::holds_alternative<ComplianceParams>(tasks[i]) && i + 1 != tasks.size()) {
      throw ParameterError("tasks", "a compliance level (voigt, maxwell) must be the last level");
    }
  }
  for (size_t i = 0; i < tasks.size(); ++i) {
    try {
      std::visit(
          [n](const auto& p) {
            using T = std::decay_t<decltype(p)>;
            if constexpr (std::is_same_v<T, JointTrackingParams> ||
                          std::is_same_v<T, ComplianceParams>) {
              p.Validate(n);
            } else {
              p.Validate();
            }
          },
          tasks[i]);
    } catch (const ParameterError& e) {
      throw e.Within("tasks." + std::to_string(i));
    }
  }
}

const ComplianceParams* FindCompliance(const std::vector<TaskParams>& tasks) {
  for (const TaskParams& t : tasks) {
    if (const auto* c = std::get_if<ComplianceParams>(&t)) return c;
  }
  return nullptr;
}

// --- tip position and pose ---

TipTask::TipTask(const RobotModel& model, const TipPositionParams& params)
    : model_(model), pose_(false), gain_(params.gain_per_s), orientation_gain_(0.0) {}

TipTask::TipTask(const RobotModel& model, const TipPoseParams& params)
    : model_(model),
      pose_(true),
      gain_(params.gain_per_s),
      orientation_gain_(params.orientation_gain_per_s) {}

void TipTask::Reset(const Eigen::VectorXd&, const RobotData& data) {
  R_d_ = FramePose(data, model_.tool).linear();
}

void TipTask::Update(const TaskInput& in, LevelInput& out) {
  const Eigen::Vector3d &p_d = in.p_desired, &v_d = in.v_desired;
  const Eigen::Isometry3d X = FramePose(in.data, model_.tool);
  if (!pose_) {
    PointJacobian(model_, in.data, model_.tool.body, X.translation(), out.J);
    out.xd = v_d + gain_ * (p_d - X.translation());
    return;
  }
  // the orientation error as the rotation vector of R_d R^T
  FrameJacobian(model_, in.data, model_.tool, out.J);
  const Eigen::AngleAxisd error(R_d_ * X.linear().transpose());
  out.xd.head<3>() = v_d + gain_ * (p_d - X.translation());
  out.xd.tail<3>() = orientation_gain_ * error.angle() * error.axis();
}

// --- joint tracking ---

void JointTrackingTask::Reset(const Eigen::VectorXd& q0, const RobotData&) {
  offset_ = params_.offset_rad ? *params_.offset_rad : q0(params_.joint);
}

void JointTrackingTask::Update(const TaskInput& in, LevelInput& out) {
  const double t = in.t;
  // faded amplitude a(t) and its rate
  double a = params_.amplitude_rad, da = 0.0;
  if (params_.fade_in_s > 0.0 && t < params_.fade_in_s) {
    const double u = std::max(0.0, t / params_.fade_in_s);
    a *= u * u * u * (10.0 + u * (-15.0 + 6.0 * u));
    da = params_.amplitude_rad * 30.0 * u * u * (1.0 - u) * (1.0 - u) / params_.fade_in_s;
  }
  const double w = params_.omega_rad_per_s;
  const double sine = std::sin(w * t), cosine = std::cos(w * t);
  const double q_d = offset_ + a * sine;
  const double qd_d = a * w * cosine + da * sine;
  out.J.setZero();
  out.J(0, params_.joint) = 1.0;
  out.xd(0) = qd_d + params_.gain_per_s * (q_d - in.q(params_.joint));
}

// --- compliance ---

ComplianceTask::ComplianceTask(const RobotModel& model, const ComplianceParams& params)
    : params_(params),
      law_(params.model, params.law),
      q_min_(model.lower()),
      q_max_(model.upper()),
      tau_max_(model.effort_limits()),
      tau_s_(Eigen::VectorXd::Zero(model.n)) {}

void ComplianceTask::Update(const TaskInput& in, LevelInput& out) {
  if (params_.joint_limit_spring) {
    JointLimitSpring(in.q, q_min_, q_max_, tau_max_, params_.spring_sigma_rad, tau_s_);
  }
  law_.Update(in.dt, in.tau_ext_hat, tau_s_);
  out.xd = law_.velocity();
}

}  // namespace controller
