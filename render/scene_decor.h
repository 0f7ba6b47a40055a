#pragma once
// What every view of the twin adds to MuJoCo's scene: the visible groups and
// contacts, markers and tints applied to the abstract scene. Shared by the
// off-screen renderer and the live window so both show the same picture (the HUD
// over it is render/hud.h).

#include <mujoco/mujoco.h>

#include <vector>

#include "render/offscreen_renderer.h"

namespace handjog::render {

// The view options every view uses: geom and site groups 0-2 shown (2 = the
// translucent virtual walls), 3-5 hidden; contact points and contact forces drawn.
void SetViewOptions(mjvOption* option);

// Appends `markers` to `scene` after mjv_updateScene, as many as fit in its free
// geom slots; returns how many were added. Allocates nothing.
int AddMarkers(const std::vector<SceneMarker>& markers, mjvScene* scene);

// Recolours the scene's geoms that draw model geoms named in `tints` (after
// mjv_updateScene, before the markers); returns how many scene geoms changed.
// Allocates nothing.
int TintGeoms(const std::vector<GeomTint>& tints, mjvScene* scene);

// MuJoCo's font scale for an image of this height.
int FontScaleFor(int height);

}  // namespace handjog::render
