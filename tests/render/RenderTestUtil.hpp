#pragma once
// Shared helpers for the render tests: a plausible sample and a temporary directory.

#include <gtest/gtest.h>
#include <sys/resource.h>

#include <Eigen/Geometry>
#include <cmath>
#include <csignal>
#include <filesystem>
#include <string>
#include <vector>

#include "engine/SimSample.hpp"
#include "render/EglContext.hpp"
#include "render/SceneInfo.hpp"

namespace slungsim::test {

/// Empty when a surfaceless EGL context can be made on this machine, else why not (EglContext's
/// message). Surfaceless EGL is not everywhere (no GLVND vendor, no Mesa EGL); tests of the EGL
/// back end skip with this reason there, and `auto` is then OSMesa (RenderContext.hpp).
inline const std::string& eglUnavailableReason() {
  static const std::string reason = [] {
    try {
      const EglContext probe(8, 8);
      return std::string();
    } catch (const std::exception& e) {
      return std::string(e.what());
    }
  }();
  return reason;
}

inline SimSample makeSample(double t_s, const Eigen::Vector3d& p_W, double alpha_rad,
                            double rod_length_m = 0.2) {
  SimSample s;
  s.t_s = t_s;
  s.body.vehicles.front().p_W = p_W;
  s.body.vehicles.front().v_W = Eigen::Vector3d(0.8, 0.0, 0.0);
  s.vehicles.front().q_WB = Eigen::Quaterniond(Eigen::AngleAxisd(0.1, Eigen::Vector3d::UnitY()));
  s.body.vehicles.front().R_WB = s.vehicles.front().q_WB.toRotationMatrix();
  s.body.vehicles.front().p_attachment_W = p_W;
  s.body.links[0].dir_W = Eigen::Vector3d(std::sin(alpha_rad), 0.0, -std::cos(alpha_rad));
  s.body.p_mass_W = p_W + rod_length_m * s.body.links[0].dir_W;
  s.body.links[0].p_mid_W = p_W + 0.5 * rod_length_m * s.body.links[0].dir_W;
  s.body.links[0].length_m = rod_length_m;
  s.vehicles.front().alpha_rad = alpha_rad;
  s.vehicles.front().rotor_speed_rad_s = {900.0, 900.0, -900.0, -900.0};
  s.aero.vehicles.front().wind_W = Eigen::Vector3d(-3.0, 1.0, 0.0);
  s.vehicles.front().reference.p_W = Eigen::Vector3d(0.0, 0.0, 2.0);
  return s;
}

/// A short flight: moving along -x at 1 m/s, swinging (velocity consistent with positions).
inline SimSample flightSample(int k, double fps) {
  const double t = k / fps;
  SimSample s = makeSample(t, Eigen::Vector3d(3.0 - t, 0.0, 2.0 + 0.1 * std::sin(t)),
                           0.3 * std::sin(4.0 * t));
  s.body.vehicles.front().v_W =
      Eigen::Vector3d(-1.0, 0.0, 0.1 * std::cos(t));  // d/dt of the position
  return s;
}

inline SceneInfo makeScene() {
  SceneInfo info;
  info.scenario_name = "test-scenario";
  info.controller_name = "smc";
  info.rod_length_m = 0.2;
  info.arm_length_m = 0.16;
  info.mass_radius_m = 0.03;
  for (int i = 0; i <= 100; ++i) info.reference_path_W.emplace_back(3.0 - 0.05 * i, 0.0, 2.0);
  return info;
}

/// A fresh directory under the system temp dir, removed at scope exit.
struct TempDir {
  std::filesystem::path path;
  explicit TempDir(const std::string& name) {
    path = std::filesystem::temp_directory_path() /
           ("slungsim_render_" + name + "_" +
            std::to_string(::testing::UnitTest::GetInstance()->random_seed()) + "_" +
            std::to_string(reinterpret_cast<std::uintptr_t>(this)));
    std::filesystem::remove_all(path);
    std::filesystem::create_directories(path);
  }
  ~TempDir() {
    std::error_code ec;
    std::filesystem::remove_all(path, ec);
  }
};

/// Files in `dir` (recursively) whose name holds ".tmp": temporaries left behind.
inline std::vector<std::string> temporariesIn(const std::filesystem::path& dir) {
  std::vector<std::string> found;
  for (const auto& e : std::filesystem::recursive_directory_iterator(dir)) {
    if (e.path().filename().string().find(".tmp") != std::string::npos) {
      found.push_back(e.path().string());
    }
  }
  return found;
}

/// While alive, writes beyond `bytes` into any regular file fail with EFBIG (RLIMIT_FSIZE, with
/// SIGXFSZ ignored): a full disk, without root or a special file system.
class FileSizeLimit {
 public:
  explicit FileSizeLimit(rlim_t bytes) {
    getrlimit(RLIMIT_FSIZE, &saved_);
    old_handler_ = std::signal(SIGXFSZ, SIG_IGN);
    rlimit limit = saved_;
    limit.rlim_cur = bytes;
    setrlimit(RLIMIT_FSIZE, &limit);
  }
  ~FileSizeLimit() {
    setrlimit(RLIMIT_FSIZE, &saved_);
    std::signal(SIGXFSZ, old_handler_);
  }
  FileSizeLimit(const FileSizeLimit&) = delete;
  FileSizeLimit& operator=(const FileSizeLimit&) = delete;

 private:
  rlimit saved_{};
  void (*old_handler_)(int) = nullptr;
};

}  // namespace slungsim::test
