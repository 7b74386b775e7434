// Tests of client/text_escape: what reaches a terminal or a text log from user strings.
#include "server/api/text_escape.h"

#include <gtest/gtest.h>

#include <string>

namespace luxbound::api {
namespace {

TEST(EscapeControlCharacters, KeepsOrdinaryText) {
  EXPECT_EQ(escape_control_characters("office 3.2 / caf\xc3\xa9 \\ \xe2\x82\xac"),
            "office 3.2 / caf\xc3\xa9 \\ \xe2\x82\xac");
  EXPECT_EQ(escape_control_characters(""), "");
}

TEST(EscapeControlCharacters, NewlinesCannotForgeALine) {
  EXPECT_EQ(escape_control_characters("a\nb\r\nc\td"), "a\\nb\\r\\nc\\td");
}

TEST(EscapeControlCharacters, TerminalEscapesAreShownNotObeyed) {
  EXPECT_EQ(escape_control_characters("\x1b[2J\x1b]0;x\x07"), "\\x1b[2J\\x1b]0;x\\x07");
  EXPECT_EQ(escape_control_characters(std::string("a\0b", 3)), "a\\x00b");
  EXPECT_EQ(escape_control_characters("\x7f"), "\\x7f");
  EXPECT_EQ(escape_control_characters("\xc2\x9b"
                                      "2J"),
            "\\u009b2J");                                        // C1 CSI
  EXPECT_EQ(escape_control_characters("\xc2\xa0"), "\xc2\xa0");  // U+00A0 is not C1
}

TEST(EscapeControlCharacters, InvalidUtf8BytesAreEscaped) {
  EXPECT_EQ(escape_control_characters("caf\xe9"), "caf\\xe9");
  EXPECT_EQ(escape_control_characters("\x9b"), "\\x9b");
  EXPECT_EQ(escape_control_characters("\xe2\x82"), "\\xe2\\x82");           // truncated sequence
  EXPECT_EQ(escape_control_characters("\xed\xa0\x80"), "\\xed\\xa0\\x80");  // a surrogate
}

TEST(Utf8SequenceLength, ValidAndInvalidSequences) {
  EXPECT_EQ(utf8_sequence_length("a", 0), 1u);
  EXPECT_EQ(utf8_sequence_length("\xc3\xa9", 0), 2u);
  EXPECT_EQ(utf8_sequence_length("\xf0\x9f\x98\x80", 0), 4u);
  EXPECT_EQ(utf8_sequence_length("\xc0\x80", 0), 0u);  // overlong
}

}  // namespace
}  // namespace luxbound::api
