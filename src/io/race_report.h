#pragma once

#include <nlohmann/json.hpp>
#include <string>

namespace slipstream {

/// The race report as one self-contained HTML page: web/report.html with its script, style and
/// uPlot inlined and `data` embedded as JSON (the layout web/report.js reads; cli/race_recorder.cc
/// writes it). Throws std::invalid_argument when a placeholder is missing from the template.
std::string RenderRaceReport(const nlohmann::json& data);

}  // namespace slipstream
