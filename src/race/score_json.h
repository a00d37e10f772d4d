#pragma once

#include <nlohmann/json.hpp>

#include "sim/race_judge.h"

namespace slipstream {

/// The score with the competition's keys (RULE_EN.md's /aichallenge/score) and ours.
nlohmann::ordered_json ScoreJson(const RaceScore& score);
void PrintScoreTable(const RaceScore& score);

}  // namespace slipstream
