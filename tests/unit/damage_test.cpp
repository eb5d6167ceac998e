// The part of a frame to redraw (sim/render/damage.h), on a scene of its own: a camera, a
// directional light casting shadows, a floor, a table, and a ball that moves (a mocap body).
// Pixels are computed here with a pinhole of the camera's placement, not through the damage's
// projection.
#include "sim/render/damage.h"

#include <gtest/gtest.h>
#include <mujoco/mujoco.h>

#include <Eigen/Dense>
#include <cmath>
#include <memory>
#include <string>
#include <vector>

#include "sim/plant/scene.h"

namespace sim {
namespace damage_test {

constexpr int kWidth = 640, kHeight = 480;
const Eigen::Vector3d kCamera(2.0, -2.0, 1.5), kTarget(0.0, 0.0, 0.2);
constexpr double kFovy = 45.0;
const Eigen::Vector3d kLight = Eigen::Vector3d(-0.4, 0.4, -1.0).normalized();

std::string Scene(const std::string& extra = "") {
  const Eigen::Vector3d z = (kCamera - kTarget).normalized();  // the camera looks along -z
  const Eigen::Vector3d x = Eigen::Vector3d::UnitZ().cross(z).normalized();
  const Eigen::Vector3d y = z.cross(x);
  char camera[256];
  std::snprintf(camera, sizeof(camera),
                "<camera name='c' pos='%g %g %g' xyaxes='%g %g %g %g %g %g' fovy='%g'/>",
                kCamera.x(), kCamera.y(), kCamera.z(), x.x(), x.y(), x.z(), y.x(), y.y(), y.z(),
                kFovy);
  return std::string(
             "<mujoco><asset><material name='mirror' reflectance='0.5'/></asset>"
             "<worldbody>") +
         camera +
         "<light directional='true' castshadow='true' pos='1 -1 3' dir='-0.4 0.4 -1'/>"
         "<geom type='plane' size='4 4 0.1' pos='0 0 -0.8'/>"
         "<geom type='box' size='0.6 0.6 0.4' pos='0 0 -0.4'/>" +
         extra +
         "<body name='ball' mocap='true' pos='0.1 0 0.3'>"
         "<geom type='sphere' size='0.05' contype='0' conaffinity='0'/></body>"
         "</worldbody></mujoco>";
}

struct Fixture {
  ModelPtr model_owner;
  mjModel* model = nullptr;
  DataPtr data_owner;
  mjData* data = nullptr;
  mjvScene scene;
  mjvOption option;
  mjvCamera camera;
  mjrContext context;
  explicit Fixture(const std::string& xml) {
    model_owner = CompileXml(xml, "damage scene");
    model = model_owner.get();
    data_owner.reset(mj_makeData(model));
    data = data_owner.get();
    mj_forward(model, data);
    mjv_defaultScene(&scene);
    mjv_defaultOption(&option);
    mjv_defaultCamera(&camera);
    mjv_makeScene(model, &scene, 100);
    camera.type = mjCAMERA_FIXED;
    camera.fixedcamid = 0;
    // what the damage reads of a rendering context, without GL: line width, the shadow map
    mjr_defaultContext(&context);
    context.lineWidth = 1.0f;
    context.shadowClip = 2.0f;
    context.shadowSize = 2048;
  }
  ~Fixture() { mjv_freeScene(&scene); }
  void MoveBall(const Eigen::Vector3d& p) {
    for (int i = 0; i < 3; ++i) data->mocap_pos[i] = p[i];
    mj_forward(model, data);
  }
  PixelRect Update(SceneDamage* damage) {
    mjv_updateScene(model, data, &option, nullptr, &camera, mjCAT_ALL, &scene);
    return damage->Update(scene, context, kWidth, kHeight);
  }
  // the damage of the ball moved from `was` to `is`
  PixelRect Moved(SceneDamage* damage, const Eigen::Vector3d& was, const Eigen::Vector3d& is) {
    MoveBall(was);
    Update(damage);
    MoveBall(is);
    return Update(damage);
  }
};

// window pixel (from the bottom left) of a world point
Eigen::Vector2d Pixel(const Eigen::Vector3d& p) {
  const Eigen::Vector3d forward = (kTarget - kCamera).normalized();
  const Eigen::Vector3d right = forward.cross(Eigen::Vector3d::UnitZ()).normalized();
  const Eigen::Vector3d up = right.cross(forward);
  const Eigen::Vector3d d = p - kCamera;
  const double f = 0.5 * kHeight / std::tan(0.5 * kFovy * M_PI / 180.0);
  return {0.5 * kWidth + f * d.dot(right) / d.dot(forward),
          0.5 * kHeight + f * d.dot(up) / d.dot(forward)};
}

bool Holds(const PixelRect& r, const Eigen::Vector2d& px) {
  return px.x() >= r.x0 && px.x() < r.x1 && px.y() >= r.y0 && px.y() < r.y1;
}

// where the light's ray through p meets the height z
Eigen::Vector3d Shadow(const Eigen::Vector3d& p, double z) {
  return p + (p.z() - z) / -kLight.z() * kLight;
}

const PixelRect kWhole{0, 0, kWidth, kHeight};

TEST(Damage, TheFirstFrameIsWholeAndAnUnchangedSceneDamagesNothing) {
  Fixture f(Scene());
  SceneDamage damage;
  EXPECT_EQ(f.Update(&damage), kWhole);
  EXPECT_TRUE(f.Update(&damage).empty());
  damage.Reset();
  EXPECT_EQ(f.Update(&damage), kWhole);
}

TEST(Damage, AMovedBallDamagesWhereItWasWhereItIsAndWhereItsShadowsFall) {
  Fixture f(Scene());
  SceneDamage damage;
  const Eigen::Vector3d was(0.1, 0.0, 0.3), is(0.2, -0.1, 0.35);
  const PixelRect r = f.Moved(&damage, was, is);
  ASSERT_FALSE(r.empty());
  EXPECT_LT(r.area(), kWhole.area() / 4);
  for (const Eigen::Vector3d& p : {was, is}) {
    EXPECT_TRUE(Holds(r, Pixel(p))) << p.transpose();
    // the ball's edge, and its shadow on the table's top (z = 0)
    EXPECT_TRUE(Holds(r, Pixel(p + Eigen::Vector3d(0.0, 0.0, 0.05)))) << p.transpose();
    EXPECT_TRUE(Holds(r, Pixel(Shadow(p, 0.0)))) << p.transpose();
  }
  // the table catches the shadows: nothing reaches the floor below it
  EXPECT_FALSE(Holds(r, Pixel(Shadow(is, -0.8))));
  EXPECT_TRUE(f.Update(&damage).empty());
}

// The damage of a moved ball, its shadows off, is the bounds of its silhouettes (where it was and
// where it is) and the margin of three pixels, to a pixel and a half: no wider. (A cube's corners
// around each sphere, projected, bounded it three to four pixels wider on each side.)
TEST(Damage, AMovedBallDamagesItsSilhouettesBoundsAndNoMore) {
  Fixture f(Scene());
  f.scene.flags[mjRND_SHADOW] = 0;
  SceneDamage damage;
  const Eigen::Vector3d was(0.1, 0.0, 0.3), is(0.14, -0.02, 0.32);
  const PixelRect r = f.Moved(&damage, was, is);
  // the silhouettes' bounds, from points on the ball's surface (radius 0.05)
  double x0 = 1e9, y0 = 1e9, x1 = -1e9, y1 = -1e9;
  for (const Eigen::Vector3d& c : {was, is}) {
    for (int i = 0; i <= 200; ++i) {
      for (int j = 0; j < 200; ++j) {
        const double polar = M_PI * i / 200, azimuth = 2.0 * M_PI * j / 200;
        const Eigen::Vector3d p =
            c + 0.05 * Eigen::Vector3d(std::sin(polar) * std::cos(azimuth),
                                       std::sin(polar) * std::sin(azimuth), std::cos(polar));
        const Eigen::Vector2d px = Pixel(p);
        x0 = std::min(x0, px.x()), x1 = std::max(x1, px.x());
        y0 = std::min(y0, px.y()), y1 = std::max(y1, px.y());
      }
    }
  }
  EXPECT_LE(r.x0, x0 - 3.0);
  EXPECT_LE(r.y0, y0 - 3.0);
  EXPECT_GE(r.x1, x1 + 3.0);
  EXPECT_GE(r.y1, y1 + 3.0);
  EXPECT_GE(r.x0, x0 - 3.0 - 1.5);
  EXPECT_GE(r.y0, y0 - 3.0 - 1.5);
  EXPECT_LE(r.x1, x1 + 3.0 + 1.5);
  EXPECT_LE(r.y1, y1 + 3.0 + 1.5);
}

TEST(Damage, BeyondTheTableAShadowFallsToTheFloor) {
  Fixture f(Scene());
  SceneDamage damage;
  const Eigen::Vector3d was(-0.7, 0.7, 0.3), is(-0.75, 0.7, 0.3);  // beyond the table's corner
  const PixelRect r = f.Moved(&damage, was, is);
  for (const Eigen::Vector3d& p : {was, is})
    EXPECT_TRUE(Holds(r, Pixel(Shadow(p, -0.8)))) << p.transpose();
}

TEST(Damage, WhatCannotBeBoundedDamagesTheWholeFrame) {
  {  // a moved camera
    Fixture f(Scene());
    SceneDamage damage;
    f.Update(&damage);
    f.camera.type = mjCAMERA_FREE;
    EXPECT_EQ(f.Update(&damage), kWhole);
  }
  {  // a tilted plane: a shadow on it has no lowest point
    Fixture f(Scene("<geom type='plane' size='1 1 0.1' pos='2 0 0' euler='0 0.3 0'/>"));
    SceneDamage damage;
    f.Update(&damage);
    f.MoveBall({0.2, 0.0, 0.3});
    EXPECT_EQ(f.Update(&damage), kWhole);
  }
  {  // a spot light casting shadows
    Fixture f(Scene("<light castshadow='true' pos='0 0 2' dir='0 0 -1'/>"));
    SceneDamage damage;
    f.Update(&damage);
    f.MoveBall({0.2, 0.0, 0.3});
    EXPECT_EQ(f.Update(&damage), kWhole);
  }
  {  // a second directional light casting shadows: the lights share one shadow map
    Fixture f(Scene("<light directional='true' castshadow='true' pos='0 0 2' dir='0.3 0 -1'/>"));
    SceneDamage damage;
    f.Update(&damage);
    f.MoveBall({0.2, 0.0, 0.3});
    EXPECT_EQ(f.Update(&damage), kWhole);
  }
  {  // a reflective plane: the ball's mirror image lies outside its bound
    Fixture f(
        Scene("<geom type='plane' size='0.5 0.5 0.1' pos='1 1 0.01' "
              "material='mirror'/>"));
    SceneDamage damage;
    f.Update(&damage);
    f.MoveBall({0.2, 0.0, 0.3});
    EXPECT_EQ(f.Update(&damage), kWhole);
  }
  {  // another setting of the scene (wireframe)
    Fixture f(Scene());
    SceneDamage damage;
    f.Update(&damage);
    f.scene.flags[mjRND_WIREFRAME] = 1;
    EXPECT_EQ(damage.Update(f.scene, f.context, kWidth, kHeight), kWhole);
  }
}

TEST(Damage, ARectangleToRedrawHoldsEachLineWholeOrNotAtAll) {
  Fixture f(Scene());
  SceneDamage damage;
  f.Update(&damage);
  // a line on the table from the ball's place outwards, added after the model's geoms
  mjv_updateScene(f.model, f.data, &f.option, nullptr, &f.camera, mjCAT_ALL, &f.scene);
  mjvGeom* line = f.scene.geoms + f.scene.ngeom++;
  const float rgba[4] = {0, 0, 0, 1};
  mjv_initGeom(line, mjGEOM_LINE, nullptr, nullptr, nullptr, rgba);
  mjv_makeConnector(line, mjGEOM_LINE, 3.0, 0.1, 0.0, 0.001, 0.5, -0.4, 0.001);
  damage.Update(f.scene, f.context, kWidth, kHeight);
  const Eigen::Vector2d a = Pixel({0.1, 0.0, 0.001}), b = Pixel({0.5, -0.4, 0.001});
  const PixelRect around_a{static_cast<int>(a.x()) - 2, static_cast<int>(a.y()) - 2,
                           static_cast<int>(a.x()) + 2, static_cast<int>(a.y()) + 2};
  const PixelRect grown = damage.WithWholeLines(around_a);
  EXPECT_TRUE(Holds(grown, a));
  EXPECT_TRUE(Holds(grown, b));
  const PixelRect apart{0, kHeight - 10, 10, kHeight};  // a corner the line does not reach
  EXPECT_EQ(damage.WithWholeLines(apart), apart);
}

TEST(Damage, ARedrawDrawsEveryGeomButTheLinesWhollyOutsideItsRectangle) {
  Fixture f(Scene());
  SceneDamage damage;
  f.Update(&damage);
  // two lines on the table, one near the ball, one at the far corner, between the model's geoms
  mjv_updateScene(f.model, f.data, &f.option, nullptr, &f.camera, mjCAT_ALL, &f.scene);
  const int model_geoms = f.scene.ngeom;
  const float rgba[4] = {0, 0, 0, 1};
  auto add_line = [&](const Eigen::Vector3d& a, const Eigen::Vector3d& b) {
    mjvGeom* line = f.scene.geoms + f.scene.ngeom++;
    mjv_initGeom(line, mjGEOM_LINE, nullptr, nullptr, nullptr, rgba);
    mjv_makeConnector(line, mjGEOM_LINE, 3.0, a.x(), a.y(), a.z(), b.x(), b.y(), b.z());
  };
  add_line({0.1, 0.0, 0.001}, {0.15, -0.05, 0.001});
  add_line({-0.5, 0.5, 0.001}, {-0.55, 0.55, 0.001});
  // and a ball after them, far from everything: not a line, it is kept wherever it is
  mjvGeom* ball = f.scene.geoms + f.scene.ngeom++;
  mjv_initGeom(ball, mjGEOM_SPHERE, nullptr, nullptr, nullptr, rgba);
  ball->size[0] = ball->size[1] = ball->size[2] = 0.01f;
  ball->pos[0] = 0.5f, ball->pos[1] = 0.5f, ball->pos[2] = 0.1f;
  damage.Update(f.scene, f.context, kWidth, kHeight);

  const Eigen::Vector2d near = Pixel({0.1, 0.0, 0.001});
  const PixelRect rect =
      damage.WithWholeLines({static_cast<int>(near.x()) - 3, static_cast<int>(near.y()) - 3,
                             static_cast<int>(near.x()) + 3, static_cast<int>(near.y()) + 3});
  ASSERT_FALSE(Holds(rect, Pixel({-0.5, 0.5, 0.001})));
  std::vector<mjvGeom> kept;
  damage.KeptFor(rect, f.scene, &kept);
  ASSERT_EQ(kept.size(), static_cast<size_t>(f.scene.ngeom - 1));  // the far line is left out
  for (int i = 0; i < model_geoms; ++i) EXPECT_EQ(kept[i].objid, f.scene.geoms[i].objid);
  EXPECT_EQ(kept[model_geoms].type, mjGEOM_LINE);
  EXPECT_FLOAT_EQ(kept[model_geoms].pos[0], f.scene.geoms[model_geoms].pos[0]);
  EXPECT_EQ(kept.back().type, mjGEOM_SPHERE);
  // the whole frame keeps everything
  damage.KeptFor(kWhole, f.scene, &kept);
  EXPECT_EQ(kept.size(), static_cast<size_t>(f.scene.ngeom));
}

}  // namespace damage_test
}  // namespace sim
