#include "io/race_report.h"

#include <stdexcept>

#include "io/report_assets.h"

namespace slipstream {
namespace {

void Replace(std::string& page, const std::string& placeholder, const std::string& content) {
  const std::size_t at = page.find(placeholder);
  if (at == std::string::npos) {
    throw std::invalid_argument("report template has no " + placeholder);
  }
  page.replace(at, placeholder.size(), content);
}

// Inside a <script> element only "</script" (any case) ends it early; "<\/" is the same string to
// JavaScript and to JSON.
std::string EscapeForScript(const std::string& text) {
  std::string out;
  out.reserve(text.size());
  for (std::size_t i = 0; i < text.size(); ++i) {
    if (text[i] == '<' && i + 1 < text.size() && text[i + 1] == '/') {
      out += "<\\/";
      ++i;
    } else {
      out += text[i];
    }
  }
  return out;
}

}  // namespace

std::string RenderRaceReport(const nlohmann::json& data) {
  const ReportAssets assets = LoadReportAssets();
  std::string page = assets.html;
  // The data last: it is the only part that could contain a placeholder's text.
  Replace(page, "/*SLIPSTREAM_UPLOT_CSS*/", assets.uplot_css);
  Replace(page, "/*SLIPSTREAM_REPORT_CSS*/", assets.css);
  Replace(page, "/*SLIPSTREAM_UPLOT_JS*/", EscapeForScript(assets.uplot_js));
  Replace(page, "/*SLIPSTREAM_REPORT_JS*/", EscapeForScript(assets.js));
  Replace(page, "/*SLIPSTREAM_DATA*/",
          EscapeForScript(data.dump(-1, ' ', false, nlohmann::json::error_handler_t::replace)));
  return page;
}

}  // namespace slipstream
