// Fault injection on the output paths: every command that writes runs out of space (ENOSPC) on a
// small tmpfs filled to leave 0, 1/3, 2/3 of what its outputs need, or one page less than that.
// Each time it must exit 1 with a message naming a file it was writing, leave no temporary
// (*.tmp<pid>) and nothing incomplete under a final name: a file there either equals the one a
// reference run on the normal disk wrote, or is a whole-row prefix of its telemetry.csv (the run
// keeps the rows up to a failure), a valid summary.json, an MP4 with all its frames or a whole PNG.
//
// Mounting needs root (it works in this project's CI container); elsewhere the tests are skipped.

#include <fcntl.h>
#include <gtest/gtest.h>
#include <sys/mount.h>
#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <cstring>
#include <filesystem>
#include <functional>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "cli/CliTestSupport.hpp"
#include "render/VideoProbe.hpp"

namespace slungsim {
namespace {

namespace fs = std::filesystem;
using testing::CliResult;
using testing::readFile;
using testing::runCli;
using testing::shellQuoted;

constexpr std::size_t kPage = 4096;
constexpr std::size_t kTinyTmpfs = 64 * 1024;

/// The command line for a run whose outputs go under `root`/out.
using Command = std::function<std::string(const fs::path& root)>;

bool hasSuffix(const std::string& s, const std::string& tail) {
  return s.size() >= tail.size() && s.compare(s.size() - tail.size(), tail.size(), tail) == 0;
}

/// Empty if `file` is complete (see the header comment), else why not.
std::string whyIncomplete(const fs::path& file, const fs::path& reference) {
  if (!fs::exists(reference)) return "the reference run has no such file";
  const std::string bytes = readFile(file), ref = readFile(reference);
  if (bytes == ref) return "";
  const std::string ext = file.extension().string();
  if (file.filename() == "telemetry.csv") {
    const bool whole_rows = hasSuffix(bytes, "\n") && ref.compare(0, bytes.size(), bytes) == 0;
    return whole_rows ? "" : "not whole rows of the reference telemetry";
  }
  if (ext == ".json") {
    const auto json = nlohmann::json::parse(bytes, nullptr, /*allow_exceptions=*/false);
    return !json.is_discarded() && json.contains("status") ? "" : "not a whole summary.json";
  }
  if (ext == ".mp4") {
    try {
      const int frames = VideoProbe::probe(file.string()).frames_decoded;
      const int expected = VideoProbe::probe(reference.string()).frames_decoded;
      return frames == expected
                 ? ""
                 : std::to_string(frames) + " of " + std::to_string(expected) + " frames";
    } catch (const std::exception& e) {
      return std::string("does not decode: ") + e.what();
    }
  }
  if (ext == ".png") {
    const bool whole = bytes.rfind("\x89PNG\r\n\x1a\n", 0) == 0 &&
                       hasSuffix(bytes, std::string("IEND\xae\x42\x60\x82", 8));
    return whole ? "" : "a cut-short PNG";
  }
  return "differs from the reference (" + std::to_string(bytes.size()) + " vs " +
         std::to_string(ref.size()) + " bytes)";
}

/// Bytes of tmpfs pages the files under `dir` occupy.
std::size_t pagesOf(const fs::path& dir) {
  std::size_t total = 0;
  if (!fs::exists(dir)) return 0;
  for (const auto& e : fs::recursive_directory_iterator(dir)) {
    if (e.is_regular_file()) total += (e.file_size() + kPage - 1) / kPage * kPage;
  }
  return total;
}

class FaultInjectionTest : public ::testing::Test {
 protected:
  void SetUp() override {
    if (::geteuid() != 0) {
      GTEST_SKIP() << "fault injection needs root to mount a tmpfs (uid " << ::geteuid() << ")";
    }
    const auto* info = ::testing::UnitTest::GetInstance()->current_test_info();
    base_ = fs::temp_directory_path() /
            ("slungsim-enospc-" + std::to_string(::getpid()) + "-" + info->name());
    fs::remove_all(base_);
    fs::create_directories(mnt());
    fs::create_directories(base_ / "ref");
    if (::mount("tmpfs", mnt().c_str(), "tmpfs", 0, "size=64k") != 0) {
      GTEST_SKIP() << "cannot mount a tmpfs at " << mnt() << ": " << std::strerror(errno);
    }
    mounted_ = true;
  }

  void TearDown() override {
    if (mounted_) ::umount2(mnt().c_str(), MNT_DETACH);
    std::error_code ec;
    fs::remove_all(base_, ec);
  }

  fs::path mnt() const { return base_ / "mnt"; }

  /// Resizes the tmpfs to `bytes` (a multiple of the page size).
  void resize(std::size_t bytes) {
    const std::string options = "size=" + std::to_string(bytes);
    ASSERT_EQ(::mount("tmpfs", mnt().c_str(), "tmpfs", MS_REMOUNT, options.c_str()), 0)
        << std::strerror(errno);
  }

  /// Fills the tmpfs with one file until ENOSPC, then gives back `free_bytes` of it.
  void fillLeaving(std::size_t free_bytes) {
    const fs::path filler = mnt() / "filler";
    const int fd = ::open(filler.c_str(), O_WRONLY | O_CREAT | O_TRUNC | O_CLOEXEC, 0644);
    ASSERT_GE(fd, 0) << std::strerror(errno);
    const std::vector<char> block(64 * 1024, 'x');
    std::size_t total = 0;
    for (ssize_t n; (n = ::write(fd, block.data(), block.size())) > 0;) {
      total += static_cast<std::size_t>(n);
    }
    EXPECT_EQ(errno, ENOSPC);
    ASSERT_GE(total, free_bytes);
    EXPECT_EQ(::ftruncate(fd, static_cast<off_t>(total - free_bytes)), 0) << std::strerror(errno);
    ::close(fd);
  }

  /// Runs `command` once on the normal disk, then on the tmpfs for each amount of free space.
  void expectEveryFullDiskFailsCleanly(
      const Command& command,
      const std::function<std::vector<std::size_t>(const fs::path& ref_out)>& free_bytes = thirds) {
    fs::create_directories(base_ / "ref" / "out");
    const CliResult ref = runCli(command(base_ / "ref"));
    ASSERT_EQ(ref.exit_code, 0) << "reference run: " << ref.output;
    const fs::path ref_out = base_ / "ref" / "out";
    const std::size_t need = pagesOf(ref_out);
    ASSERT_GT(need, 0u);
    resize(std::max(kTinyTmpfs, need + 4 * kPage));
    for (const std::size_t free : free_bytes(ref_out)) {
      SCOPED_TRACE("free bytes " + std::to_string(free) + " of " + std::to_string(need));
      fs::remove_all(mnt() / "out");
      fs::remove(mnt() / "filler");
      fs::create_directories(mnt() / "out");
      fillLeaving(free);
      const CliResult r = runCli(command(mnt()));
      expectCleanFailure(r, ref_out);
    }
  }

  void expectCleanFailure(const CliResult& r, const fs::path& ref_out) const {
    const fs::path out = mnt() / "out";
    EXPECT_EQ(r.exit_code, 1) << r.output;
    EXPECT_NE(r.output.find(out.string() + "/"), std::string::npos)
        << "the message names no file under " << out << ":\n"
        << r.output;
    for (const auto& e : fs::recursive_directory_iterator(mnt())) {
      const std::string name = e.path().filename().string();
      EXPECT_EQ(name.find(".tmp"), std::string::npos) << "temporary left: " << e.path();
      if (!e.is_regular_file() || e.path() == mnt() / "filler") continue;
      const fs::path rel = fs::relative(e.path(), out);
      const std::string why = whyIncomplete(e.path(), ref_out / rel);
      EXPECT_TRUE(why.empty()) << rel << " under its final name: " << why;
    }
  }

  /// 0, 1/3 and 2/3 of the space the outputs need, and one page less than all of it.
  static std::vector<std::size_t> thirds(const fs::path& ref_out) {
    const std::size_t need = pagesOf(ref_out);
    std::vector<std::size_t> frees = {0, need / 3 / kPage * kPage, 2 * need / 3 / kPage * kPage,
                                      need - kPage};
    std::sort(frees.begin(), frees.end());
    frees.erase(std::unique(frees.begin(), frees.end()), frees.end());
    return frees;
  }

  fs::path base_;
  bool mounted_ = false;
};

TEST_F(FaultInjectionTest, RunOnAFullDiskExitsOneAndLeavesNothingIncomplete) {
  expectEveryFullDiskFailsCleanly([](const fs::path& root) {
    return "run hover --set duration_s=1 --out " + shellQuoted(root / "out");
  });
}

TEST_F(FaultInjectionTest, RenderVideoOnAFullDiskExitsOneAndLeavesNothingIncomplete) {
  expectEveryFullDiskFailsCleanly([](const fs::path& root) {
    return "render hover --set duration_s=1 --width 64 --height 64 --fps 25 --out " +
           shellQuoted(root / "out");
  });
}

TEST_F(FaultInjectionTest, RenderFramesOnAFullDiskExitsOneAndLeavesNothingIncomplete) {
  expectEveryFullDiskFailsCleanly([](const fs::path& root) {
    return "render hover --set duration_s=0.2 --width 64 --height 64 --fps 25 --frames "
           "--no-video --out " +
           shellQuoted(root / "out");
  });
}

TEST_F(FaultInjectionTest, PlotOnAFullDiskExitsOneAndLeavesNoFigure) {
  const fs::path input = base_ / "input";
  const CliResult run = runCli("run hover --set duration_s=2 --out " + shellQuoted(input));
  ASSERT_EQ(run.exit_code, 0) << run.output;
  expectEveryFullDiskFailsCleanly([input](const fs::path& root) {
    return "plot " + shellQuoted(input) + " -o " + shellQuoted(root / "out" / "fig.png");
  });
}

TEST_F(FaultInjectionTest, StudyDragOnAFullDiskExitsOneAndLeavesNoPartialPair) {
  expectEveryFullDiskFailsCleanly([](const fs::path& root) {
    return "study drag --cda 0 --wind 0 --gains 0 --out " + shellQuoted(root / "out");
  });
}

// One quick case of the reproduction writes its run (~1 MB), then two figures, then report.md:
// run out of space in the figures and at the very end (in the run is the `run` case above).
TEST_F(FaultInjectionTest, ReproduceOnAFullDiskExitsOneAndLeavesNothingIncomplete) {
  expectEveryFullDiskFailsCleanly(
      [](const fs::path& root) {
        return "reproduce --quick --case hover-sm --out " + shellQuoted(root / "out");
      },
      [](const fs::path& ref_out) {
        const std::size_t runs = pagesOf(ref_out / "runs");
        const std::size_t figures = pagesOf(ref_out / "figures");
        return std::vector<std::size_t>{runs + figures / 2 / kPage * kPage,
                                        pagesOf(ref_out) - kPage};
      });
}

}  // namespace
}  // namespace slungsim
