// The MuJoCo scene: the robot generated from the same URDF the controller reads, plus a table,
// the whiteboard, lights and named cameras. No actuators: the simulated drives apply their torques
// as the joints' applied forces (simulated_robot.h; MuJoCo's actuation stage was 8 % of its work).
//
// The robot part is not kept by hand. MuJoCo 2.2 imports the URDF (with fusestatic off, so the
// tool links and the pen tip stay bodies of their own, and visuals kept), and the imported
// model's bodies, inertias, joints, visual and collision geoms are written out as MJCF at full
// precision (MuJoCo's own mj_saveLastXML rounds to 6 digits, which would make the two models
// disagree by 1e-6). Links fixed to another are folded into its body (LinkFrame, below): one
// rigid body, its inertia their sum, simulated as before at a fraction of the cost. The rotor
// inertias of the URDF's transmissions, which MuJoCo's URDF importer ignores, become the joints'
// armature. Joint damping and friction are not given to MuJoCo: the emulated drives apply them
// (simulated_robot.h), so the link-side joint torque is known exactly.
#pragma once

#include <mujoco/mujoco.h>

#include <Eigen/Dense>
#include <memory>
#include <string>
#include <vector>

#include "sim/plant/plant_model.h"

namespace sim {

// the geom group of the URDF's collision geometry: not drawn (MuJoCo draws groups 0 to 2); the
// links' surfaces, which only the hands touch (hands.h)
constexpr int kCollisionGroup = 3;

// the site group of the links folded into the body of another (ComposeSceneXml): not drawn
constexpr int kLinkSiteGroup = 5;

// A link of the robot in a scene. A link that a joint moves is a body of its own; a link rigidly
// fixed to another (the base to the world, the tool's links to the last link) is part of that
// body, where a site of its name keeps its frame, unless something touches the robot: hands (they
// touch each link's own collision geometry) or the pen on the board. MuJoCo softens a contact by
// the inverse inertia of the body it touches at its centre of mass, that of the body a fixed link
// is welded to (soft_contact.h), and folding moves that centre: such scenes keep every link a body,
// and their contacts as they were.
struct LinkFrame {
  int body = -1;  // the scene's body that carries the link (-1: no such link, 0: the world)
  int site = -1;  // the link's site in that body, or -1: the link is the body
  Eigen::Vector3d position(const mjData* d) const {
    return Eigen::Vector3d(site >= 0 ? d->site_xpos + 3 * site : d->xpos + 3 * body);
  }
  Eigen::Map<const Eigen::Matrix<double, 3, 3, Eigen::RowMajor>> rotation(const mjData* d) const {
    return Eigen::Map<const Eigen::Matrix<double, 3, 3, Eigen::RowMajor>>(
        site >= 0 ? d->site_xmat + 9 * site : d->xmat + 9 * body);
  }
};

// the link `name` of scene m (body -1: none)
LinkFrame FindLink(const mjModel* m, const std::string& name);
// the names of the robot's links in scene m (a custom text of the scene lists them: a folded link
// keeps a site only where its frame is read)
std::vector<std::string> LinkNames(const mjModel* m);
inline constexpr char kLinksText[] = "robot_links";

// where a hand's body waits before it starts and after it is done: below the floor, out of view
constexpr double kHandParkingZ = -5.0;

// the scene's names of hand k's body and sphere (hands.h), and of a link's collision and visual
// geoms
std::string HandName(size_t k);
std::string CollisionGeomName(const std::string& body, int index);
std::string VisualGeomName(const std::string& body, int index);

// the scene's fixed cameras, by name (SceneXml places them; frames are rendered from any of them)
inline constexpr const char* kSceneCameras[] = {"overview", "side", "top", "board"};

struct SceneParams {
  double timestep_s = 0.0005;
  Eigen::Vector3d board_center{0.61, 0.1, 0.008};  // top surface centre, W
  Eigen::Vector2d board_size{0.60, 0.45};          // m
  int offscreen_width = 1280;
  int offscreen_height = 720;
  // a scene for frames: the URDF's visuals, the floor and the table, the sky's and the floor's
  // textures, the lights and the cameras. A scene no one renders has none of them, nor the
  // robot's collision geometry unless hands touch it: the same physics to the bit (the bodies
  // carry their inertia, nothing collides with those geoms), compiled five times faster and
  // stepped faster (MuJoCo places every geom, camera and light at each step)
  bool drawn = true;
  // the rotors' reflected inertia as the joints' armature (rigid joints); false when the
  // drives simulate them on the motor side of elastic joints (simulated_robot.h)
  bool rotor_on_link = true;
  // the link side of elastic joints' spring damping (N m s/rad per joint; empty: none): MuJoCo
  // integrates a joint's damping implicitly, which a wrist's small inertia needs
  Eigen::VectorXd link_damping;
  // the hands (hands.h): one mocap body each, a sphere, in contact with the collision geometry of
  // the link it aims at and of every moving link not adjacent to that one (adjacent links overlap
  // at their joint); an explicit contact pair each, the scene's only contacts
  struct Hand {
    double radius_m = 0.04;
    std::string link;
  };
  std::vector<Hand> hands;
  // > 0: the pen touches the board (board_contact.h): a sphere of this radius whose lowest point
  // is the tool's origin, paired with the board (with friction), the scene's other contact
  double pen_tip_radius_m = 0.0;
  // the links folded into another's body that keep their frame as a site (LinkFrame), besides
  // the tool's link: those whose frames are read (the pushes'). MuJoCo places every site at each
  // step (four more sites: 4 % of its work)
  std::vector<std::string> link_sites;
};

struct ModelDeleter {
  void operator()(mjModel* m) const { mj_deleteModel(m); }
};
struct DataDeleter {
  void operator()(mjData* d) const { mj_deleteData(d); }
};
using ModelPtr = std::unique_ptr<mjModel, ModelDeleter>;
using DataPtr = std::unique_ptr<mjData, DataDeleter>;

// An mjData of a model, copied whole (mj_copyData) when its owner is copied: a state to go on
// from on its own.
class OwnedData {
 public:
  explicit OwnedData(const mjModel* m)
      : model_(m), data_(m != nullptr ? mj_makeData(m) : nullptr) {}
  OwnedData(const OwnedData& other)
      : model_(other.model_), data_(other ? mj_makeData(model_) : nullptr) {
    if (data_) mj_copyData(data_.get(), model_, other.get());
  }
  OwnedData(OwnedData&&) = default;
  OwnedData& operator=(const OwnedData&) = delete;
  mjData* get() const { return data_.get(); }
  mjData* operator->() const { return data_.get(); }
  explicit operator bool() const { return data_ != nullptr; }

 private:
  const mjModel* model_;
  DataPtr data_;
};

// Generates the scene's MJCF text. Throws std::runtime_error with MuJoCo's words and the file.
std::string ComposeSceneXml(const PlantModel& plant, const SceneParams& params);

// The scene's text with the contact pairs' solref, solimp and friction, and the option's cone
// and impratio, of the compiled and calibrated model m (hands.h, board_contact.h): the scene as
// the testbed simulates it.
std::string WithContactParameters(std::string xml, const mjModel* m);

// Compiles MJCF text. A MuJoCo error or warning is an exception naming `source`.
ModelPtr CompileXml(const std::string& xml, const std::string& source);

// Imports a URDF into MuJoCo as it is (with fusestatic off), for comparisons and the generator;
// the same text twice running gives the same model.
std::shared_ptr<const mjModel> ImportUrdf(const std::string& urdf_path);

}  // namespace sim
