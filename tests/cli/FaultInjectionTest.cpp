// Fault injection on the output paths: every command that writes runs out of space (ENOSPC) on a
// small tmpfs filled to leave 0, 1/3, 2/3 of what its outputs need, or one page less than that.
// Each time it must exit 1 with a message naming a file it was writing, leave no temporary
// (*.tmp<pid>) and nothing incomplete under a final name: a file there either equals the one a
// reference run on the normal disk wrote, or is an MP4 with all its frames or a whole PNG; a
// telemetry.csv is the reference run's rows up to a failure (its header, whole rows, no row that
// differs); a summary.json is the reference run's (apart from the wall clock) and has the whole
// telemetry of that run beside it, whose row count and last time agree with the summary.
//
// Mounting needs root (it works in this project's CI container); elsewhere the tests are skipped.

#include <fcntl.h>
#include <gtest/gtest.h>
#include <sys/mount.h>
#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <cmath>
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

/// The data rows of a telemetry CSV, each with its newline (the header is the first line).
std::vector<std::string> csvLines(const std::string& csv) {
  std::vector<std::string> lines;
  for (size_t at = 0; at < csv.size();) {
    const size_t end = csv.find('\n', at);
    if (end == std::string::npos) break;
    lines.push_back(csv.substr(at, end + 1 - at));
    at = end + 1;
  }
  return lines;
}

/// A summary.json without what differs between two runs of the same thing: the wall clock.
nlohmann::json withoutWallClock(nlohmann::json summary) {
  summary.erase("wall_time_s");
  summary.erase("real_time_factor");
  return summary;
}

/// Empty if the telemetry bytes `csv` are the reference's `ref` or a run's rows kept up to a
/// failure: the reference's header and its first rows, whole rows only, at least one.
std::string whyNotTelemetryOfTheRun(const std::string& csv, const std::string& ref) {
  if (csv == ref) return "";
  const std::vector<std::string> lines = csvLines(csv), ref_lines = csvLines(ref);
  if (!hasSuffix(csv, "\n")) return "the last row is cut short";
  if (lines.size() < 2) return "no rows";
  if (lines.size() > ref_lines.size()) return "more rows than the reference run";
  for (size_t i = 0; i < lines.size(); ++i) {
    if (lines[i] != ref_lines[i]) {
      return i == 0 ? "not the reference's header" : "row " + std::to_string(i) + " differs";
    }
  }
  return "";
}

/// Empty if `dir` holds one run's outputs: a telemetry.csv alone is rows of the reference run
/// kept up to a failure (whyNotTelemetryOfTheRun); a summary.json is the reference's (apart from
/// the wall clock), and then the telemetry beside it is whole and agrees with it: its row count
/// is ceil(ticks / P) + 1 (a row every P log ticks and the final state), its last row is at the
/// summary's simulated time. A summary and a telemetry file are renamed together under the
/// folder's lock, so one without the other of the same run is a broken set.
std::string whyNotOneRun(const fs::path& dir, const fs::path& ref_dir) {
  const fs::path csv_path = dir / "telemetry.csv", summary_path = dir / "summary.json";
  const bool has_csv = fs::exists(csv_path), has_summary = fs::exists(summary_path);
  const bool ref_has_csv = fs::exists(ref_dir / "telemetry.csv");
  if (has_csv && !ref_has_csv) return "telemetry.csv where the reference run has none";
  const std::string csv = has_csv ? readFile(csv_path) : "";
  if (has_csv) {
    const std::string why = whyNotTelemetryOfTheRun(csv, readFile(ref_dir / "telemetry.csv"));
    if (!why.empty()) return "telemetry.csv: " + why;
  }
  if (!has_summary) return "";
  const auto summary = nlohmann::json::parse(readFile(summary_path), nullptr, false);
  if (summary.is_discarded()) return "summary.json is not whole JSON";
  const auto ref = nlohmann::json::parse(readFile(ref_dir / "summary.json"), nullptr, false);
  if (withoutWallClock(summary) != withoutWallClock(ref)) {
    return "summary.json is not the reference run's: " + withoutWallClock(summary).dump();
  }
  if (!ref_has_csv) return "";
  if (!has_csv) return "summary.json without its telemetry.csv";
  const std::vector<std::string> lines = csvLines(csv);
  const long ticks = summary["ticks"].get<long>();
  const long period = std::lround(summary["rates"]["physics_hz"].get<double>() /
                                  summary["rates"]["log_hz"].get<double>());
  const long rows = static_cast<long>(lines.size()) - 1;
  if (rows != (ticks + period - 1) / period + 1) {
    return std::to_string(rows) + " telemetry rows for a summary of " + std::to_string(ticks) +
           " ticks";
  }
  if (std::stod(lines.back()) != summary["simulated_time_s"].get<double>()) {
    return "the last telemetry row is not at the summary's simulated time";
  }
  return "";
}

/// Empty if `file` is complete (see the header comment), else why not. The telemetry and the
/// summary are checked as a set by whyNotOneRun.
std::string whyIncomplete(const fs::path& file, const fs::path& reference) {
  if (!fs::exists(reference)) return "the reference run has no such file";
  const std::string bytes = readFile(file), ref = readFile(reference);
  if (bytes == ref) return "";
  const std::string ext = file.extension().string();
  if (file.filename() == "telemetry.csv" || file.filename() == "summary.json") return "";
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
      if (e.path() == mnt() / "filler") continue;
      const fs::path rel = fs::relative(e.path(), out);
      if (e.is_directory()) {
        const std::string why = whyNotOneRun(e.path(), ref_out / rel);
        EXPECT_TRUE(why.empty()) << rel << ": " << why;
        continue;
      }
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
