// Where a frame may differ from the one before it: the part of the image to redraw.
//
// A frame's scene is MuJoCo's abstract scene (mjvScene) after the renderer's own geoms are added.
// Between two frames of one camera a pixel can change only where a geom changed: every geom whose
// type, frame, size, colour or material differs at its place in the scene, or that is new or gone,
// damages the pixels of its bounding volume as it was and as it is, and those of its shadow. A
// shadow lies where the light's rays leave the geom, down to the lowest surface of the scene: the
// bounding sphere swept along the light's direction to below every geom, a few shadow-map texels
// wider (the map's filtering). The damage is the screen rectangle around the projections of all of
// these, a few pixels wider (multisampling, line widths).
//
// The whole frame is damaged where this cannot be bounded: the first frame, a moved camera or
// light, other settings of the scene (its flags, transform, frame), a light that casts shadows
// from a point or a second one casting shadows (only one directional light is bounded), a tilted
// plane, a reflective plane or box, skins, labels, a geom without a bound (meshes of no model
// geom, height fields) or a bound reaching behind the camera.
#pragma once

#include <mujoco/mujoco.h>

#include <vector>

#include "sim/render/gl_clip.h"

namespace sim {

class SceneDamage {
 public:
  // the rectangle of `viewport` to redraw for `scn` (a frame of `width` x `height` pixels) since
  // the scene of the last call; remembers `scn` for the next
  PixelRect Update(const mjvScene& scn, const mjrContext& con, int width, int height);
  // `rect` grown until every line of the last scene (MuJoCo's line geoms: the path and the ink)
  // lies wholly inside it or wholly outside: llvmpipe draws a line that crosses the scissor's
  // edge a little differently near that edge (a few pixels by up to 20 levels of 255)
  PixelRect WithWholeLines(PixelRect rect) const;
  // the bounds of the geoms that changed at the last call, as they were and as they are (those
  // that cast shadows: where the shadow map may differ)
  const std::vector<Capsule>& moved() const { return moved_; }
  // the last scene's geoms that can draw inside `rect` (one `WithWholeLines` gave), in their
  // order: all but the lines wholly outside it (lines cast no shadow, so they touch no pixel
  // outside their footprint, where every other geom may, through the shadow map)
  void KeptFor(const PixelRect& rect, const mjvScene& scn, std::vector<mjvGeom>* kept) const;
  // the next frame is damaged whole (another camera or image was drawn in between)
  void Reset() { valid_ = false; }

 private:
  // the scene's own settings a frame depends on, beside its camera, lights and geoms
  struct Settings {
    mjtByte flags[mjNRNDFLAG];
    mjtByte enabletransform;
    float translate[3], rotate[4], scale;
    int framewidth;
    float framergb[3];
  };
  static Settings SettingsOf(const mjvScene& scn);

  bool valid_ = false;
  Settings settings_{};
  mjvGLCamera camera_{};
  std::vector<mjvLight> lights_;
  std::vector<mjvGeom> geoms_;
  struct Line {
    int geom;  // its index in the scene
    PixelRect footprint;
  };
  std::vector<Line> lines_;
  std::vector<Capsule> moved_;
};

}  // namespace sim
