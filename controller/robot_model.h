// A serial robot built from a URDF: the constant model of the controller.
//
// The model is the chain of revolute joints from the URDF's root link to a chosen tool link.
// Links rigidly attached to a chain body (fixed joints, side branches without moving joints) are
// merged into that body. Every link of the URDF that is rigidly attached to a chain body can be
// used as a frame (for Jacobians), so nothing about a particular robot is compiled in.
//
// Frames: W is the world = the URDF's root link frame, z up, gravity (0, 0, -9.81) m/s^2.
// Body i (1..n) is the child link frame of joint i, whose local z is not assumed: the joint axis
// is read from the URDF.
//
// Drive parameters: joint viscous damping and Coulomb friction come from <dynamics damping
// friction>; the rotor inertia reflected through the gear (MuJoCo's "armature") comes from the
// URDF's <transmission> elements: armature = mechanicalReduction^2 * rotorInertia, see README.
#pragma once

#include <Eigen/Dense>
#include <stdexcept>
#include <string>
#include <vector>

namespace controller {

struct JointLimits {
  double lower = 0.0;     // rad
  double upper = 0.0;     // rad
  double velocity = 0.0;  // rad/s
  double effort = 0.0;    // N m
};

// A frame rigidly attached to a chain body: X_body_frame is its pose in the body frame.
struct FrameRef {
  int body = 0;  // 0 = the fixed root, 1..n = child body of joint i
  Eigen::Isometry3d X_body_frame = Eigen::Isometry3d::Identity();
};

struct RobotModel {
  int n = 0;           // number of revolute joints on the chain
  std::string source;  // file the model was read from
  std::string root_link, tool_link;
  std::vector<std::string> joint_names;
  std::vector<std::string> body_links;  // URDF link name of body i (index 0 = root)

  // kinematics: X_parent_joint[i] is body i's pose in body i-1 at q_i = 0
  std::vector<Eigen::Isometry3d> X_parent_joint;
  std::vector<Eigen::Vector3d> axis;  // unit joint axis in body i

  // inertia of body i (merged rigid links), in body i: mass kg, com m, inertia about com kg m^2
  std::vector<double> mass;
  std::vector<Eigen::Vector3d> com;
  std::vector<Eigen::Matrix3d> inertia;

  std::vector<JointLimits> limits;
  Eigen::VectorXd damping;   // N m s/rad (drive viscous friction)
  Eigen::VectorXd friction;  // N m (drive Coulomb friction)
  Eigen::VectorXd armature;  // kg m^2 (reflected rotor inertia)

  Eigen::Vector3d gravity{0.0, 0.0, -9.81};  // m/s^2, in W
  FrameRef tool;                             // the tool frame (tool_link)

  // Frame of any URDF link rigidly attached to the chain; throws if unknown.
  FrameRef frame(const std::string& link_name) const;
  bool has_frame(const std::string& link_name) const;

  Eigen::VectorXd lower() const;
  Eigen::VectorXd upper() const;
  Eigen::VectorXd velocity_limits() const;
  Eigen::VectorXd effort_limits() const;

  std::vector<std::pair<std::string, FrameRef>> frames;  // every attached link
};

// a tool link the URDF does not have (the message names the file and lists its links)
class UnknownToolLink : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

// Reads the chain from root to tool_link. Throws std::runtime_error naming the file and what is
// wrong (unparsable URDF, unknown tool link (UnknownToolLink), non-revolute moving joint, missing
// or non-physical inertia, missing limits).
RobotModel LoadUrdf(const std::string& path, const std::string& tool_link);
RobotModel ParseUrdf(const std::string& xml, const std::string& tool_link,
                     const std::string& source_name);

}  // namespace controller
