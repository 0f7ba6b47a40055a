#pragma once
// Always-on invariants (STYLE.md "Two error regimes"): a broken invariant inside the
// control cycle is a bug, not bad input, so it stops the program at once with a
// message naming the file, the line and what broke. Never used for bad input.

#include <cstdio>
#include <cstdlib>

// Aborts with "FILE:LINE: invariant failed: MESSAGE" when `cond` is false.
#define HANDJOG_CHECK(cond, message)                                                   \
  do {                                                                                 \
    if (!(cond)) {                                                                     \
      std::fprintf(stderr, "%s:%d: invariant failed: %s\n", __FILE__, __LINE__, message); \
      std::abort();                                                                    \
    }                                                                                  \
  } while (0)
