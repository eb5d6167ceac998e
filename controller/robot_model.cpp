#include "controller/robot_model.h"

#include <console_bridge/console.h>
#include <tinyxml.h>
#include <urdf_parser/urdf_parser.h>

#include <cmath>
#include <fstream>
#include <limits>
#include <map>
#include <mutex>
#include <set>
#include <sstream>
#include <stdexcept>

namespace controller {
namespace {

[[noreturn]] void Fail(const std::string& source, const std::string& what) {
  throw std::runtime_error(source + ": " + what);
}

Eigen::Isometry3d ToIsometry(const urdf::Pose& pose) {
  Eigen::Isometry3d X = Eigen::Isometry3d::Identity();
  X.linear() =
      Eigen::Quaterniond(pose.rotation.w, pose.rotation.x, pose.rotation.y, pose.rotation.z)
          .normalized()
          .toRotationMatrix();
  X.translation() = Eigen::Vector3d(pose.position.x, pose.position.y, pose.position.z);
  return X;
}

// collects what urdfdom reports through console_bridge, so errors carry its own words
class CapturingHandler : public console_bridge::OutputHandler {
 public:
  void log(const std::string& text, console_bridge::LogLevel level, const char*, int) override {
    if (level >= console_bridge::CONSOLE_BRIDGE_LOG_WARN)
      messages += (messages.empty() ? "" : "; ") + text;
  }
  std::string messages;
};

struct Drive {
  double reduction = 0.0;
  double rotor_inertia = 0.0;
};

// reads <transmission> elements: joint name -> reduction and rotor inertia
std::map<std::string, Drive> ParseTransmissions(const std::string& xml, const std::string& source) {
  std::map<std::string, Drive> drives;
  TiXmlDocument doc;
  doc.Parse(xml.c_str());
  const TiXmlElement* robot = doc.FirstChildElement("robot");
  if (robot == nullptr) return drives;
  for (const TiXmlElement* t = robot->FirstChildElement("transmission"); t != nullptr;
       t = t->NextSiblingElement("transmission")) {
    const TiXmlElement* joint = t->FirstChildElement("joint");
    const TiXmlElement* actuator = t->FirstChildElement("actuator");
    if (joint == nullptr || joint->Attribute("name") == nullptr || actuator == nullptr) continue;
    Drive drive;
    auto read = [&](const char* tag, double* value) {
      const TiXmlElement* e = actuator->FirstChildElement(tag);
      if (e == nullptr || e->GetText() == nullptr) return;
      char* end = nullptr;
      *value = std::strtod(e->GetText(), &end);
      if (end == e->GetText() || !std::isfinite(*value) || *value < 0.0) {
        Fail(source, std::string("transmission of joint '") + joint->Attribute("name") + "': <" +
                         tag + "> must be a non-negative number, got '" + e->GetText() + "'");
      }
    };
    read("mechanicalReduction", &drive.reduction);
    read("rotorInertia", &drive.rotor_inertia);
    drives[joint->Attribute("name")] = drive;
  }
  return drives;
}

void CheckInertial(const urdf::Link& link, const std::string& source) {
  const urdf::Inertial& in = *link.inertial;
  Eigen::Matrix3d I;
  I << in.ixx, in.ixy, in.ixz, in.ixy, in.iyy, in.iyz, in.ixz, in.iyz, in.izz;
  const std::string where = "link '" + link.name + "' <inertial>: ";
  if (!std::isfinite(in.mass) || in.mass < 0.0) Fail(source, where + "mass must be >= 0");
  if (!I.allFinite()) Fail(source, where + "inertia must be finite");
  Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> es(I);
  const Eigen::Vector3d p = es.eigenvalues();
  const double tol = 1e-12 * std::max(1.0, p.cwiseAbs().maxCoeff());
  if (p.minCoeff() < -tol) Fail(source, where + "inertia tensor is not positive semi-definite");
  if (p(0) + p(1) < p(2) - tol) {
    Fail(source, where + "principal moments violate the triangle inequality (A + B >= C)");
  }
}

}  // namespace

RobotModel LoadUrdf(const std::string& path, const std::string& tool_link) {
  std::ifstream file(path);
  if (!file) Fail(path, "cannot open URDF file");
  std::stringstream buffer;
  buffer << file.rdbuf();
  return ParseUrdf(buffer.str(), tool_link, path);
}

RobotModel ParseUrdf(const std::string& xml, const std::string& tool_link,
                     const std::string& source) {
  // parse with urdfdom, capturing its messages (the handler is process-global)
  urdf::ModelInterfaceSharedPtr urdf;
  CapturingHandler handler;
  {
    static std::mutex mutex;
    std::lock_guard<std::mutex> lock(mutex);
    console_bridge::useOutputHandler(&handler);
    urdf = urdf::parseURDF(xml);
    console_bridge::restorePreviousOutputHandler();
  }
  if (!urdf) {
    Fail(source, "urdfdom could not parse the URDF" +
                     (handler.messages.empty() ? "" : ": " + handler.messages));
  }

  RobotModel model;
  model.source = source;
  model.root_link = urdf->getRoot()->name;
  model.tool_link = tool_link;
  urdf::LinkConstSharedPtr tool = urdf->getLink(tool_link);
  if (!tool) {
    std::vector<urdf::LinkSharedPtr> links;
    urdf->getLinks(links);
    std::string names;
    for (const auto& link : links) names += (names.empty() ? "" : ", ") + link->name;
    throw UnknownToolLink(source + ": tool link '" + tool_link +
                          "' is not a link of the URDF; links: " + names);
  }

  // the chain's moving joints, root to tool
  std::vector<urdf::JointConstSharedPtr> chain;
  std::set<std::string> on_the_way;  // urdfdom lets some cycles through (found by the fuzzer)
  for (urdf::LinkConstSharedPtr link = tool; link->getParent(); link = link->getParent()) {
    if (!on_the_way.insert(link->name).second) {
      Fail(source, "the links form a cycle through '" + link->name + "': a URDF is a tree");
    }
    const urdf::JointConstSharedPtr& j = link->parent_joint;
    if (j->type == urdf::Joint::FIXED) continue;
    if (j->type != urdf::Joint::REVOLUTE && j->type != urdf::Joint::CONTINUOUS) {
      Fail(source, "joint '" + j->name + "' on the chain to '" + tool_link +
                       "' is not revolute (only revolute chains are supported)");
    }
    chain.insert(chain.begin(), j);
  }
  if (chain.empty()) Fail(source, "no moving joint between root and '" + tool_link + "'");
  const int n = static_cast<int>(chain.size());
  model.n = n;

  std::map<std::string, int> body_of_joint_child;  // child link of a chain joint -> body
  for (int i = 0; i < n; ++i) body_of_joint_child[chain[i]->child_link_name] = i + 1;

  // place every link on a body, with its pose in that body
  std::map<std::string, FrameRef> placed;
  std::vector<urdf::LinkSharedPtr> links;
  urdf->getLinks(links);
  for (const urdf::LinkSharedPtr& link : links) {
    Eigen::Isometry3d X = Eigen::Isometry3d::Identity();
    urdf::LinkConstSharedPtr l = link;
    int body = -1;
    for (size_t steps = 0;; ++steps) {
      if (l->name == model.root_link) {
        body = 0;
        break;
      }
      auto it = body_of_joint_child.find(l->name);
      if (it != body_of_joint_child.end()) {
        body = it->second;
        break;
      }
      if (steps > urdf->links_.size() || !l->parent_joint || !l->getParent()) {
        Fail(source,
             "link '" + link->name + "' does not hang on the tree from '" + model.root_link + "'");
      }
      const urdf::JointConstSharedPtr& j = l->parent_joint;
      if (j->type != urdf::Joint::FIXED) break;  // a moving side branch: not part of the model
      X = ToIsometry(j->parent_to_joint_origin_transform) * X;
      l = l->getParent();
    }
    if (body < 0) {
      if (link->inertial && link->inertial->mass > 0.0) {
        Fail(source, "link '" + link->name +
                         "' has mass but hangs on a moving joint that is not on the chain to '" +
                         tool_link + "'");
      }
      continue;
    }
    placed[link->name] = FrameRef{body, X};
  }

  // chain kinematics, limits and drives
  const std::map<std::string, Drive> drives = ParseTransmissions(xml, source);
  model.damping = Eigen::VectorXd::Zero(n);
  model.friction = Eigen::VectorXd::Zero(n);
  model.armature = Eigen::VectorXd::Zero(n);
  model.body_links.push_back(model.root_link);
  for (int i = 0; i < n; ++i) {
    const urdf::Joint& j = *chain[i];
    const urdf::LinkConstSharedPtr parent = urdf->getLink(j.parent_link_name);
    const FrameRef& parent_frame = placed.at(parent->name);
    model.joint_names.push_back(j.name);
    model.body_links.push_back(j.child_link_name);
    model.X_parent_joint.push_back(parent_frame.X_body_frame *
                                   ToIsometry(j.parent_to_joint_origin_transform));
    Eigen::Vector3d axis(j.axis.x, j.axis.y, j.axis.z);
    if (axis.norm() < 1e-9) Fail(source, "joint '" + j.name + "' has a zero <axis>");
    model.axis.push_back(axis.normalized());

    if (!j.limits) Fail(source, "joint '" + j.name + "' has no <limit>");
    JointLimits lim;
    lim.lower = j.type == urdf::Joint::CONTINUOUS ? -std::numeric_limits<double>::infinity()
                                                  : j.limits->lower;
    lim.upper = j.type == urdf::Joint::CONTINUOUS ? std::numeric_limits<double>::infinity()
                                                  : j.limits->upper;
    lim.velocity = j.limits->velocity;
    lim.effort = j.limits->effort;
    if (!(lim.lower < lim.upper)) Fail(source, "joint '" + j.name + "': <limit> lower >= upper");
    if (!(lim.velocity > 0.0)) Fail(source, "joint '" + j.name + "': <limit velocity> must be > 0");
    if (!(lim.effort > 0.0)) Fail(source, "joint '" + j.name + "': <limit effort> must be > 0");
    model.limits.push_back(lim);
    if (j.dynamics) {
      model.damping(i) = j.dynamics->damping;
      model.friction(i) = j.dynamics->friction;
    }
    auto d = drives.find(j.name);
    if (d != drives.end()) {
      model.armature(i) = d->second.reduction * d->second.reduction * d->second.rotor_inertia;
    }
  }

  // merge the inertia of each body's links: mass, com and inertia about the com, in the body
  model.mass.assign(n + 1, 0.0);
  model.com.assign(n + 1, Eigen::Vector3d::Zero());
  model.inertia.assign(n + 1, Eigen::Matrix3d::Zero());
  std::vector<Eigen::Vector3d> first_moment(n + 1, Eigen::Vector3d::Zero());
  for (const auto& [name, ref] : placed) {
    const urdf::LinkConstSharedPtr link = urdf->getLink(name);
    if (!link->inertial) continue;
    CheckInertial(*link, source);
    const Eigen::Isometry3d X = ref.X_body_frame * ToIsometry(link->inertial->origin);
    model.mass[ref.body] += link->inertial->mass;
    first_moment[ref.body] += link->inertial->mass * X.translation();
  }
  for (int b = 0; b <= n; ++b) {
    if (model.mass[b] > 0.0) model.com[b] = first_moment[b] / model.mass[b];
  }
  for (const auto& [name, ref] : placed) {
    const urdf::LinkConstSharedPtr link = urdf->getLink(name);
    if (!link->inertial) continue;
    const urdf::Inertial& in = *link->inertial;
    const Eigen::Isometry3d X = ref.X_body_frame * ToIsometry(in.origin);
    Eigen::Matrix3d I;
    I << in.ixx, in.ixy, in.ixz, in.ixy, in.iyy, in.iyz, in.ixz, in.iyz, in.izz;
    const Eigen::Vector3d d = X.translation() - model.com[ref.body];
    model.inertia[ref.body] +=
        X.linear() * I * X.linear().transpose() +
        in.mass * (d.squaredNorm() * Eigen::Matrix3d::Identity() - d * d.transpose());
  }
  for (int b = 1; b <= n; ++b) {
    if (!(model.mass[b] > 0.0)) {
      Fail(source, "body of joint '" + model.joint_names[b - 1] + "' (link '" +
                       model.body_links[b] + "') has no mass: missing <inertial>");
    }
  }

  for (const auto& [name, ref] : placed) model.frames.emplace_back(name, ref);
  model.tool = model.frame(tool_link);
  return model;
}

bool RobotModel::has_frame(const std::string& link_name) const {
  for (const auto& [name, ref] : frames) {
    if (name == link_name) return true;
  }
  return false;
}

FrameRef RobotModel::frame(const std::string& link_name) const {
  for (const auto& [name, ref] : frames) {
    if (name == link_name) return ref;
  }
  throw std::runtime_error(source + ": link '" + link_name + "' is not attached to the chain");
}

namespace {
template <typename F>
Eigen::VectorXd Collect(const std::vector<JointLimits>& limits, F f) {
  Eigen::VectorXd v(limits.size());
  for (size_t i = 0; i < limits.size(); ++i) v(i) = f(limits[i]);
  return v;
}
}  // namespace

Eigen::VectorXd RobotModel::lower() const {
  return Collect(limits, [](const JointLimits& l) { return l.lower; });
}
Eigen::VectorXd RobotModel::upper() const {
  return Collect(limits, [](const JointLimits& l) { return l.upper; });
}
Eigen::VectorXd RobotModel::velocity_limits() const {
  return Collect(limits, [](const JointLimits& l) { return l.velocity; });
}
Eigen::VectorXd RobotModel::effort_limits() const {
  return Collect(limits, [](const JointLimits& l) { return l.effort; });
}

}  // namespace controller
