#include "render/scene_decor.h"

namespace handjog::render {
namespace {

// Draws one overlay corner, unless it is empty.
void DrawCorner(const OverlayCorner& corner, int gridpos, mjrRect viewport,
                const mjrContext& context) {
  if (corner.title.empty() && corner.content.empty()) return;
  mjr_overlay(mjFONT_NORMAL, gridpos, viewport, corner.title.c_str(), corner.content.c_str(),
              &context);
}

}  // namespace

int FontScaleFor(int height) {
  if (height < 400) return mjFONTSCALE_100;
  if (height <= 900) return mjFONTSCALE_150;
  return mjFONTSCALE_200;
}

int AddMarkers(const std::vector<SceneMarker>& markers, mjvScene* scene) {
  int added = 0;
  for (const SceneMarker& mk : markers) {
    if (scene->ngeom >= scene->maxgeom) break;
    mjvGeom* g = scene->geoms + scene->ngeom;
    // a decoration: no object behind it, not selectable, lit like the scene
    const mjtNum size[3] = {mk.radius, mk.radius, mk.radius};
    if (mk.shape == SceneMarker::Shape::kSphere) {
      mjv_initGeom(g, mjGEOM_SPHERE, size, mk.from, nullptr, mk.rgba);
    } else {
      mjv_initGeom(g, mjGEOM_CAPSULE, size, nullptr, nullptr, mk.rgba);
      mjv_makeConnector(g, mjGEOM_CAPSULE, mk.radius, mk.from[0], mk.from[1], mk.from[2],
                        mk.to[0], mk.to[1], mk.to[2]);
    }
    g->category = mjCAT_DECOR;
    g->objtype = mjOBJ_UNKNOWN;
    g->objid = -1;
    g->segid = scene->ngeom;
    ++scene->ngeom;
    ++added;
  }
  return added;
}

void DrawOverlay(const OverlayText& overlay, mjrRect viewport, const mjrContext& context) {
  DrawCorner(overlay.top_left, mjGRID_TOPLEFT, viewport, context);
  DrawCorner(overlay.top_right, mjGRID_TOPRIGHT, viewport, context);
  DrawCorner(overlay.bottom_left, mjGRID_BOTTOMLEFT, viewport, context);
  DrawCorner(overlay.bottom_right, mjGRID_BOTTOMRIGHT, viewport, context);
}

}  // namespace handjog::render
