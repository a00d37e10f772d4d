#include "io/race_report.h"

#include <gtest/gtest.h>

namespace slipstream {
namespace {

TEST(RaceReport, InlinesEveryAssetAndTheData) {
  const nlohmann::json data = {{"meta", {{"scenario", "test"}}}, {"value", 42}};
  const std::string page = RenderRaceReport(data);
  EXPECT_EQ(page.find("/*SLIPSTREAM_"), std::string::npos);  // no placeholder left
  EXPECT_NE(page.find("uPlot"), std::string::npos);
  EXPECT_NE(page.find("window.slipstreamReport"), std::string::npos);
  EXPECT_NE(page.find(R"({"meta":{"scenario":"test"},"value":42})"), std::string::npos);
  EXPECT_EQ(page.find("src=\"http"), std::string::npos);  // nothing fetched: it opens offline
}

TEST(RaceReport, DataCannotCloseItsScriptElement) {
  const nlohmann::json data = {{"meta", {{"scenario", "</script><script>alert(1)</script>"}}}};
  const std::string page = RenderRaceReport(data);
  EXPECT_EQ(page.find("</script><script>alert"), std::string::npos);
  EXPECT_NE(page.find(R"(<\/script><script>alert(1)<\/script>)"), std::string::npos);
}

}  // namespace
}  // namespace slipstream
