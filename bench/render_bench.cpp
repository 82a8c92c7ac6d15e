// Render throughput at 1280x720 on llvmpipe (set LP_NUM_THREADS to pin the rasteriser threads).
// The *_EGL / *_OSMesa pairs run the same case on each GL back end (surfaceless EGL rendering
// into an FBO + glReadPixels, OSMesa into client memory), side by side in one run; the other
// cases use the default back end (auto = EGL here).
// Each iteration renders kFrames frames of a synthetic flight through FlightRecorder (including
// the HUD and the readback) and, for the encode cases, finishes the MP4; items/s = frames/s.
// The machine is shared: besides wall-clock fps, `cpu_ms` is the process CPU time per frame over
// all threads (rasteriser, worker, encoder), which other load disturbs much less; on 2 cores,
// 2000 / cpu_ms is the fps the work would reach with both cores to itself.
//
// The three figures, side by side in one run against ffmpeg's own encode of a synthetic
// 720p source (the baseline):
//   Render_FXAA                 render only (FXAA, HUD, readback), no PNG, no video
//   EncodeOnly_FXAA_<preset>    the same flight's frames, rendered beforehand and held in memory,
//                               through VideoEncoder alone (RGBA -> yuv420p, libx264, MP4)
//   RenderEncode_FXAA_<preset>  together, through FlightRecorder
//   FfmpegCli_testsrc2_<preset> `ffmpeg -f lavfi -i testsrc2=size=1280x720:rate=100 -frames:v N
//                               -c:v libx264 -preset P -crf 20 -threads 1 -f null -` (the Debian
//                               ffmpeg CLI, package `ffmpeg`), timed as a child process (wall
//                               clock and its CPU time); skipped if /usr/bin/ffmpeg is missing
// and a table of the ratios against the baseline is printed at the end.

#include <benchmark/benchmark.h>

#include <spawn.h>
#include <sys/resource.h>
#include <sys/wait.h>
#include <unistd.h>

#include <Eigen/Geometry>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <functional>
#include <map>
#include <string>
#include <vector>

#include "render/FlightRecorder.hpp"
#include "render/PngReader.hpp"
#include "render/VideoEncoder.hpp"
#include "render/Yuv420Converter.hpp"

extern "C" {
#include <libswscale/swscale.h>
}

extern char** environ;

namespace {

using namespace slungsim;
constexpr int kFrames = 120;

SimSample sampleAt(int k) {
  const double t = k / 30.0;
  SimSample s;
  s.t_s = t;
  s.body.vehicles.front().p_W =
      Eigen::Vector3d(3.0 - t, 0.2 * std::sin(t), 2.0 + 0.1 * std::sin(2 * t));
  s.body.vehicles.front().v_W = Eigen::Vector3d(-1.0, 0.0, 0.0);
  s.vehicles.front().q_WB =
      Eigen::Quaterniond(Eigen::AngleAxisd(0.1 * std::sin(t), Eigen::Vector3d::UnitY()));
  const double a = 0.3 * std::sin(4.0 * t);
  s.body.vehicles.front().p_attachment_W = s.body.vehicles.front().p_W;
  s.body.links[0].dir_W = Eigen::Vector3d(std::sin(a), 0.0, -std::cos(a));
  s.body.p_mass_W = s.body.vehicles.front().p_attachment_W + 0.2 * s.body.links[0].dir_W;
  s.vehicles.front().alpha_rad = a;
  s.vehicles.front().rotor_speed_rad_s = {950.0, 950.0, -940.0, -960.0};
  s.aero.vehicles.front().wind_W = Eigen::Vector3d(-2.0 - std::sin(t), 0.5, 0.0);
  return s;
}

SceneInfo scene() {
  SceneInfo info;
  info.scenario_name = "bench";
  info.controller_name = "smc";
  for (int i = 0; i <= 400; ++i) info.reference_path_W.emplace_back(3.0 - 0.02 * i, 0.0, 2.0);
  return info;
}

double processCpu_s() {
  rusage u{};
  getrusage(RUSAGE_SELF, &u);
  return u.ru_utime.tv_sec + u.ru_stime.tv_sec + 1e-6 * (u.ru_utime.tv_usec + u.ru_stime.tv_usec);
}

/// Per case: frames, wall seconds and CPU seconds over all its iterations (for the ratio table).
struct Totals {
  double frames = 0.0, wall_s = 0.0, cpu_s = 0.0;
};
std::map<std::string, Totals>& totals() {
  static std::map<std::string, Totals> t;
  return t;
}

void report(benchmark::State& state, const std::string& name, double frames, double wall_s,
            double cpu_s) {
  Totals& t = totals()[name];
  t.frames += frames;
  t.wall_s += wall_s;
  t.cpu_s += cpu_s;
  state.SetItemsProcessed(static_cast<std::int64_t>(frames));
  state.counters["fps"] = benchmark::Counter(frames, benchmark::Counter::kIsRate);
  state.counters["cpu_ms"] = 1e3 * cpu_s / frames;
}

double wallNow_s() {
  return std::chrono::duration<double>(std::chrono::steady_clock::now().time_since_epoch()).count();
}

void run(benchmark::State& state, const char* name, RenderConfig cfg) {
  cfg.width_px = 1280;
  cfg.height_px = 720;
  long triangles = 0;
  double cpu_s = 0.0, wall_s = 0.0;
  for (auto _ : state) {
    state.PauseTiming();
    auto rec = std::make_unique<FlightRecorder>(cfg, scene());
    const double cpu0 = processCpu_s(), wall0 = wallNow_s();
    state.ResumeTiming();
    for (int k = 0; k < kFrames; ++k) rec->addSample(sampleAt(k));
    rec->finish();
    cpu_s += processCpu_s() - cpu0;
    wall_s += wallNow_s() - wall0;
    triangles = rec->lastTriangleCount();
    state.PauseTiming();
    rec.reset();
    state.ResumeTiming();
  }
  report(state, name, static_cast<double>(state.iterations() * kFrames), wall_s, cpu_s);
  state.counters["triangles"] = static_cast<double>(triangles);
  if (!cfg.video_path.empty()) std::filesystem::remove(cfg.video_path);
}

/// The bench flight's kFrames FXAA frames (with the HUD), rendered once and kept in memory: what
/// the encoder alone is timed on. Rendered through FlightRecorder as PNGs and read back, so they
/// are exactly the frames the together case encodes.
const std::vector<Image>& renderedFrames() {
  static const std::vector<Image> frames = [] {
    const auto dir = std::filesystem::temp_directory_path() /
                     ("slungsim_render_bench_frames." + std::to_string(::getpid()));
    RenderConfig cfg;
    cfg.width_px = 1280;
    cfg.height_px = 720;
    cfg.frames_dir = dir.string();
    {
      FlightRecorder rec(cfg, scene());
      for (int k = 0; k < kFrames; ++k) rec.addSample(sampleAt(k));
      rec.finish();
    }
    std::vector<Image> out;
    for (int k = 0; k < kFrames; ++k) {
      char name[32];
      std::snprintf(name, sizeof name, "frame_%06d.png", k);
      out.push_back(readPng((dir / name).string()));
    }
    // SLUNGSIM_BENCH_KEEP_FRAMES=DIR keeps the PNGs there (to compare frames across builds).
    if (const char* keep = std::getenv("SLUNGSIM_BENCH_KEEP_FRAMES")) {
      std::filesystem::remove_all(keep);
      std::filesystem::rename(dir, keep);
    }
    std::filesystem::remove_all(dir);
    return out;
  }();
  return frames;
}

void encodeOnly(benchmark::State& state, const char* name, const char* preset) {
  const std::vector<Image>& frames = renderedFrames();
  const std::string path = (std::filesystem::temp_directory_path() /
                            ("slungsim_encode_bench." + std::to_string(::getpid()) + ".mp4"))
                               .string();
  VideoEncoder::Options o;  // what FlightRecorder passes for this preset
  const RenderConfig defaults;
  o.preset = preset;
  o.crf = defaults.video_crf;
  o.threads = defaults.video_threads;
  double cpu_s = 0.0, wall_s = 0.0;
  for (auto _ : state) {
    const double cpu0 = processCpu_s(), wall0 = wallNow_s();
    VideoEncoder enc(path, 1280, 720, 30.0, o);
    for (const Image& f : frames) enc.encode(f.rgba.data());
    enc.finish();
    cpu_s += processCpu_s() - cpu0;
    wall_s += wallNow_s() - wall0;
  }
  report(state, name, static_cast<double>(state.iterations() * kFrames), wall_s, cpu_s);
  std::filesystem::remove(path);
}

/// The RGBA -> yuv420p conversion alone over the rendered frames: Yuv420Converter (what
/// VideoEncoder uses), or libswscale with SWS_BILINEAR alone (the pair-averaging chroma input it
/// used before; `sws_flags` != 0).
void convert(benchmark::State& state, const char* name, int sws_flags) {
  const std::vector<Image>& frames = renderedFrames();
  const int w = 1280, h = 720;
  std::vector<std::uint8_t> y(w * h), u(w * h / 4), v(w * h / 4);
  std::uint8_t* const dst[3] = {y.data(), u.data(), v.data()};
  const int dst_stride[3] = {w, w / 2, w / 2};
  const Yuv420Converter converter(w, h);
  SwsContext* sws = sws_flags ? sws_getContext(w, h, AV_PIX_FMT_RGBA, w, h, AV_PIX_FMT_YUV420P,
                                               sws_flags, nullptr, nullptr, nullptr)
                              : nullptr;
  double cpu_s = 0.0, wall_s = 0.0;
  for (auto _ : state) {
    const double cpu0 = processCpu_s(), wall0 = wallNow_s();
    for (const Image& f : frames) {
      if (sws) {
        const std::uint8_t* src[1] = {f.rgba.data()};
        const int src_stride[1] = {4 * w};
        sws_scale(sws, src, src_stride, 0, h, dst, dst_stride);
      } else {
        converter.convert(f.rgba.data(), dst, dst_stride);
      }
      benchmark::DoNotOptimize(y.data());
    }
    cpu_s += processCpu_s() - cpu0;
    wall_s += wallNow_s() - wall0;
  }
  if (sws) sws_freeContext(sws);
  report(state, name, static_cast<double>(state.iterations() * kFrames), wall_s, cpu_s);
}

/// ffmpeg's own encode of its synthetic 720p source, as a child process: wall clock and the
/// child's CPU time (getrusage of the waited-for child). kCliFrames frames so that the process
/// start (~0.1 s) is a small part of it.
constexpr int kCliFrames = 600;
void ffmpegCli(benchmark::State& state, const char* name, const char* preset) {
  const char* exe = "/usr/bin/ffmpeg";
  if (::access(exe, X_OK) != 0) {
    state.SkipWithError("no /usr/bin/ffmpeg (Debian package ffmpeg): baseline not measured");
    return;
  }
  const std::string frames = std::to_string(kCliFrames);
  std::vector<std::string> args = {exe,
                                   "-nostdin",
                                   "-hide_banner",
                                   "-loglevel",
                                   "error",
                                   "-f",
                                   "lavfi",
                                   "-i",
                                   "testsrc2=size=1280x720:rate=100",
                                   "-frames:v",
                                   frames,
                                   "-c:v",
                                   "libx264",
                                   "-preset",
                                   preset,
                                   "-crf",
                                   std::to_string(RenderConfig{}.video_crf),
                                   "-threads",
                                   std::to_string(RenderConfig{}.video_threads),
                                   "-f",
                                   "null",
                                   "-"};
  std::vector<char*> argv;
  for (auto& a : args) argv.push_back(a.data());
  argv.push_back(nullptr);
  double cpu_s = 0.0, wall_s = 0.0;
  for (auto _ : state) {
    const double wall0 = wallNow_s();
    pid_t pid = 0;
    if (posix_spawn(&pid, exe, nullptr, nullptr, argv.data(), environ) != 0) {
      state.SkipWithError("posix_spawn ffmpeg failed");
      return;
    }
    int status = 0;
    rusage u{};
    if (wait4(pid, &status, 0, &u) != pid || !WIFEXITED(status) || WEXITSTATUS(status) != 0) {
      state.SkipWithError("ffmpeg failed");
      return;
    }
    wall_s += wallNow_s() - wall0;
    cpu_s +=
        u.ru_utime.tv_sec + u.ru_stime.tv_sec + 1e-6 * (u.ru_utime.tv_usec + u.ru_stime.tv_usec);
  }
  report(state, name, static_cast<double>(state.iterations() * kCliFrames), wall_s, cpu_s);
}

/// Every case against the baseline of its preset (FfmpegCli_testsrc2_<preset>), this run.
void printRatios() {
  const auto& t = totals();
  std::printf(
      "\nratios against ffmpeg's own encode (same run): fps = frames / wall s, cpu ms per frame\n");
  std::printf("%-44s %8s %8s %10s %10s\n", "case", "fps", "cpu_ms", "fps/base", "cpu/base");
  for (const auto& [name, r] : t) {
    const std::string& bare = name;
    const std::string preset = bare.find("veryfast") != std::string::npos    ? "veryfast"
                               : bare.find("ultrafast") != std::string::npos ? "ultrafast"
                                                                             : "superfast";
    std::string base_name;
    for (const auto& [n, b] : t) {
      if (n.rfind("BM_FfmpegCli_testsrc2_" + preset, 0) == 0) base_name = n;
    }
    const double fps = r.frames / r.wall_s, cpu_ms = 1e3 * r.cpu_s / r.frames;
    if (base_name.empty()) {
      std::printf("%-44s %8.1f %8.2f %10s %10s\n", bare.c_str(), fps, cpu_ms, "-", "-");
      continue;
    }
    const Totals& b = t.at(base_name);
    std::printf("%-44s %8.1f %8.2f %10.3f %10.3f\n", bare.c_str(), fps, cpu_ms,
                fps / (b.frames / b.wall_s), cpu_ms / (1e3 * b.cpu_s / b.frames));
  }
}

RenderConfig renderOnly(bool aa, int msaa) {
  RenderConfig c;
  c.antialias = aa;
  c.msaa_samples = msaa;
  return c;
}
RenderConfig withVideo(bool aa, int msaa, const char* preset) {
  RenderConfig c = renderOnly(aa, msaa);
  c.video_path = (std::filesystem::temp_directory_path() / "slungsim_render_bench.mp4").string();
  c.video_preset = preset;
  return c;
}

RenderConfig on(RenderConfig c, const char* gl) {
  c.gl = gl;
  return c;
}

/// A render case: frames through FlightRecorder with this config.
using Case = std::function<void(benchmark::State&, const char*)>;
Case rendering(RenderConfig c) {
  return [c](benchmark::State& s, const char* name) { run(s, name, c); };
}
RenderConfig twoEncoderThreads(RenderConfig c) {
  c.video_threads = 2;
  return c;
}

/// Every case, in the order they run; the ffmpeg baselines once each (kCliFrames frames).
const std::vector<std::pair<const char*, Case>>& cases() {
  static const std::vector<std::pair<const char*, Case>> all = {
      {"BM_Render_NoAA", rendering(renderOnly(false, 0))},
      {"BM_Render_FXAA", rendering(renderOnly(true, 0))},
      {"BM_Render_MSAA4", rendering(renderOnly(true, 4))},
      {"BM_RenderEncode_NoAA_ultrafast", rendering(withVideo(false, 0, "ultrafast"))},
      {"BM_RenderEncode_NoAA_veryfast", rendering(withVideo(false, 0, "veryfast"))},
      {"BM_RenderEncode_FXAA_veryfast", rendering(withVideo(true, 0, "veryfast"))},
      {"BM_RenderEncode_FXAA_ultrafast", rendering(withVideo(true, 0, "ultrafast"))},
      {"BM_RenderEncode_FXAA_superfast", rendering(withVideo(true, 0, "superfast"))},
      {"BM_RenderEncode_FXAA_superfast_2threads",
       rendering(twoEncoderThreads(withVideo(true, 0, "superfast")))},
      {"BM_RenderEncode_MSAA4_veryfast", rendering(withVideo(true, 4, "veryfast"))},
      {"BM_Render_NoAA_EGL", rendering(on(renderOnly(false, 0), "egl"))},
      {"BM_Render_NoAA_OSMesa", rendering(on(renderOnly(false, 0), "osmesa"))},
      {"BM_Render_FXAA_EGL", rendering(on(renderOnly(true, 0), "egl"))},
      {"BM_Render_FXAA_OSMesa", rendering(on(renderOnly(true, 0), "osmesa"))},
      {"BM_RenderEncode_FXAA_superfast_EGL", rendering(on(withVideo(true, 0, "superfast"), "egl"))},
      {"BM_RenderEncode_FXAA_superfast_OSMesa",
       rendering(on(withVideo(true, 0, "superfast"), "osmesa"))},
      {"BM_EncodeOnly_FXAA_superfast", [](auto& s, auto n) { encodeOnly(s, n, "superfast"); }},
      {"BM_EncodeOnly_FXAA_veryfast", [](auto& s, auto n) { encodeOnly(s, n, "veryfast"); }},
      {"BM_Convert_Yuv420Converter", [](auto& s, auto n) { convert(s, n, 0); }},
      {"BM_Convert_swscale_pairbox", [](auto& s, auto n) { convert(s, n, SWS_BILINEAR); }},
      {"BM_FfmpegCli_testsrc2_superfast", [](auto& s, auto n) { ffmpegCli(s, n, "superfast"); }},
      {"BM_FfmpegCli_testsrc2_veryfast", [](auto& s, auto n) { ffmpegCli(s, n, "veryfast"); }},
  };
  return all;
}

}  // namespace

int main(int argc, char** argv) {
  for (const auto& [name, fn] : cases()) {
    const bool cli = std::string(name).find("FfmpegCli") != std::string::npos;
    benchmark::RegisterBenchmark(name, [name = name, fn = fn](benchmark::State& s) { fn(s, name); })
        ->Unit(benchmark::kMillisecond)
        ->Iterations(cli ? 1 : 2)
        ->UseRealTime();
  }
  benchmark::Initialize(&argc, argv);
  if (benchmark::ReportUnrecognizedArguments(argc, argv)) return 1;
  benchmark::RunSpecifiedBenchmarks();
  benchmark::Shutdown();
  printRatios();
  return 0;
}
