#pragma once
// ChildProcess lives in tests/common/child_process.h; this name stays for
// actions_play_test.cc until its rework moves it to the common one.

#include "common/child_process.h"
