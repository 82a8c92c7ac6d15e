#include "engine/TelemetryCsvWriter.hpp"

#include <gtest/gtest.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <sstream>

#include "engine/Telemetry.hpp"

namespace slungsim {
namespace {

namespace fs = std::filesystem;

fs::path scratch(const std::string& tag) {
  const fs::path p =
      fs::temp_directory_path() / ("slungsim-" + tag + "-" + std::to_string(::getpid()));
  fs::remove_all(p);
  fs::create_directories(p);
  return p;
}

std::string slurp(const fs::path& p) {
  std::ifstream in(p, std::ios::binary);
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

SimSample sampleAt(int k) {
  SimSample s;
  s.tick = k;
  s.t_s = 0.01 * k;
  s.vehicles.front().alpha_rad = 0.1 * std::sin(0.3 * k);
  s.body.vehicles.front().p_W = {0.5 * k, -0.25 * k, 5.0};
  return s;
}

TEST(TelemetryCsvWriter, StreamsTheSameBytesAsTheInMemoryTelemetry) {
  // GIVEN enough rows to pass through the write buffer several times
  const fs::path dir = scratch("csvwriter");
  Telemetry memory;
  {
    TelemetryCsvWriter writer((dir / "telemetry.csv").string());
    for (int k = 0; k < 3000; ++k) {
      writer.write(sampleAt(k));
      memory.record(sampleAt(k));
    }
    // WHILE it runs only the temporary exists, and it already holds flushed rows
    EXPECT_FALSE(fs::exists(dir / "telemetry.csv"));
    EXPECT_GT(fs::file_size(writer.temporaryPath()), 0u);
    writer.commit();
    EXPECT_EQ(writer.rows(), 3000);
  }
  // THEN the final file equals the in-memory CSV byte for byte, and no temporary is left
  EXPECT_EQ(slurp(dir / "telemetry.csv"), memory.csv());
  EXPECT_EQ(std::distance(fs::directory_iterator(dir), fs::directory_iterator()), 1);
  fs::remove_all(dir);
}

TEST(TelemetryCsvWriter, AWriterDestroyedBeforeItsCommitLeavesNothing) {
  const fs::path dir = scratch("csvabandon");
  {
    TelemetryCsvWriter writer((dir / "telemetry.csv").string());
    for (int k = 0; k < 2000; ++k) writer.write(sampleAt(k));
  }
  EXPECT_TRUE(fs::is_empty(dir));
  fs::remove_all(dir);
}

TEST(TelemetryCsvWriter, AFullDiskThrowsNamingTheFileAndRemovesTheTemporary) {
  // /dev/full accepts the open and fails every write with ENOSPC
  if (!fs::exists("/dev/full")) GTEST_SKIP() << "no /dev/full";
  const fs::path dir = scratch("csvfull");
  const std::string target = (dir / "telemetry.csv").string();
  fs::create_symlink("/dev/full", target + ".tmp" + std::to_string(::getpid()));
  try {
    TelemetryCsvWriter writer(target);
    for (int k = 0; k < 5000; ++k) writer.write(sampleAt(k));
    writer.commit();
    FAIL() << "expected ENOSPC";
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find("telemetry.csv"), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("No space left"), std::string::npos) << e.what();
  }
  EXPECT_FALSE(fs::exists(target));
  EXPECT_TRUE(fs::is_empty(dir));
  fs::remove_all(dir);
}

}  // namespace
}  // namespace slungsim
