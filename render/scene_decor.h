#pragma once
// What every view of the twin draws on top of MuJoCo's scene: markers added to the
// abstract scene and the four-corner text overlay. Shared by the off-screen
// renderer and the live window so both show the same picture.

#include <mujoco/mujoco.h>

#include <vector>

#include "render/offscreen_renderer.h"

namespace handjog::render {

// Appends `markers` to `scene` after mjv_updateScene, as many as fit in its free
// geom slots; returns how many were added. Allocates nothing.
int AddMarkers(const std::vector<SceneMarker>& markers, mjvScene* scene);

// Draws the overlay's non-empty corners into `viewport` of the current buffer.
void DrawOverlay(const OverlayText& overlay, mjrRect viewport, const mjrContext& context);

// MuJoCo's font scale for an image of this height.
int FontScaleFor(int height);

}  // namespace handjog::render
