// Numbers in loader messages: a value beside its bound never reads as the bound.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdlib>

#include "worlds/ScenarioLoader.hpp"
#include "worlds/YamlSection.hpp"

namespace slungsim {
namespace {

TEST(NumberText, TwoNumbersForOneMessageAreToldApart) {
  EXPECT_EQ(numberText(1.5000001), "1.5");  // six digits alone would hide the difference
  EXPECT_EQ(distinctNumberTexts(1.5000001, 1.5),
            std::make_pair(std::string("1.5000001"), std::string("1.5")));
  EXPECT_EQ(distinctNumberTexts(0.2, 0.3), std::make_pair(std::string("0.2"), std::string("0.3")));
  EXPECT_EQ(distinctNumberTexts(1.5, 1.5), std::make_pair(std::string("1.5"), std::string("1.5")));
  // the next double after 1 differs from 1 only in the 17th digit
  const auto [a, b] = distinctNumberTexts(std::nextafter(1.0, 2.0), 1.0);
  EXPECT_NE(a, b);
  EXPECT_EQ(std::strtod(a.c_str(), nullptr), std::nextafter(1.0, 2.0));
}

TEST(NumberText, ALoadDistanceJustPastTheCableLengthIsToldApartFromIt) {
  // GIVEN the slack-cable world's 1.5 m cable and a start 0.1 um beyond its length
  std::string message = "no error";
  try {
    ScenarioLoader::loadFile(ScenarioLoader::resolve("slack-cable-liftoff"),
                             {"initial.load_distance_m=1.5000001"});
  } catch (const ScenarioError& e) {
    message = e.what();
  }
  // THEN the message shows the bound and the value as different numbers
  EXPECT_NE(message.find("payload.length_m = 1.5 m, got 1.5000001 m"), std::string::npos)
      << message;
}

}  // namespace
}  // namespace slungsim
