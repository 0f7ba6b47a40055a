// Segmenting an action at motion pauses and gripper events (trajectory.h), and a
// piece as an action of its own.

#include "teach/trajectory.h"

#include <algorithm>
#include <cmath>
#include <string>
#include <utility>
#include <vector>

namespace handjog::teach {

Segmentation Segment(const Action& action, const SegmentParams& p) {
  Segmentation seg;
  const std::vector<ActionSample>& s = action.samples;
  const std::size_t n = s.size();
  if (n < 2) {
    if (n == 1) seg.pieces.push_back({0, 0, "end"});
    return seg;
  }
  // still[k]: every joint slower than the threshold (speed from the positions);
  // stopped[k]: slower than a tenth of it, where a pause really begins and ends (a
  // smooth stop spends a while just under the threshold)
  std::vector<bool> still(n), stopped(n);
  for (std::size_t k = 0; k < n; ++k) {
    const std::size_t a = k == 0 ? 0 : k - 1, b = std::min(k + 1, n - 1);
    const Vector6d v = (s[b].q - s[a].q) / (static_cast<double>(b - a) * action.period_s);
    still[k] = v.cwiseAbs().maxCoeff() < p.pause_speed;
    stopped[k] = v.cwiseAbs().maxCoeff() < 0.1 * p.pause_speed;
  }
  // cut candidates: (sample index, reason)
  std::vector<std::pair<std::size_t, const char*>> cuts;
  auto gripper_high = [&](std::size_t k) { return s[k].gripper >= p.gripper_step; };
  const auto min_pause = static_cast<std::size_t>(std::ceil(p.min_pause_s / action.period_s));
  std::size_t k = 0;
  std::vector<bool> in_pause(n, false);
  while (k < n) {
    if (!still[k]) { ++k; continue; }
    std::size_t e = k;
    while (e + 1 < n && still[e + 1]) ++e;
    const std::size_t run_begin = k, run_end = e;
    // narrow the run to where the motion has stopped
    while (k < e && !stopped[k]) ++k;
    while (e > k && !stopped[e]) --e;
    if (stopped[k] && e - k + 1 > min_pause) {
      for (std::size_t i = k; i <= e; ++i) in_pause[i] = true;
      bool grip = false;
      for (std::size_t i = k + 1; i <= e; ++i) grip |= gripper_high(i) != gripper_high(i - 1);
      const bool at_start = run_begin == 0, at_end = run_end == n - 1;
      if (!at_start && !at_end) {
        if (grip) {
          cuts.push_back({k, "pause"});
          cuts.push_back({e, "gripper"});
        } else {
          cuts.push_back({(k + e) / 2, "pause"});
        }
      } else if (grip) {
        // a grasp at the very start or end still makes a piece of its own
        cuts.push_back({at_start ? e : k, "gripper"});
      }
    }
    k = run_end + 1;
  }
  // gripper changes while moving cut where they happen
  for (std::size_t i = 1; i < n; ++i)
    if (!in_pause[i] && gripper_high(i) != gripper_high(i - 1)) cuts.push_back({i, "gripper"});
  std::sort(cuts.begin(), cuts.end());
  // pieces, merging those shorter than min_segment_s into the next
  const auto min_len = static_cast<std::size_t>(std::ceil(p.min_segment_s / action.period_s));
  std::size_t begin = 0;
  for (const auto& [at, reason] : cuts) {
    if (at <= begin || at - begin < min_len || n - 1 - at < min_len) continue;
    seg.pieces.push_back({begin, at, reason});
    seg.boundaries_s.push_back(s[at].t);
    begin = at;
  }
  seg.pieces.push_back({begin, n - 1, "end"});
  return seg;
}

Action PieceOf(const Action& action, const Segmentation::Piece& piece, int k) {
  Action a = action;
  a.name = action.name + "_seg" + std::to_string(k);
  if (a.name.size() > 64) a.name = action.name.substr(0, 64 - 4 - std::to_string(k).size()) +
                                   "_seg" + std::to_string(k);
  a.source = "segment: " + action.name + " " + std::to_string(k);
  a.samples.assign(action.samples.begin() + static_cast<long>(piece.begin),
                   action.samples.begin() + static_cast<long>(piece.end) + 1);
  for (std::size_t i = 0; i < a.samples.size(); ++i)
    a.samples[i].t = static_cast<double>(i) * action.period_s;
  return a;
}

}  // namespace handjog::teach
