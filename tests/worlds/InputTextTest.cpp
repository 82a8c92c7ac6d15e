// InputText: UTF-8 validity, printable echoes and edit-distance suggestions.

#include "worlds/InputText.hpp"

#include <gtest/gtest.h>

namespace slungsim {
namespace {

TEST(InputText, Utf8ValidityRejectsBadBytesOverlongsAndSurrogates) {
  EXPECT_TRUE(isValidUtf8("plain"));
  EXPECT_TRUE(isValidUtf8("Zürich \xe2\x82\xac \xf0\x9f\x9a\x81"));
  EXPECT_FALSE(isValidUtf8("\xff"));
  EXPECT_FALSE(isValidUtf8("\xc0\xaf"));      // overlong "/"
  EXPECT_FALSE(isValidUtf8("\xed\xa0\x80"));  // surrogate
  EXPECT_FALSE(isValidUtf8("\xe2\x82"));      // truncated
  EXPECT_EQ(firstInvalidUtf8("ab\xff"), 2u);
  EXPECT_EQ(printable("a\xff\n\xc3\xbc"), "a\\xff\\x0a\xc3\xbc");
}

TEST(InputText, SuggestsOnlyCloseNames) {
  const std::vector<std::string> worlds = {"hover", "forward", "abrupt-stop", "free-swing"};
  EXPECT_EQ(editDistance("hovr", "hover"), 1u);
  EXPECT_EQ(closestMatch("hovr", worlds), "hover");
  EXPECT_EQ(closestMatch("abrupt_stop", worlds), "abrupt-stop");
  EXPECT_EQ(closestMatch("xyzzy", worlds), "");
  EXPECT_EQ(didYouMean("foward", worlds), "; did you mean 'forward'?");
  EXPECT_EQ(didYouMean("zzzzzzz", worlds), "");
}

}  // namespace
}  // namespace slungsim
