#pragma once
// HandFrame <-> Leap Motion v6 JSON frame objects (facts/leap-websocket.md):
// millimetres, mm/s, microseconds on the wire; SI in a HandFrame.

#include <string>

#include "core/hand_frame.h"

namespace handjog::hand {

// One Leap v6 frame object on one line (no trailing newline): id, timestamp (us),
// currentFrameRate, hands[], pointables[]. Numbers are written so that reading them
// back gives the same doubles.
std::string FrameToLeapJson(const HandFrame& frame, double frame_rate_hz);

}  // namespace handjog::hand
