#pragma once
// The plots of one scenario run, built from a Recording and written as SVG
// (render/svg_plot.h), each time plot with the first failure as a vertical marker:
//  response.svg  per chosen joint: ground-truth position against the reference
//                position, and the reference speed (teleop's request) against the
//                command after safety and the twin's speed, with the joint limit and
//                its margin when the run comes near them;
//  walls.svg     whole body: the distance of the robot to its nearest virtual wall,
//                per wall the distance of the robot geom nearest to it (legend
//                "wall: geom" at that wall's closest approach), both with the margin
//                band and the wall; then the critical band zoomed: a y-range from
//                just past the deepest penetration to 1.25 x the margin, so that a
//                few millimetres beyond a wall read at once;
//  timeline.svg  engagement, tracking, every mode seen and every safety code raised,
//                one labelled lane each;
//  paths.svg     top view (x-y) and side view (x-z), equal scales: the TCP's path and
//                the path of the robot's point nearest to the nearest wall, against
//                the walls seen edge-on (their far side shaded) and the cell's boxes
//                as outlines (where they were at the start).

#include <optional>
#include <string>
#include <vector>

#include "render/svg_plot.h"
#include "scenario/series_recorder.h"

namespace handjog::scenario {

// What the verdicts add to the plots.
struct PlotMarks {
  std::optional<double> failure_s;   // sim s of the first failure (none: passed)
  std::string failure_what;          // the expectation that failed first
};

// Panels of the response plot for `joints` (0..5); empty = JointThatMovedMost.
std::vector<render::PlotPanel> ResponsePanels(const Recording& rec, std::vector<int> joints,
                                              const PlotMarks& marks = {});
// Nearest wall, each wall, and the zoomed critical band (three panels).
std::vector<render::PlotPanel> WallPanels(const Recording& rec, const PlotMarks& marks = {});
std::vector<render::PlotPanel> TimelinePanels(const Recording& rec, const PlotMarks& marks = {});
// Top view (x-y), then side view (x-z).
std::vector<render::PlotPanel> PathPanels(const Recording& rec, const PlotMarks& marks = {});

struct PlotFiles {
  std::string response, walls, timeline, paths;   // paths written
};

// Writes the four plots into dir (response.svg, walls.svg, timeline.svg, paths.svg).
// Throws std::runtime_error when the disk fails.
PlotFiles WriteScenarioPlots(const Recording& rec, const std::vector<int>& joints,
                             const std::string& dir, const PlotMarks& marks = {});

}  // namespace handjog::scenario
