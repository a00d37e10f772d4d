#pragma once

#include <cmath>

#include "fuzz_invariants.h"
#include "sim/npc.h"

namespace slipstream::fuzz {

/// A parsed NPC path: at least 2 finite points, finite non-negative speeds, s from 0 strictly
/// increasing, one yaw per segment.
inline void RequireGoodNpcPath(const NpcPath& path) {
  const std::size_t n = path.points.size();
  Require(n >= 2, "an NPC path has fewer than 2 points");
  Require(path.speeds.size() == n && path.s.size() == n && path.yaw.size() == n - 1,
          "an NPC path's vectors differ in length");
  Require(path.s[0] == 0.0, "an NPC path's s does not start at 0");
  for (std::size_t i = 0; i < n; ++i) {
    Require(std::isfinite(path.points[i].x) && std::isfinite(path.points[i].y),
            "an NPC path has a non-finite point");
    Require(std::isfinite(path.speeds[i]) && path.speeds[i] >= 0.0,
            "an NPC path has a speed that is not finite and >= 0");
    Require(i + 1 == n || std::isfinite(path.yaw[i]), "an NPC path has a non-finite yaw");
    Require(std::isfinite(path.s[i]) && (i == 0 || path.s[i] > path.s[i - 1]),
            "an NPC path's s is not finite and strictly increasing");
  }
}

}  // namespace slipstream::fuzz
