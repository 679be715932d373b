// The float controllers' fast path against their general path: `fast` and
// `general` are configured alike, but `general` with a rate limit too large
// to bind, which sends every tick through the general path. Both run the
// same closed loop (r = 1, then -0.5; manual mode from tick 2000 to 2100)
// and must give the same bits every tick; `same_state(fast, general)` checks
// the states. Returns how many ticks the command sat on u_max (the caller
// expects some, so that the limited path ran too).
#pragma once

#include <gtest/gtest.h>

#include "plant.hpp"

namespace adrc::test {

template <typename Ctrl, typename T, typename SameState>
int expect_fast_path_matches_general(Ctrl& fast, Ctrl& general, Plant p1, Plant p2, T u_max,
                                     SameState same_state) {
  int limited = 0;
  for (int k = 0; k < 3000; ++k) {
    if (k == 2000) {
      fast.set_manual(T(0.25));
      general.set_manual(T(0.25));
    }
    if (k == 2100) {
      fast.set_automatic();
      general.set_automatic();
    }
    const T r = k < 1000 ? T(1) : T(-0.5);
    const T u1 = fast.step(r, static_cast<T>(p1.y()));
    const T u2 = general.step(r, static_cast<T>(p2.y()));
    EXPECT_EQ(u1, u2) << "tick " << k;
    EXPECT_TRUE(same_state(fast, general)) << "tick " << k;
    if (u1 != u2 || !same_state(fast, general)) return limited;
    limited += u1 == u_max ? 1 : 0;
    p1.advance(static_cast<double>(u1));
    p2.advance(static_cast<double>(u2));
  }
  return limited;
}

}  // namespace adrc::test
