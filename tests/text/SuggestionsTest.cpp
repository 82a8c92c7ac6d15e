// Suggestions: the one "did you mean" every command uses (worlds, keys, cases, columns, panels).

#include "text/Suggestions.hpp"

#include <gtest/gtest.h>

namespace slungsim {
namespace {

TEST(Suggestions, EditDistanceIsLevenshtein) {
  EXPECT_EQ(editDistance("kitten", "sitting"), 3u);
  EXPECT_EQ(editDistance("", "abc"), 3u);
  EXPECT_EQ(editDistance("swing", "swing"), 0u);
  EXPECT_EQ(editDistance("swnig", "swing"), 2u) << "a transposition is two edits";
}

TEST(Suggestions, AKeyWithoutItsSectionFindsTheFullKey) {
  const std::vector<std::string> keys = {"payload.rod_length_m", "payload.mass_kg", "duration_s"};
  EXPECT_EQ(closestMatch("rod_length_m", keys), "payload.rod_length_m");
  EXPECT_EQ(closestMatch("length_m", keys), "") << "only a whole dotted section counts";
}

TEST(Suggestions, ALikelyTypoIsAtMostAThirdOfTheWord) {
  const std::vector<std::string> panels = {"position", "velocity", "swing", "wind", "alpha"};
  EXPECT_EQ(closestMatch("swnig", panels), "swing");
  EXPECT_EQ(closestMatch("wnd", panels), "wind");
  EXPECT_EQ(closestMatch("positoin", panels), "position");
  EXPECT_EQ(closestMatch("thrust", panels), "");
  EXPECT_EQ(didYouMean("alpah", panels), "; did you mean 'alpha'?");
  EXPECT_EQ(didYouMean("zzzzzz", panels), "");
  EXPECT_EQ(closestMatch("anything", {}), "");
}

TEST(Suggestions, JoinNamesSeparatesWithCommas) {
  EXPECT_EQ(joinNames({"a", "b", "c"}), "a, b, c");
  EXPECT_EQ(joinNames({}), "");
}

}  // namespace
}  // namespace slungsim
