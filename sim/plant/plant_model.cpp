#include "sim/plant/plant_model.h"

#include <tinyxml.h>

#include <cmath>
#include <cstdlib>
#include <fstream>
#include <map>
#include <sstream>
#include <stdexcept>

#include "controller/parameter_error.h"
#include "sim/plant/scene.h"

namespace sim {
namespace {

// a number in an attribute of `e` (or in the text of its child `attribute` when `text`)
double ReadNumber(const TiXmlElement* e, const char* attribute, const std::string& where,
                  bool text = false) {
  const TiXmlElement* child = text && e != nullptr ? e->FirstChildElement(attribute) : nullptr;
  const char* value = e == nullptr
                          ? nullptr
                          : (text ? (child ? child->GetText() : nullptr) : e->Attribute(attribute));
  if (value == nullptr) return 0.0;
  char* end = nullptr;
  const double v = std::strtod(value, &end);
  if (end == value || !std::isfinite(v)) {
    throw std::runtime_error(where + ": '" + attribute + "' must be a number, got '" + value + "'");
  }
  return v;
}

}  // namespace

Eigen::VectorXd PlantModel::Column(double PlantJoint::*field) const {
  Eigen::VectorXd v(n());
  for (int i = 0; i < n(); ++i) v(i) = joints[i].*field;
  return v;
}

void ModelMismatch::Validate(int n) const {
  using controller::ParameterError;
  if (link_mass_scale.size() != 0 && link_mass_scale.size() != n) {
    throw ParameterError("link_mass_scale", "expected " + std::to_string(n) +
                                                " numbers (one per joint) or one number; got " +
                                                std::to_string(link_mass_scale.size()));
  }
  for (int i = 0; i < link_mass_scale.size(); ++i) {
    if (!(link_mass_scale(i) > 0.0 && link_mass_scale(i) <= 10.0)) {
      throw ParameterError("link_mass_scale", "expected factors in (0, 10]");
    }
  }
  if (!(tool_mass_scale > 0.0 && tool_mass_scale <= 10.0))
    throw ParameterError("tool_mass_scale", "expected a factor in (0, 10]");
  if (!(friction_scale >= 0.0 && friction_scale <= 100.0))
    throw ParameterError("friction_scale", "expected a factor in [0, 100]");
}

void ApplyMismatch(const ModelMismatch& mismatch, PlantModel* plant) {
  plant->link_mass_scale = mismatch.link_mass_scale;
  plant->tool_mass_scale = mismatch.tool_mass_scale;
  for (PlantJoint& joint : plant->joints) {
    joint.damping *= mismatch.friction_scale;
    joint.friction *= mismatch.friction_scale;
  }
}

std::map<std::string, PlantJoint> ReadDrives(const std::string& xml, const std::string& urdf_path) {
  // the drives, by joint name
  TiXmlDocument doc;
  doc.Parse(xml.c_str());
  if (doc.Error())
    throw std::runtime_error(urdf_path + ": cannot read the URDF: " + doc.ErrorDesc());
  const TiXmlElement* robot = doc.FirstChildElement("robot");
  if (robot == nullptr) throw std::runtime_error(urdf_path + ": no <robot> element");
  std::map<std::string, PlantJoint> by_name;
  for (const TiXmlElement* j = robot->FirstChildElement("joint"); j;
       j = j->NextSiblingElement("joint")) {
    if (j->Attribute("name") == nullptr) continue;
    PlantJoint& joint = by_name[j->Attribute("name")];
    const std::string where = urdf_path + ": joint '" + std::string(j->Attribute("name")) + "'";
    const TiXmlElement* limit = j->FirstChildElement("limit");
    joint.velocity = ReadNumber(limit, "velocity", where);
    joint.effort = ReadNumber(limit, "effort", where);
    joint.damping = ReadNumber(j->FirstChildElement("dynamics"), "damping", where);
    joint.friction = ReadNumber(j->FirstChildElement("dynamics"), "friction", where);
  }
  for (const TiXmlElement* t = robot->FirstChildElement("transmission"); t;
       t = t->NextSiblingElement("transmission")) {
    const TiXmlElement* joint = t->FirstChildElement("joint");
    if (joint == nullptr || joint->Attribute("name") == nullptr) continue;
    const std::string where =
        urdf_path + ": transmission of joint '" + std::string(joint->Attribute("name")) + "'";
    const TiXmlElement* actuator = t->FirstChildElement("actuator");
    const double reduction = ReadNumber(actuator, "mechanicalReduction", where, true);
    by_name[joint->Attribute("name")].armature =
        reduction * reduction * ReadNumber(actuator, "rotorInertia", where, true);
  }

  return by_name;
}

PlantModel ReadPlantModel(const std::string& urdf_path, const std::string& tool_link) {
  PlantModel plant;
  plant.urdf = urdf_path;
  plant.tool_link = tool_link;

  std::ifstream file(urdf_path, std::ios::binary);
  if (!file) throw std::runtime_error(urdf_path + ": cannot read the URDF");
  std::stringstream text;
  text << file.rdbuf();
  std::map<std::string, PlantJoint> by_name = ReadDrives(text.str(), urdf_path);

  // the joints as MuJoCo imports them, in its order
  const std::shared_ptr<const mjModel> imported = ImportUrdf(urdf_path);
  const mjModel* m = imported.get();
  for (int j = 0; j < m->njnt; ++j) {
    if (m->jnt_type[j] != mjJNT_HINGE)
      throw std::runtime_error(urdf_path + ": only revolute joints are supported");
    PlantJoint joint = by_name[mj_id2name(m, mjOBJ_JOINT, j)];
    joint.name = mj_id2name(m, mjOBJ_JOINT, j);
    joint.lower = m->jnt_limited[j] ? m->jnt_range[2 * j] : -INFINITY;
    joint.upper = m->jnt_limited[j] ? m->jnt_range[2 * j + 1] : INFINITY;
    if (!(joint.velocity > 0.0) || !(joint.effort > 0.0)) {
      throw std::runtime_error(urdf_path + ": joint '" + joint.name +
                               "' needs <limit velocity effort> > 0");
    }
    plant.joints.push_back(joint);
  }
  if (mj_name2id(m, mjOBJ_BODY, tool_link.c_str()) < 0) {
    throw std::runtime_error(urdf_path + ": no link '" + tool_link + "'");
  }
  return plant;
}

}  // namespace sim
