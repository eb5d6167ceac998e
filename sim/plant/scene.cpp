#include "sim/plant/scene.h"

#include <sys/mman.h>

#include <algorithm>
#include <cstdio>
#include <cstring>
#include <fstream>
#include <map>
#include <mutex>
#include <sstream>
#include <stdexcept>
#include <vector>

#include "sim/plant/board_contact.h"

namespace sim {
namespace {

// MuJoCo reports warnings through a global hook: collect them per thread while compiling
thread_local std::string* g_warnings = nullptr;

void CollectWarning(const char* message) {
  if (g_warnings != nullptr)
    *g_warnings += (g_warnings->empty() ? "" : "; ") + std::string(message);
}

std::once_flag g_hook_once;

void InstallWarningHook() {
  std::call_once(g_hook_once, [] { mju_user_warning = CollectWarning; });
}

std::string ReadFile(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw std::runtime_error(path + ": cannot open file");
  std::stringstream buffer;
  buffer << in.rdbuf();
  return buffer.str();
}

// each thread's virtual file system, made once. An mjVFS is 2 MB: cleared (mj_defaultVFS), its
// every page is written, at four times the cost of the compiles that use it. Fresh anonymous pages
// are the all-zero bytes mj_defaultVFS leaves (model_vs_mujoco_test checks it), and of them a
// compile touches only those of its one file's entry
mjVFS& ThreadVfs() {
  struct Mapping {
    mjVFS* vfs;
    Mapping() {
      void* p = ::mmap(nullptr, sizeof(mjVFS), PROT_READ | PROT_WRITE, MAP_PRIVATE | MAP_ANONYMOUS,
                       -1, 0);
      if (p == MAP_FAILED) throw std::runtime_error("cannot map MuJoCo's virtual file system");
      vfs = static_cast<mjVFS*>(p);
    }
    ~Mapping() { ::munmap(vfs, sizeof(mjVFS)); }
  };
  thread_local const Mapping mapping;
  return *mapping.vfs;
}

// compiles `text` stored in a virtual file `name`
ModelPtr CompileVirtual(const std::string& text, const std::string& name,
                        const std::string& source) {
  InstallWarningHook();
  mjVFS* vfs = &ThreadVfs();
  if (mj_makeEmptyFileVFS(vfs, name.c_str(), static_cast<int>(text.size())) != 0) {
    throw std::runtime_error(source + ": cannot create the virtual file for MuJoCo");
  }
  const int index = mj_findFileVFS(vfs, name.c_str());
  std::memcpy(vfs->filedata[index], text.data(), text.size());

  std::string warnings;
  g_warnings = &warnings;
  char error[1024] = "";
  mjModel* m = mj_loadXML(name.c_str(), vfs, error, sizeof(error));
  g_warnings = nullptr;
  mj_deleteFileVFS(vfs, name.c_str());
  std::string words(error);
  for (char& c : words) c = c == '\n' ? ';' : c;
  while (!words.empty() && (words.back() == ';' || words.back() == ' ')) words.pop_back();
  if (m == nullptr) throw std::runtime_error(source + ": MuJoCo rejected the model: " + words);
  ModelPtr model(m);
  if (error[0] != '\0' || !warnings.empty()) {
    throw std::runtime_error(source + ": MuJoCo warned while compiling the model: " + words +
                             (warnings.empty() ? "" : " " + warnings));
  }
  return model;
}

std::string Num(double v) {
  char buf[32];
  std::snprintf(buf, sizeof(buf), "%.17g", v);
  return buf;
}

std::string Nums(const double* v, int n) {
  std::string s;
  for (int i = 0; i < n; ++i) {
    if (i > 0) s += ' ';
    s += Num(v[i]);
  }
  return s;
}

std::string Nums(const float* v, int n) {
  double d[4];
  for (int i = 0; i < n; ++i) d[i] = v[i];
  return Nums(d, n);
}

std::string Vec(const Eigen::Vector3d& v) { return Nums(v.data(), 3); }

// the index in plant.joints of the joint that moves body b (-1: the base)
int MovingJoint(const mjModel* m, int b, const PlantModel& plant) {
  for (; b > 0; b = m->body_parentid[b]) {
    if (m->body_jntnum[b] > 0) {
      const std::string name = mj_id2name(m, mjOBJ_JOINT, m->body_jntadr[b]);
      for (int i = 0; i < plant.n(); ++i) {
        if (plant.joints[i].name == name) return i;
      }
    }
  }
  return -1;
}

// the factor of body b's mass and inertia: its link's, or the tool's beyond the last joint
double MassScale(const mjModel* m, int b, const PlantModel& plant) {
  const int joint = MovingJoint(m, b, plant);
  if (joint < 0) return 1.0;
  if (joint == plant.n() - 1 && m->body_jntnum[b] == 0) return plant.tool_mass_scale;
  return plant.link_mass_scale.size() == plant.n() ? plant.link_mass_scale(joint) : 1.0;
}

// a collision geom of the robot that a joint moves: its name and its body's
struct CollisionGeom {
  std::string name;
  int body;
};

// a body's frame relative to the body that carries it in the scene
struct Offset {
  mjtNum pos[3] = {0, 0, 0};
  mjtNum quat[4] = {1, 0, 0, 0};
  bool identity = true;
};

// `offset` followed by the pose (pos, quat) given in its frame
Offset Then(const Offset& offset, const mjtNum* pos, const mjtNum* quat) {
  Offset out;
  if (offset.identity) {
    mju_copy3(out.pos, pos);
    mju_copy4(out.quat, quat);
  } else {
    mju_rotVecQuat(out.pos, pos, offset.quat);
    mju_addTo3(out.pos, offset.pos);
    mju_mulQuat(out.quat, offset.quat, quat);
  }
  out.identity = false;
  return out;
}

// a body of the imported robot and where it sits in the scene body that carries it
struct Member {
  int body;
  Offset offset;
};

// whether body c of the imported robot is folded into the body of its parent: a link fixed to
// its parent (no joint), in a scene that folds
bool Folds(const mjModel* m, int c, bool fuse) { return fuse && m->body_jntnum[c] == 0; }

// Body b and the bodies folded into it, each with its frame in b's
void CollectMembers(const mjModel* m, int b, const Offset& offset, bool fuse,
                    std::vector<Member>& members) {
  members.push_back({b, offset});
  for (int c = b + 1; c < m->nbody; ++c) {
    if (m->body_parentid[c] == b && Folds(m, c, fuse)) {
      CollectMembers(m, c, Then(offset, m->body_pos + 3 * c, m->body_quat + 4 * c), fuse, members);
    }
  }
}

// the inertial element of members (each with its mass scale), in the frame of the first: the
// first's own as the URDF gives it when it carries no other, else their sum about their centre
// of mass, by its principal axes
void WriteInertial(const mjModel* m, const std::vector<Member>& members, const PlantModel& plant,
                   const std::string& pad, std::ostringstream& out) {
  const int b = members.front().body;
  if (members.size() == 1) {
    if (m->body_mass[b] > 0.0) {
      const double scale = MassScale(m, b, plant);
      double inertia[3];
      for (int k = 0; k < 3; ++k) inertia[k] = scale * m->body_inertia[3 * b + k];
      out << pad << "  <inertial pos=\"" << Nums(m->body_ipos + 3 * b, 3) << "\" quat=\""
          << Nums(m->body_iquat + 4 * b, 4) << "\" mass=\"" << Num(scale * m->body_mass[b])
          << "\" diaginertia=\"" << Nums(inertia, 3) << "\"/>\n";
    }
    return;
  }
  // each member's mass, centre of mass and inertia about it, in the first's frame
  struct Part {
    double mass;
    Eigen::Vector3d com;
    Eigen::Matrix3d inertia;
  };
  std::vector<Part> parts;
  double mass = 0.0;
  Eigen::Vector3d first_moment = Eigen::Vector3d::Zero();
  for (const Member& x : members) {
    const double scale = MassScale(m, x.body, plant);
    const double mi = scale * m->body_mass[x.body];
    const Offset c = Then(x.offset, m->body_ipos + 3 * x.body, m->body_iquat + 4 * x.body);
    const Eigen::Vector3d com(c.pos[0], c.pos[1], c.pos[2]);
    mass += mi;
    first_moment += mi * com;
    if (!(mi > 0.0)) continue;
    mjtNum R[9];
    mju_quat2Mat(R, c.quat);
    const Eigen::Matrix3d Rc = Eigen::Map<const Eigen::Matrix<double, 3, 3, Eigen::RowMajor>>(R);
    const Eigen::Vector3d principal(m->body_inertia[3 * x.body], m->body_inertia[3 * x.body + 1],
                                    m->body_inertia[3 * x.body + 2]);
    parts.push_back({mi, com, Rc * (scale * principal).asDiagonal() * Rc.transpose()});
  }
  if (!(mass > 0.0)) return;
  const Eigen::Vector3d com = first_moment / mass;
  Eigen::Matrix3d I = Eigen::Matrix3d::Zero();
  for (const Part& x : parts) {  // each about the common centre of mass (parallel axes)
    const Eigen::Vector3d r = x.com - com;
    I += x.inertia + x.mass * (r.squaredNorm() * Eigen::Matrix3d::Identity() - r * r.transpose());
  }
  // its principal axes and moments (MuJoCo's own for a fullinertia are good to about 1e-7 only)
  const Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> principal(I);
  Eigen::Matrix3d axes = principal.eigenvectors();
  if (axes.determinant() < 0.0) axes.col(2) = -axes.col(2);
  const Eigen::Quaterniond q(axes);
  const double quat[4] = {q.w(), q.x(), q.y(), q.z()};
  out << pad << "  <inertial pos=\"" << Vec(com) << "\" quat=\"" << Nums(quat, 4) << "\" mass=\""
      << Num(mass) << "\" diaginertia=\"" << Vec(principal.eigenvalues()) << "\"/>\n";
}

void WriteBody(const mjModel* m, int b, const Offset& offset, const PlantModel& plant,
               const SceneParams& params, bool fuse, int depth, std::ostringstream& out,
               std::vector<CollisionGeom>& collision);

// the joints, geoms and sites of body b, carried by a scene body in which b's frame is `offset`
// (b's own body: the identity), and the bodies that joints move below it
void WriteMember(const mjModel* m, const Member& x, const PlantModel& plant,
                 const SceneParams& params, bool fuse, int depth, std::ostringstream& out,
                 std::vector<CollisionGeom>& collision) {
  const int b = x.body;
  const std::string pad(2 * depth, ' ');
  const char* name = mj_id2name(m, mjOBJ_BODY, b);
  for (int j = m->body_jntadr[b]; j >= 0 && j < m->body_jntadr[b] + m->body_jntnum[b]; ++j) {
    if (m->jnt_type[j] != mjJNT_HINGE) {
      throw std::runtime_error(plant.urdf + ": only revolute joints are supported");
    }
    const std::string jname = mj_id2name(m, mjOBJ_JOINT, j);
    double armature = 0.0, damping = 0.0;
    for (int i = 0; i < plant.n(); ++i) {
      if (plant.joints[i].name != jname) continue;
      if (params.rotor_on_link) armature = plant.joints[i].armature;
      if (params.link_damping.size() == plant.n()) damping = params.link_damping(i);
    }
    out << pad << "  <joint name=\"" << jname << "\" type=\"hinge\" pos=\""
        << Nums(m->jnt_pos + 3 * j, 3) << "\" axis=\"" << Nums(m->jnt_axis + 3 * j, 3) << "\"";
    if (m->jnt_limited[j]) {
      out << " limited=\"true\" range=\"" << Nums(m->jnt_range + 2 * j, 2) << "\"";
    }
    out << " armature=\"" << Num(armature) << "\"";
    if (damping > 0.0) out << " damping=\"" << Num(damping) << "\"";
    out << "/>\n";
  }
  // a folded link whose frame is read keeps its name and frame as a site
  const bool read = plant.tool_link == name ||
                    std::find(params.link_sites.begin(), params.link_sites.end(), name) !=
                        params.link_sites.end();
  if (!x.offset.identity && read) {
    out << pad << "  <site name=\"" << name << "\" pos=\"" << Nums(x.offset.pos, 3) << "\" quat=\""
        << Nums(x.offset.quat, 4) << "\" group=\"" << kLinkSiteGroup << "\"/>\n";
  }
  for (int g = m->body_geomadr[b]; g >= 0 && g < m->body_geomadr[b] + m->body_geomnum[b]; ++g) {
    const char* type = nullptr;
    int nsize = 0;
    switch (m->geom_type[g]) {
      case mjGEOM_SPHERE:
        type = "sphere";
        nsize = 1;
        break;
      case mjGEOM_CAPSULE:
        type = "capsule";
        nsize = 2;
        break;
      case mjGEOM_CYLINDER:
        type = "cylinder";
        nsize = 2;
        break;
      case mjGEOM_BOX:
        type = "box";
        nsize = 3;
        break;
      default:
        throw std::runtime_error(plant.urdf + ": body '" + name +
                                 "' has a geometry other than sphere, capsule, cylinder or box");
    }
    // the URDF's visuals (MuJoCo imports them without contacts) in group 1; its collision
    // geometry in group kCollisionGroup, not drawn, where the hands find a link's surface
    const bool collides = m->geom_contype[g] != 0 || m->geom_conaffinity[g] != 0;
    if (!params.drawn && (!collides || params.hands.empty())) continue;
    // a collision cylinder becomes a capsule of its radius and length, its ends rounded beyond
    // it: MuJoCo 2.2 collides cylinders by MPR, whose depths against the hands' spheres were
    // off by up to a third; a sphere and a capsule it collides exactly
    if (collides && m->geom_type[g] == mjGEOM_CYLINDER) type = "capsule";
    const Offset pose = Then(x.offset, m->geom_pos + 3 * g, m->geom_quat + 4 * g);
    out << pad << "  <geom";
    if (collides) {
      const std::string geom = CollisionGeomName(name, g - m->body_geomadr[b]);
      out << " name=\"" << geom << "\"";
      // the hands touch what a joint moves (the base's spring would be rigid: hands.h)
      if (MovingJoint(m, b, plant) >= 0) collision.push_back({geom, b});
    } else {
      out << " name=\"" << VisualGeomName(name, g - m->body_geomadr[b]) << "\"";
    }
    out << " type=\"" << type << "\" size=\"" << Nums(m->geom_size + 3 * g, nsize) << "\" pos=\""
        << Nums(pose.pos, 3) << "\" quat=\"" << Nums(pose.quat, 4) << "\" rgba=\""
        << Nums(m->geom_rgba + 4 * g, 4) << "\" contype=\"0\" conaffinity=\"0\" group=\""
        << (collides ? kCollisionGroup : 1) << "\" mass=\"0\"/>\n";
  }
  if (params.pen_tip_radius_m > 0.0 && plant.tool_link == name) {
    // the felt tip (board_contact.h): a sphere on the pen's axis, the tip its end, toward the
    // parent's origin
    mjtNum parent[3], inverse[4];
    mju_negQuat(inverse, m->body_quat + 4 * b);
    mju_rotVecQuat(parent, m->body_pos + 3 * b, inverse);
    const Eigen::Vector3d axis = -Eigen::Vector3d(parent[0], parent[1], parent[2]).normalized();
    const Eigen::Vector3d local = params.pen_tip_radius_m * axis;
    const mjtNum none[4] = {1, 0, 0, 0};
    const Offset pose = Then(x.offset, local.data(), none);
    out << pad << "  <geom name=\"" << kPenTipGeom << "\" type=\"sphere\" size=\""
        << Num(params.pen_tip_radius_m) << "\" pos=\"" << Nums(pose.pos, 3)
        << "\" contype=\"0\" conaffinity=\"0\" group=\"" << kCollisionGroup << "\" mass=\"0\"/>\n";
  }
  for (int c = b + 1; c < m->nbody; ++c) {
    if (m->body_parentid[c] == b && !Folds(m, c, fuse)) {
      WriteBody(m, c, x.offset, plant, params, fuse, depth + 1, out, collision);
    }
  }
}

// writes body b of the imported robot (its pose `offset` followed by its own) and its subtree;
// its collision geoms that a joint moves into `collision`
void WriteBody(const mjModel* m, int b, const Offset& offset, const PlantModel& plant,
               const SceneParams& params, bool fuse, int depth, std::ostringstream& out,
               std::vector<CollisionGeom>& collision) {
  const std::string pad(2 * depth, ' ');
  const Offset pose = Then(offset, m->body_pos + 3 * b, m->body_quat + 4 * b);
  out << pad << "<body name=\"" << mj_id2name(m, mjOBJ_BODY, b) << "\" pos=\"" << Nums(pose.pos, 3)
      << "\" quat=\"" << Nums(pose.quat, 4) << "\">\n";
  std::vector<Member> members;
  CollectMembers(m, b, Offset{}, fuse, members);
  WriteInertial(m, members, plant, pad, out);
  for (const Member& x : members) WriteMember(m, x, plant, params, fuse, depth, out, collision);
  out << pad << "</body>\n";
}

// camera at `pos` looking at `target`, z up
std::string Camera(const std::string& name, const Eigen::Vector3d& pos,
                   const Eigen::Vector3d& target, double fovy) {
  const Eigen::Vector3d f = (target - pos).normalized();
  Eigen::Vector3d x = f.cross(Eigen::Vector3d::UnitZ());
  if (x.norm() < 1e-9) x = Eigen::Vector3d::UnitX();
  x.normalize();
  const Eigen::Vector3d y = x.cross(f);
  return "    <camera name=\"" + name + "\" mode=\"fixed\" pos=\"" + Vec(pos) + "\" xyaxes=\"" +
         Vec(x) + " " + Vec(y) + "\" fovy=\"" + Num(fovy) + "\"/>\n";
}

// the comment above the contact pairs, before and after WithContactParameters
const char* kUncalibratedPairs =
    "    <!-- solref, solimp and friction: MuJoCo's defaults here; the testbed sets them once the "
    "model is compiled (soft_contact.h) -->\n";
const char* kCalibratedPairs =
    "    <!-- solref, solimp and friction as the testbed sets them (soft_contact.h) -->\n";

}  // namespace

std::string WithContactParameters(std::string xml, const mjModel* m) {
  auto replace = [&xml](const std::string& from, const std::string& to) {
    const size_t at = xml.find(from);
    if (at == std::string::npos) throw std::runtime_error("the scene has no " + from);
    xml.replace(at, from.size(), to);
  };
  for (int p = 0; p < m->npair; ++p) {
    const std::string a = mj_id2name(m, mjOBJ_GEOM, m->pair_geom1[p]);
    const std::string b = mj_id2name(m, mjOBJ_GEOM, m->pair_geom2[p]);
    std::string pair = "<pair geom1=\"" + a + "\" geom2=\"" + b + "\"";
    if (xml.find(pair) == std::string::npos) pair = "<pair geom1=\"" + b + "\" geom2=\"" + a + "\"";
    const size_t at = xml.find(pair);
    const size_t end = at == std::string::npos ? at : xml.find("/>", at);
    if (end == std::string::npos)
      throw std::runtime_error("the scene has no pair of " + a + ", " + b);
    xml.insert(end, " solref=\"" + Nums(m->pair_solref + mjNREF * p, mjNREF) + "\" solimp=\"" +
                        Nums(m->pair_solimp + mjNIMP * p, mjNIMP) + "\" friction=\"" +
                        Nums(m->pair_friction + 5 * p, 5) + "\"");
  }
  if (m->npair > 0) replace(kUncalibratedPairs, kCalibratedPairs);
  if (m->opt.cone == mjCONE_ELLIPTIC) {
    replace("integrator=\"Euler\">",
            "integrator=\"Euler\" cone=\"elliptic\" impratio=\"" + Num(m->opt.impratio) + "\">");
  }
  return xml;
}

std::string HandName(size_t k) { return "hand_" + std::to_string(k); }

LinkFrame FindLink(const mjModel* m, const std::string& name) {
  LinkFrame frame;
  const int body = mj_name2id(m, mjOBJ_BODY, name.c_str());
  if (body >= 0) {
    frame.body = body;
    return frame;
  }
  const int site = mj_name2id(m, mjOBJ_SITE, name.c_str());
  if (site >= 0 && m->site_group[site] == kLinkSiteGroup) {
    frame.body = m->site_bodyid[site];
    frame.site = site;
  }
  return frame;
}

std::vector<std::string> LinkNames(const mjModel* m) {
  std::vector<std::string> names;
  const int text = mj_name2id(m, mjOBJ_TEXT, kLinksText);
  if (text < 0) return names;  // not a scene of ComposeSceneXml's
  std::istringstream words(std::string(m->text_data + m->text_adr[text]));
  for (std::string w; words >> w;) names.push_back(w);
  return names;
}

std::string CollisionGeomName(const std::string& body, int index) {
  return body + "_collision_" + std::to_string(index);
}

std::string VisualGeomName(const std::string& body, int index) {
  return body + "_visual_" + std::to_string(index);
}

std::shared_ptr<const mjModel> ImportUrdf(const std::string& urdf_path) {
  // keep every link a body and keep the visuals; the URDF file itself stays pure URDF. The
  // sizes are those of a bare chain (MuJoCo's defaults would allocate and clear megabytes for
  // an mjData it only compiles with).
  std::string urdf = ReadFile(urdf_path);
  const size_t robot = urdf.find("<robot");
  const size_t open_end = robot == std::string::npos ? robot : urdf.find('>', robot);
  if (open_end == std::string::npos) throw std::runtime_error(urdf_path + ": no <robot> element");
  urdf.insert(open_end + 1,
              "<mujoco><compiler fusestatic=\"false\" discardvisual=\"false\" "
              "strippath=\"true\"/><size njmax=\"16\" nconmax=\"4\" nstack=\"1000\"/></mujoco>");
  // a run imports its URDF twice (the plant's description, the scene): the last import is kept
  static std::mutex mutex;
  static std::string last_text;
  static std::shared_ptr<const mjModel> last_model;
  const std::lock_guard<std::mutex> lock(mutex);
  if (last_model == nullptr || urdf != last_text) {
    last_model = CompileVirtual(urdf, "robot.urdf", urdf_path);
    last_text = std::move(urdf);
  }
  return last_model;
}

std::string ComposeSceneXml(const PlantModel& plant, const SceneParams& params) {
  const std::string& urdf_path = plant.urdf;
  const std::shared_ptr<const mjModel> imported = ImportUrdf(urdf_path);
  const mjModel* m = imported.get();

  // the robot, imported from the URDF (written first: the contact pairs need its geoms' names)
  std::ostringstream robot;
  std::vector<CollisionGeom> collision;
  // where nothing touches the robot, a link rigidly fixed to another (the base to the world, the
  // tool's links to the last) is folded into it: MuJoCo's pipeline works body by body, and the
  // 12 links of the iiwa with its pen are 7 bodies besides the world (scene.h)
  const bool fuse = params.hands.empty() && params.pen_tip_radius_m <= 0.0;
  for (int b = 1; b < m->nbody; ++b) {
    if (m->body_parentid[b] != 0) continue;
    if (Folds(m, b, fuse)) {  // into the world: no inertia
      std::vector<Member> members;
      CollectMembers(m, b, Then(Offset{}, m->body_pos + 3 * b, m->body_quat + 4 * b), fuse,
                     members);
      for (const Member& x : members) WriteMember(m, x, plant, params, fuse, 1, robot, collision);
    } else {
      WriteBody(m, b, Offset{}, plant, params, fuse, 2, robot, collision);
    }
  }
  // each hand's pairs: its link's geoms, and those of the links not adjacent to it
  const size_t hands = params.hands.size();
  std::vector<std::vector<std::string>> touched(hands);
  size_t pairs = 0;
  for (size_t k = 0; k < hands; ++k) {
    const int link = mj_name2id(m, mjOBJ_BODY, params.hands[k].link.c_str());
    for (const CollisionGeom& g : collision) {
      const bool adjacent = g.body != link && link > 0 &&
                            (m->body_parentid[g.body] == link || m->body_parentid[link] == g.body);
      if (!adjacent) touched[k].push_back(g.name);
    }
    pairs += touched[k].size();
  }
  const bool pen = params.pen_tip_radius_m > 0.0;
  const size_t rows = 3 * (pen ? 1 : 0) + pairs;  // the pen's contact has 3 rows (friction)

  std::ostringstream out;
  out << "<mujoco model=\"" << plant.tool_link << " testbed scene\">\n"
      << "  <!-- generated by testbed from " << urdf_path << "; do not edit -->\n"
      << "  <compiler angle=\"radian\" inertiafromgeom=\"false\"/>\n"
      << "  <option timestep=\"" << Num(params.timestep_s) << "\" integrator=\"Euler\">\n"
      << (hands > 0 || pen ? "" : "    <flag contact=\"disable\"/>\n")
      << "  </option>\n"
      // at most the 7 joint limits and the hands' contacts as constraints: MuJoCo's default sizes
      // would give every mjData a 10 MB stack to allocate and clear (exceeding these is a
      // warning, and so a failed run)
      << "  <size njmax=\"" << 32 + rows << "\" nconmax=\"" << 8 + pairs + (pen ? 1 : 0) << "\"/>\n"
      << "  <visual>\n"
      << "    <global offwidth=\"" << params.offscreen_width << "\" offheight=\""
      << params.offscreen_height << "\"/>\n"
      << "    <quality shadowsize=\"2048\" offsamples=\"4\"/>\n"
      << "    <headlight ambient=\"0.3 0.3 0.3\" diffuse=\"0.4 0.4 0.4\"/>\n"
      << "  </visual>\n"
      << "  <asset>\n"
      << (params.drawn
              ? "    <texture name=\"sky\" type=\"skybox\" builtin=\"gradient\" "
                "rgb1=\"0.85 0.88 0.92\" rgb2=\"0.55 0.6 0.68\" width=\"256\" height=\"256\"/>\n"
                "    <texture name=\"floor\" type=\"2d\" builtin=\"checker\" "
                "rgb1=\"0.42 0.44 0.46\" rgb2=\"0.36 0.38 0.4\" width=\"256\" height=\"256\"/>\n"
                "    <material name=\"floor\" texture=\"floor\" texrepeat=\"6 6\"/>\n"
              : "    <material name=\"floor\"/>\n")
      << "    <material name=\"table\" rgba=\"0.55 0.45 0.35 1\"/>\n"
      << "    <material name=\"board\" rgba=\"0.97 0.97 0.97 1\" specular=\"0.3\"/>\n"
      << "  </asset>\n"
      << "  <worldbody>\n";
  if (params.drawn) {
    out << "    <light name=\"key\" pos=\"1.5 -1.5 3\" dir=\"-0.4 0.4 -1\" directional=\"true\" "
           "castshadow=\"true\" diffuse=\"0.6 0.6 0.6\"/>\n"
        << "    <light name=\"fill\" pos=\"-1 1 2.5\" dir=\"0.3 -0.3 -1\" directional=\"true\" "
           "castshadow=\"false\" diffuse=\"0.3 0.3 0.3\"/>\n"
        << "    <geom name=\"floor\" type=\"plane\" size=\"4 4 0.1\" pos=\"0 0 -0.8\" "
           "material=\"floor\" contype=\"0\" conaffinity=\"0\"/>\n"
        << "    <geom name=\"table\" type=\"box\" size=\"0.6 0.6 0.4\" pos=\"0.35 0 -0.4\" "
           "material=\"table\" contype=\"0\" conaffinity=\"0\"/>\n";
  }

  // the whiteboard lies on the table, its surface at the pen tip's start height
  const double top = params.board_center.z();
  const double thickness = std::max(top, 0.002);
  const Eigen::Vector3d board_pos(params.board_center.x(), params.board_center.y(),
                                  top - thickness / 2.0);
  out << "    <geom name=\"" << kBoardGeom << "\" type=\"box\" size=\""
      << Num(params.board_size.x() / 2) << " " << Num(params.board_size.y() / 2) << " "
      << Num(thickness / 2) << "\" pos=\"" << Vec(board_pos)
      << "\" material=\"board\" contype=\"0\" conaffinity=\"0\"/>\n";

  // named cameras: overview, side, top (the board from high up, 30 degrees off the vertical on
  // the far side of the arm, so that the pen shows beneath the wrist: straight down, the wrist
  // hides it), and an oblique view of the board from the front that the arm does not hide
  const Eigen::Vector3d c = params.board_center;
  const double tilt = 30.0 * M_PI / 180.0;
  if (params.drawn) {
    out << Camera("overview", Eigen::Vector3d(1.45, -1.1, 1.0), Eigen::Vector3d(0.35, 0.02, 0.35),
                  45)
        << Camera("side", Eigen::Vector3d(0.45, -2.0, 0.5), Eigen::Vector3d(0.45, 0.0, 0.45), 45)
        << Camera("top", c + 2.5 * Eigen::Vector3d(std::sin(tilt), 0.0, std::cos(tilt)), c, 14)
        << Camera("board", c + Eigen::Vector3d(0.75, -0.05, 0.55), c, 40);
  }

  out << robot.str();
  // the hands: kinematic (mocap) bodies that hands.h moves, parked below the floor until they
  // start; each touches the links through frictionless (condim 1) pairs, whose stiffness hands.h
  // sets once the model is compiled (CalibrateHandContacts)
  for (size_t k = 0; k < hands; ++k) {
    out << "    <body name=\"" << HandName(k) << "\" mocap=\"true\" pos=\"0 0 "
        << Num(kHandParkingZ) << "\">\n"
        << "      <geom name=\"" << HandName(k) << "\" type=\"sphere\" size=\""
        << Num(params.hands[k].radius_m)
        << "\" rgba=\"0.93 0.76 0.64 0.85\" contype=\"0\" conaffinity=\"0\" group=\"1\"/>\n"
        << "    </body>\n";
  }
  out << "  </worldbody>\n";
  // the robot's links by name, those folded into another's body too (LinkNames)
  std::string links;
  for (int b = 1; b < m->nbody; ++b)
    links += (links.empty() ? "" : " ") + std::string(mj_id2name(m, mjOBJ_BODY, b));
  out << "  <custom>\n    <text name=\"" << kLinksText << "\" data=\"" << links
      << "\"/>\n  </custom>\n";
  if (pairs > 0 || pen) {
    out << "  <contact>\n" << kUncalibratedPairs;
    // the pen on the board: friction and stiffness set by board_contact.h (CalibrateBoardContact)
    if (pen) {
      out << "    <pair geom1=\"" << kPenTipGeom << "\" geom2=\"" << kBoardGeom
          << "\" condim=\"3\"/>\n";
    }
    for (size_t k = 0; k < hands; ++k) {
      for (const std::string& geom : touched[k]) {
        out << "    <pair geom1=\"" << HandName(k) << "\" geom2=\"" << geom
            << "\" condim=\"1\"/>\n";
      }
    }
    out << "  </contact>\n";
  }
  // no actuators: the drives apply their torques as the joints' applied forces, their limits
  // their own (simulated_robot.h)
  out << "</mujoco>\n";
  return out.str();
}

ModelPtr CompileXml(const std::string& xml, const std::string& source) {
  return CompileVirtual(xml, "scene.xml", source);
}

}  // namespace sim
