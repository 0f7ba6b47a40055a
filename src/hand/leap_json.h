#pragma once
// HandFrame <-> Leap Motion v6 JSON frame objects (facts/leap-websocket.md):
// millimetres, mm/s, microseconds on the wire; SI in a HandFrame. These allocate:
// recording and serving, not the control cycle.

#include <array>
#include <ostream>
#include <string>

#include "core/hand_frame.h"
#include "hand/trace.h"

namespace handjog::hand {

// One Leap v6 frame object on one line (no trailing newline): id, timestamp (us),
// currentFrameRate, hands[], pointables[]. Numbers are written so that reading them
// back gives the same doubles. Only present hands are written, each with its five
// pointables (id = hand id * 10 + type, length and width from hand_geometry.h); the
// timestamp is rounded to the nearest microsecond.
std::string FrameToLeapJson(const HandFrame& frame, double frame_rate_hz);

// Same, with each hand's timeVisible (s since it became visible), indexed by HandSide.
// The two-argument form writes 0.0: a single frame has no history.
std::string FrameToLeapJson(const HandFrame& frame, double frame_rate_hz,
                            const std::array<double, 2>& time_visible_s);

// Writes every frame of `trace` as one Leap v6 frame object per line ('\n' after
// each), as the WebSocket service would send them: currentFrameRate = the trace's
// rate, timeVisible = seconds since the hand's current visible spell began. The
// trace's wire_only messages are written in their places.
void WriteTraceJsonl(const Trace& trace, std::ostream& out);

}  // namespace handjog::hand
