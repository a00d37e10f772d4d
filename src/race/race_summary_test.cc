#include "race/race_summary.h"

#include <gtest/gtest.h>

#include <string>

#include "common/input_error.h"

namespace slipstream {
namespace {

RaceSummary WithTwoContacts() {
  RaceSummary s;
  s.score.contacts = 2;
  s.contact_events = {{31.71, "npc5", 563.7, 477.9}, {96.5, "npc2", -355.4, -1.2}};
  return s;
}

// The sweep reads back what `race --json` wrote: the contacts' times, cars and places too.
TEST(RaceSummaryTest, ContactEventsRoundTripThroughJson) {
  const RaceSummary read =
      RaceSummaryFromJson(nlohmann::json::parse(ToJson(WithTwoContacts()).dump()));
  ASSERT_EQ(read.contact_events.size(), 2u);
  EXPECT_EQ(read.contact_events[1].car, "npc2");
  EXPECT_DOUBLE_EQ(read.contact_events[0].time, 31.71);
  EXPECT_DOUBLE_EQ(read.contact_events[0].x, 563.7);
  EXPECT_DOUBLE_EQ(read.contact_events[1].y, -1.2);
  EXPECT_EQ(read.score.contacts, 2);
}

std::string ErrorOf(const nlohmann::json& j) {
  try {
    RaceSummaryFromJson(j);
  } catch (const InputError& e) {
    return e.what();
  }
  return "";
}

// A summary written before the key reads without it; a malformed entry names itself.
TEST(RaceSummaryTest, ContactEventsAreOptionalAndReadStrictly) {
  nlohmann::json j = nlohmann::json::parse(ToJson(WithTwoContacts()).dump());
  j.erase("contactEvents");
  EXPECT_EQ(ErrorOf(j), "");
  EXPECT_TRUE(RaceSummaryFromJson(j).contact_events.empty());
  j["contactEvents"] =
      nlohmann::json::array({{{"time", "late"}, {"car", "npc1"}, {"x", 0}, {"y", 0}}});
  EXPECT_EQ(ErrorOf(j), "race summary: contactEvents[0].time has the wrong type");
  j["contactEvents"] = {{"time", 1.0}};
  EXPECT_EQ(ErrorOf(j), "race summary: contactEvents has the wrong type");
}

}  // namespace
}  // namespace slipstream
