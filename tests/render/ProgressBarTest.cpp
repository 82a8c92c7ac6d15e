#include "render/ProgressBar.hpp"

#include <gtest/gtest.h>

#include <cstdio>

namespace slungsim {
namespace {

TEST(ProgressBarTest, QuietWhenNotATerminal) {
  std::FILE* f = std::tmpfile();
  ASSERT_NE(f, nullptr);
  {
    ProgressBar bar("render", 10, f);
    EXPECT_FALSE(bar.enabled());
    for (int i = 0; i <= 10; ++i) bar.update(i);
  }
  EXPECT_EQ(std::ftell(f), 0L);
  std::fclose(f);
}

TEST(ProgressBarTest, ForcedOnWritesOneFinishedLine) {
  std::FILE* f = std::tmpfile();
  ASSERT_NE(f, nullptr);
  {
    ProgressBar bar("render", 4, f, true);
    for (int i = 0; i <= 4; ++i) bar.update(i);
    bar.finish();
  }
  EXPECT_GT(std::ftell(f), 0L);
  std::rewind(f);
  char buf[4096] = {0};
  const std::size_t n = std::fread(buf, 1, sizeof buf - 1, f);
  const std::string out(buf, n);
  EXPECT_NE(out.find("100%"), std::string::npos);
  EXPECT_EQ(out.back(), '\n');
  std::fclose(f);
}

TEST(ProgressBarTest, LineShowsFractionAndEta) {
  ProgressBar bar("render", 200, stderr, false);
  const std::string line = bar.line(50, 2.0);
  EXPECT_NE(line.find(" 25%"), std::string::npos) << line;
  EXPECT_NE(line.find("50/200"), std::string::npos) << line;
  EXPECT_NE(line.find("ETA 6 s"), std::string::npos) << line;
}

}  // namespace
}  // namespace slungsim
