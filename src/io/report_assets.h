#pragma once

#include <string>

namespace slipstream {

/// The browser report's files as compiled into the binary by web/CMakeLists.txt: the page template
/// (web/report.html, with /*SLIPSTREAM_...*/ placeholders), its script and style, and uPlot's.
struct ReportAssets {
  std::string html, js, css, uplot_js, uplot_css;
};

ReportAssets LoadReportAssets();

}  // namespace slipstream
