// The core module is header-only value types; this unit keeps it a real library
// target and checks the headers compile on their own.
#include "core/errors.h"
#include "core/gestures.h"
#include "core/hand_frame.h"
#include "core/motion.h"
#include "core/status.h"
#include "core/types.h"
