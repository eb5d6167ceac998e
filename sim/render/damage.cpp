#include "sim/render/damage.h"

#include <Eigen/Dense>
#include <algorithm>
#include <cmath>
#include <cstring>
#include <limits>

namespace sim {

namespace {

using Vec = Eigen::Vector3f;

// pixels added around every projected bound (the samples of the edge pixels, rounding), and
// shadow-map texels around every shadow (the map's linear filtering and its depth offset)
constexpr float kPixelMargin = 3.0f;
constexpr float kShadowTexels = 4.0f;

// a geom's bounding volume: the points within `radius` of the segment [a, b]
struct Bound {
  bool bounded = false;
  Vec a, b;
  float radius = 0.0f;
  float pixels = 0.0f;  // extra pixels around its projection (a line's width)
  bool casts_shadow = true;
};

Bound BoundOf(const mjvGeom& g, const mjrContext& con) {
  Bound bound;
  const Vec pos(g.pos[0], g.pos[1], g.pos[2]);
  const Vec z(g.mat[2], g.mat[5], g.mat[8]);  // the geom's z axis
  const float s0 = std::abs(g.size[0]), s1 = std::abs(g.size[1]), s2 = std::abs(g.size[2]);
  bound.a = bound.b = pos;
  bound.bounded = true;
  switch (g.type) {
    case mjGEOM_LINE:  // from pos along z, size[2] long, size[0] line widths wide; no shadow
      bound.b = pos + s2 * z;
      bound.pixels = 0.5f * s0 * con.lineWidth;
      bound.casts_shadow = false;
      break;
    case mjGEOM_ARROW:
    case mjGEOM_ARROW1:
    case mjGEOM_ARROW2:  // size[2] long from pos, its head 1.75 times the shaft's width
      bound.radius = s2 + 2.0f * std::max(s0, s1);
      break;
    case mjGEOM_SPHERE:
    case mjGEOM_ELLIPSOID:
      bound.radius = std::max({s0, s1, s2});
      break;
    case mjGEOM_CAPSULE:
    case mjGEOM_CYLINDER:  // the axis, size[2] each way, size[0] around
      bound.a = pos - s2 * z, bound.b = pos + s2 * z;
      bound.radius = s0;
      break;
    case mjGEOM_BOX:
      bound.radius = std::sqrt(s0 * s0 + s1 * s1 + s2 * s2);
      break;
    default:  // meshes and others: the model's bounding sphere where the geom is a model geom's
      bound.radius = g.modelrbound;
      bound.bounded = g.modelrbound > 0.0f && g.type != mjGEOM_PLANE && g.type != mjGEOM_HFIELD;
  }
  if (bound.radius > 0.0f) bound.radius *= 1.001f;  // float rounding of the sizes
  return bound;
}

bool SameGeom(const mjvGeom& a, const mjvGeom& b) {
  return a.type == b.type && a.dataid == b.dataid && a.objtype == b.objtype && a.objid == b.objid &&
         a.category == b.category && a.texid == b.texid && a.texuniform == b.texuniform &&
         a.texcoord == b.texcoord && a.segid == b.segid &&
         std::memcmp(a.texrepeat, b.texrepeat, sizeof(a.texrepeat)) == 0 &&
         std::memcmp(a.size, b.size, sizeof(a.size)) == 0 &&
         std::memcmp(a.pos, b.pos, sizeof(a.pos)) == 0 &&
         std::memcmp(a.mat, b.mat, sizeof(a.mat)) == 0 &&
         std::memcmp(a.rgba, b.rgba, sizeof(a.rgba)) == 0 && a.emission == b.emission &&
         a.specular == b.specular && a.shininess == b.shininess && a.reflectance == b.reflectance &&
         a.modelrbound == b.modelrbound && std::strncmp(a.label, b.label, sizeof(a.label)) == 0;
}

bool SameLight(const mjvLight& a, const mjvLight& b) { return std::memcmp(&a, &b, sizeof(a)) == 0; }

bool SameCamera(const mjvGLCamera& a, const mjvGLCamera& b) {
  return std::memcmp(&a, &b, sizeof(a)) == 0;
}

// the camera's projection onto window pixels (bottom-up), as mjr_render sets it
class Projection {
 public:
  Projection(const mjvGLCamera& cam, int width, int height)
      : pos_(cam.pos[0], cam.pos[1], cam.pos[2]),
        forward_(cam.forward[0], cam.forward[1], cam.forward[2]),
        up_(cam.up[0], cam.up[1], cam.up[2]),
        right_(forward_.cross(up_)),
        near_(cam.frustum_near),
        bottom_(cam.frustum_bottom),
        top_(cam.frustum_top),
        width_(width),
        height_(height) {
    const float half = 0.5f * width / height * (top_ - bottom_);
    left_ = cam.frustum_center - half;
    right_edge_ = cam.frustum_center + half;
  }
  // the pixels' bounds of the sphere (c, r), exact: each bound is where a plane through the eye
  // and the window's other axis touches the sphere; false where the sphere does not lie wholly in
  // front of the near plane
  bool SphereBounds(const Vec& c, float r, float* x0, float* x1, float* y0, float* y1) const {
    const Vec d = c - pos_;
    const float depth = d.dot(forward_);
    if (!(depth - r > near_)) return false;
    // the slopes u / depth of the two tangent planes, for the offset u along one window axis
    const float q = depth * depth - r * r;
    auto tangents = [&](float u, float* lo, float* hi) {
      const float root = r * std::sqrt(u * u + q);
      *lo = (u * depth - root) / q, *hi = (u * depth + root) / q;
    };
    float left, right, bottom, top;
    tangents(d.dot(right_), &left, &right);
    tangents(d.dot(up_), &bottom, &top);
    *x0 = (left * near_ - left_) / (right_edge_ - left_) * width_;
    *x1 = (right * near_ - left_) / (right_edge_ - left_) * width_;
    *y0 = (bottom * near_ - bottom_) / (top_ - bottom_) * height_;
    *y1 = (top * near_ - bottom_) / (top_ - bottom_) * height_;
    return true;
  }

 private:
  Vec pos_, forward_, up_, right_;
  float near_, bottom_, top_, left_ = 0.0f, right_edge_ = 0.0f;
  int width_, height_;
};

// the scene's shadow-casting lights' directions; false where a shadow cannot be bounded
// (one light at most: MuJoCo draws every light's shadow map into the same buffer, so with two
// the texels kept from the last frame would be the other light's)
bool ShadowDirections(const mjvScene& scn, std::vector<Vec>* dirs) {
  if (!scn.flags[mjRND_SHADOW]) return true;
  for (int i = 0; i < scn.nlight; ++i) {
    const mjvLight& l = scn.lights[i];
    if (!l.castshadow) continue;
    if (!dirs->empty()) return false;  // a second one
    const Vec dir = Vec(l.dir[0], l.dir[1], l.dir[2]).normalized();
    if (!l.directional || !(dir.z() < -1e-3f)) return false;
    dirs->push_back(dir);
  }
  return true;
}

// what a geom's bound does not hold: a mirror image (a reflective plane or box), skins (their
// vertices move within geoms that stay the same), labels (text beside the geom)
bool Bounded(const mjvScene& scn) {
  if (scn.nskin > 0) return false;
  for (int i = 0; i < scn.ngeom; ++i) {
    const mjvGeom& g = scn.geoms[i];
    if (g.label[0] != 0) return false;
    if (scn.flags[mjRND_REFLECTION] && g.reflectance > 0.0f &&
        (g.type == mjGEOM_PLANE || g.type == mjGEOM_BOX)) {
      return false;
    }
  }
  return true;
}

// the lowest point of a geom (+inf for one without a bound, which damages the whole frame
// anyway); false for a tilted plane, whose surface goes on below any point
bool LowestOf(const mjvGeom& g, const mjrContext& con, float* z) {
  const bool upright = g.mat[8] > 1.0f - 1e-6f;
  if (g.type == mjGEOM_PLANE) {
    *z = g.pos[2];
    return std::abs(g.mat[8]) > 1.0f - 1e-6f;
  }
  if (g.type == mjGEOM_BOX && upright) {
    *z = g.pos[2] - std::abs(g.size[2]);
    return true;
  }
  const Bound b = BoundOf(g, con);
  *z = b.bounded ? std::min(b.a.z(), b.b.z()) - b.radius : std::numeric_limits<float>::max();
  return true;
}

// a horizontal top face that catches shadows (what lies under it is in its shadow already): a box
// standing upright or a horizontal plane, the same in both frames
struct Catcher {
  Vec pos;
  Eigen::Matrix3f rot;
  float half_x, half_y, top, bottom;
};

// where the shadow of the sphere (c, r) along `dir` ends: on the highest catcher whose top face
// the shadow's cross-section (within r / |dir.z| of the ray through c) reaches wholly, else below
// the lowest point; the parameter t along dir at which the swept sphere is past it
float ShadowEnd(const Vec& c, float r, const Vec& dir, const std::vector<Catcher>& catchers,
                float lowest) {
  float floor_z = lowest;
  const float spread = r / -dir.z();
  for (const Catcher& k : catchers) {
    // a sphere reaching into the box: its part inside is hidden from the light by the top face
    if (k.top <= floor_z || c.z() + r <= k.top || c.z() - r < k.bottom) continue;
    const Vec at = c + std::max(0.0f, c.z() - k.top) / -dir.z() * dir;
    const Vec local = k.rot.transpose() * (at - k.pos), own = k.rot.transpose() * (c - k.pos);
    const bool inside = std::abs(local.x()) + spread <= k.half_x &&
                        std::abs(local.y()) + spread <= k.half_y &&
                        std::abs(own.x()) + r <= k.half_x && std::abs(own.y()) + r <= k.half_y;
    if (inside) floor_z = k.top;
  }
  return std::max(0.0f, (c.z() + r - floor_z) / -dir.z());
}

// the window pixels of the points within `r` of [a, b] and `pixels` around them, clipped to the
// frame; false if a point is not in front of the camera. (The points are the hull of the spheres
// at a and b, so their projection's bounds are the spheres' together.)
bool Footprint(const Projection& projection, const Vec& a, const Vec& b, float r, float pixels,
               int width, int height, PixelRect* rect) {
  float x0 = std::numeric_limits<float>::max(), y0 = x0, x1 = -x0, y1 = -x0;
  for (const Vec& end : {a, b}) {
    float ex0, ex1, ey0, ey1;
    if (!projection.SphereBounds(end, r, &ex0, &ex1, &ey0, &ey1)) return false;
    x0 = std::min(x0, ex0), x1 = std::max(x1, ex1), y0 = std::min(y0, ey0), y1 = std::max(y1, ey1);
  }
  const float m = kPixelMargin + pixels;
  if (!std::isfinite(x0 + y0 + x1 + y1 + m)) return false;
  // (clamped to just beyond the frame before the casts)
  auto x = [width](float v) { return std::clamp(v, -1.0f, width + 1.0f); };
  auto y = [height](float v) { return std::clamp(v, -1.0f, height + 1.0f); };
  const PixelRect around{
      static_cast<int>(std::floor(x(x0 - m))), static_cast<int>(std::floor(y(y0 - m))),
      static_cast<int>(std::ceil(x(x1 + m))), static_cast<int>(std::ceil(y(y1 + m)))};
  *rect = around.Intersected({0, 0, width, height});
  return true;
}

}  // namespace

SceneDamage::Settings SceneDamage::SettingsOf(const mjvScene& scn) {
  Settings s;
  std::memset(&s, 0, sizeof(s));  // (compared byte by byte)
  std::memcpy(s.flags, scn.flags, sizeof(s.flags));
  s.enabletransform = scn.enabletransform;
  std::memcpy(s.translate, scn.translate, sizeof(s.translate));
  std::memcpy(s.rotate, scn.rotate, sizeof(s.rotate));
  s.scale = scn.scale;
  s.framewidth = scn.framewidth;
  std::memcpy(s.framergb, scn.framergb, sizeof(s.framergb));
  return s;
}

PixelRect SceneDamage::WithWholeLines(PixelRect rect) const {
  if (rect.empty()) return rect;
  for (bool grown = true; grown;) {
    grown = false;
    for (const Line& l : lines_) {
      const PixelRect& line = l.footprint;
      const PixelRect with = rect.United(line);
      if (!line.empty() && !rect.Intersected(line).empty() && !(with == rect)) {
        rect = with;
        grown = true;
      }
    }
  }
  return rect;
}

void SceneDamage::KeptFor(const PixelRect& rect, const mjvScene& scn,
                          std::vector<mjvGeom>* kept) const {
  kept->clear();
  auto line = lines_.begin();
  for (int i = 0; i < scn.ngeom; ++i) {
    while (line != lines_.end() && line->geom < i) ++line;
    const bool outside =
        line != lines_.end() && line->geom == i && rect.Intersected(line->footprint).empty();
    if (!outside) kept->push_back(scn.geoms[i]);
  }
}

PixelRect SceneDamage::Update(const mjvScene& scn, const mjrContext& con, int width, int height) {
  const PixelRect whole{0, 0, width, height};
  const mjvGLCamera camera = mjv_averageCamera(scn.camera, scn.camera + 1);
  const std::vector<mjvLight> lights(scn.lights, scn.lights + scn.nlight);
  const std::vector<mjvGeom> geoms(scn.geoms, scn.geoms + scn.ngeom);

  const Settings settings = SettingsOf(scn);
  bool bounded = valid_ && SameCamera(camera, camera_) && lights.size() == lights_.size() &&
                 std::equal(lights.begin(), lights.end(), lights_.begin(), SameLight) &&
                 !scn.stereo && std::memcmp(&settings, &settings_, sizeof(settings)) == 0 &&
                 Bounded(scn);
  std::vector<Vec> shadows;
  bounded = bounded && ShadowDirections(scn, &shadows);
  // the lowest point of either frame's geoms, where every shadow has landed
  float lowest = std::numeric_limits<float>::max();
  const std::vector<mjvGeom>* frames[] = {&geoms, &geoms_};
  for (const std::vector<mjvGeom>* frame : frames) {
    for (const mjvGeom& g : *frame) {
      float z = lowest;
      bounded = bounded && LowestOf(g, con, &z);
      lowest = std::min(lowest, z);
    }
  }

  // the upright boxes and planes of both frames: their top faces catch the shadows
  std::vector<Catcher> catchers;
  for (size_t i = 0; i < std::min(geoms.size(), geoms_.size()); ++i) {
    const mjvGeom& g = geoms[i];
    const bool box = g.type == mjGEOM_BOX, plane = g.type == mjGEOM_PLANE;
    if (!(box || plane) || !(g.mat[8] > 1.0f - 1e-6f) || !SameGeom(g, geoms_[i])) continue;
    Catcher k;
    k.pos = Vec(g.pos[0], g.pos[1], g.pos[2]);
    k.rot = Eigen::Map<const Eigen::Matrix<float, 3, 3, Eigen::RowMajor>>(g.mat);
    // a plane of size 0 is drawn as far as the eye sees
    k.half_x = plane && g.size[0] <= 0.0f ? 1e6f : std::abs(g.size[0]);
    k.half_y = plane && g.size[1] <= 0.0f ? 1e6f : std::abs(g.size[1]);
    k.top = g.pos[2] + (box ? std::abs(g.size[2]) : 0.0f);
    k.bottom = g.pos[2] - (box ? std::abs(g.size[2]) : 0.0f);
    catchers.push_back(k);
  }

  PixelRect damage;
  const Projection projection(camera, width, height);
  const float texel = 2.0f * con.shadowClip / std::max(1, con.shadowSize - 2);
  // adds the pixels of the points within `r` of [a, b]; false if one is not in front
  auto add = [&](const Vec& a, const Vec& b, float r, float pixels) {
    PixelRect rect;
    if (!Footprint(projection, a, b, r, pixels, width, height, &rect)) return false;
    damage = damage.United(rect);
    return true;
  };
  moved_.clear();
  auto add_geom = [&](const mjvGeom& g) {
    const Bound b = BoundOf(g, con);
    if (!b.bounded || !add(b.a, b.b, b.radius, b.pixels)) return false;
    if (!b.casts_shadow) return true;
    moved_.push_back({{b.a.x(), b.a.y(), b.a.z()}, {b.b.x(), b.b.y(), b.b.z()}, b.radius});
    for (const Vec& dir : shadows) {
      const float r = b.radius + kShadowTexels * texel;
      // from each end of the segment down the light's rays to below the lowest point
      for (const Vec& end : {b.a, b.b}) {
        const float t = ShadowEnd(end, r, dir, catchers, lowest);
        if (!add(end, end + t * dir, r, 0.0f)) return false;
      }
    }
    return true;
  };
  const size_t n = std::max(geoms.size(), geoms_.size());
  for (size_t i = 0; i < n && bounded; ++i) {
    const bool was = i < geoms_.size(), is = i < geoms.size();
    if (was && is && SameGeom(geoms_[i], geoms[i])) continue;
    if (was) bounded = add_geom(geoms_[i]);
    if (is && bounded) bounded = add_geom(geoms[i]);
  }

  // the lines' footprints, which a rectangle to redraw holds whole or not at all
  lines_.clear();
  for (size_t i = 0; i < geoms.size(); ++i) {
    const mjvGeom& g = geoms[i];
    if (g.type != mjGEOM_LINE) continue;
    const Bound b = BoundOf(g, con);
    PixelRect rect;
    if (Footprint(projection, b.a, b.b, b.radius, b.pixels, width, height, &rect))
      lines_.push_back({static_cast<int>(i), rect});
  }

  valid_ = true;
  settings_ = settings;
  camera_ = camera;
  lights_ = lights;
  geoms_ = geoms;
  return bounded ? damage : whole;
}

}  // namespace sim
