#include "common/quoted.h"

#include <gtest/gtest.h>

#include <string>

namespace slipstream {
namespace {

TEST(QuotedInput, KeepsPrintableText) {
  EXPECT_EQ(QuotedInput("x_m"), "'x_m'");
  EXPECT_EQ(QuotedInput(""), "''");
}

TEST(QuotedInput, EscapesEveryByteThatIsNotPrintableAscii) {
  EXPECT_EQ(PrintableInput("a\nb"), "a\\x0ab");
  EXPECT_EQ(PrintableInput("\t\r"), "\\x09\\x0d");
  EXPECT_EQ(PrintableInput("\xc3\xa9"), "\\xc3\\xa9");  // UTF-8 é: bytes, not a guess
  EXPECT_EQ(PrintableInput(std::string("a\0b", 3)), "a\\x00b");
  EXPECT_EQ(PrintableInput("a\\b"), "a\\x5cb");  // so that \xNN in the output is unambiguous
}

TEST(QuotedInput, CutsLongTextSoTheMessageStaysShort) {
  const std::string long_cell(5000, 'k');
  EXPECT_EQ(QuotedInput(long_cell, 5), "'kkkkk...'");
  EXPECT_EQ(QuotedInput(long_cell).size(), 40u + 5u);
  EXPECT_EQ(QuotedInput("12345", 5), "'12345'");  // exactly max_chars: nothing cut
}

TEST(QuotedInput, ControlCharactersAreFoundUtf8IsNot) {
  EXPECT_TRUE(HasNoControlCharacter("npc1.csv"));
  EXPECT_TRUE(HasNoControlCharacter("caf\xc3\xa9.csv"));
  EXPECT_FALSE(HasNoControlCharacter("npc1.csv\r"));
  EXPECT_FALSE(HasNoControlCharacter("a\tb"));
  EXPECT_FALSE(HasNoControlCharacter("\x7f"));
}

}  // namespace
}  // namespace slipstream
