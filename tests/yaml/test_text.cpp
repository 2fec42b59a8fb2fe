// UTF-8 validation and the escaping of bytes put into messages (pfnav/common/text.hpp).

#include <gtest/gtest.h>

#include "pfnav/common/text.hpp"

namespace pfnav {
namespace {

TEST(Text, Utf8ValidationFindsTheFirstBadByte) {
  EXPECT_EQ(invalid_utf8_at("plain ascii"), -1);
  EXPECT_EQ(invalid_utf8_at("caf\xC3\xA9 \xE2\x82\xAC \xF0\x9F\xA4\x96"), -1);  // é € 🤖
  EXPECT_EQ(invalid_utf8_at("ab\xFF"), 2);
  EXPECT_EQ(invalid_utf8_at("\xC0\xAF"), 0);          // overlong '/'
  EXPECT_EQ(invalid_utf8_at("x\xED\xA0\x80"), 1);     // a surrogate
  EXPECT_EQ(invalid_utf8_at("\xF4\x90\x80\x80"), 0);  // past U+10FFFF
  EXPECT_EQ(invalid_utf8_at("\xE2\x82"), 0);          // cut short
}

TEST(Text, PrintableEscapesControlBytesAndGarbage) {
  EXPECT_EQ(printable("T53"), "T53");
  EXPECT_EQ(printable("a\x1B[31mred\n"), "a\\x1B[31mred\\x0A");
  EXPECT_EQ(printable("\xFF\xFEok"), "\\xFF\\xFEok");
  EXPECT_EQ(printable("caf\xC3\xA9"), "caf\xC3\xA9");
  EXPECT_EQ(printable(std::string(100, 'x'), 10), std::string(10, 'x') + "...");
}

}  // namespace
}  // namespace pfnav
