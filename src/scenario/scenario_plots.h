#pragma once
// The plots of one scenario run, built from a Recording and rendered with MuJoCo's
// figures (render/plot.h):
//  response.png  per chosen joint: ground-truth position against the reference
//                speed (teleop's request) and the command after safety, with the
//                joint limit and its margin when the run comes near them (the
//                original work's robot-response plot);
//  walls.png     whole body: the distance of the robot to its nearest virtual
//                wall, and per wall the distance of the robot geom nearest to it
//                (legend "wall: geom" at that wall's closest approach), with the
//                safety margin and the wall drawn;
//  timeline.png  mode, engagement, tracking and every safety code raised, as lanes.

#include <string>
#include <vector>

#include "render/plot.h"
#include "scenario/series_recorder.h"

namespace handjog::scenario {

// Panels of the response plot for `joints` (0..5); empty = JointThatMovedMost.
std::vector<render::PlotPanel> ResponsePanels(const Recording& rec, std::vector<int> joints);
std::vector<render::PlotPanel> WallPanels(const Recording& rec);
std::vector<render::PlotPanel> TimelinePanels(const Recording& rec);

struct PlotFiles {
  std::string response, walls, timeline;   // paths written
};

// Renders the three plots into dir (response.png, walls.png, timeline.png).
// Throws std::runtime_error when GL or the disk fails.
PlotFiles WriteScenarioPlots(const Recording& rec, const std::vector<int>& joints,
                             const std::string& dir);

}  // namespace handjog::scenario
