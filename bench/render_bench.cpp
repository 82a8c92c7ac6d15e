// Render throughput at 1280x720 on llvmpipe (set LP_NUM_THREADS to pin the rasteriser threads).
// The *_EGL / *_OSMesa pairs run the same case on each GL back end (surfaceless EGL rendering
// into an FBO + glReadPixels, OSMesa into client memory), side by side in one run; the other
// cases use the default back end (auto = EGL here).
// Each iteration renders kFrames frames of a synthetic flight through FlightRecorder (including
// the HUD and the readback) and, for the encode cases, finishes the MP4; items/s = frames/s.
// The machine is shared: besides wall-clock fps, `cpu_ms` is the process CPU time per frame over
// all threads (rasteriser, worker, encoder), which other load disturbs much less; on 2 cores,
// 2000 / cpu_ms is the fps the work would reach with both cores to itself.

#include <benchmark/benchmark.h>

#include <sys/resource.h>
#include <Eigen/Geometry>
#include <cmath>
#include <filesystem>

#include "render/FlightRecorder.hpp"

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

void run(benchmark::State& state, RenderConfig cfg) {
  cfg.width_px = 1280;
  cfg.height_px = 720;
  long triangles = 0;
  double cpu_s = 0.0;
  for (auto _ : state) {
    state.PauseTiming();
    auto rec = std::make_unique<FlightRecorder>(cfg, scene());
    const double cpu0 = processCpu_s();
    state.ResumeTiming();
    for (int k = 0; k < kFrames; ++k) rec->addSample(sampleAt(k));
    rec->finish();
    cpu_s += processCpu_s() - cpu0;
    triangles = rec->lastTriangleCount();
    state.PauseTiming();
    rec.reset();
    state.ResumeTiming();
  }
  state.SetItemsProcessed(state.iterations() * kFrames);
  state.counters["fps"] = benchmark::Counter(static_cast<double>(state.iterations() * kFrames),
                                             benchmark::Counter::kIsRate);
  state.counters["triangles"] = static_cast<double>(triangles);
  state.counters["cpu_ms"] = 1e3 * cpu_s / static_cast<double>(state.iterations() * kFrames);
  if (!cfg.video_path.empty()) std::filesystem::remove(cfg.video_path);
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

void BM_Render_NoAA(benchmark::State& s) {
  run(s, renderOnly(false, 0));
}
void BM_Render_NoAA_EGL(benchmark::State& s) {
  run(s, on(renderOnly(false, 0), "egl"));
}
void BM_Render_NoAA_OSMesa(benchmark::State& s) {
  run(s, on(renderOnly(false, 0), "osmesa"));
}
void BM_Render_FXAA_EGL(benchmark::State& s) {
  run(s, on(renderOnly(true, 0), "egl"));
}
void BM_Render_FXAA_OSMesa(benchmark::State& s) {
  run(s, on(renderOnly(true, 0), "osmesa"));
}
void BM_RenderEncode_FXAA_superfast_EGL(benchmark::State& s) {
  run(s, on(withVideo(true, 0, "superfast"), "egl"));
}
void BM_RenderEncode_FXAA_superfast_OSMesa(benchmark::State& s) {
  run(s, on(withVideo(true, 0, "superfast"), "osmesa"));
}
void BM_Render_FXAA(benchmark::State& s) {
  run(s, renderOnly(true, 0));
}
void BM_Render_MSAA4(benchmark::State& s) {
  run(s, renderOnly(true, 4));
}
void BM_RenderEncode_NoAA_ultrafast(benchmark::State& s) {
  run(s, withVideo(false, 0, "ultrafast"));
}
void BM_RenderEncode_NoAA_veryfast(benchmark::State& s) {
  run(s, withVideo(false, 0, "veryfast"));
}
void BM_RenderEncode_FXAA_veryfast(benchmark::State& s) {
  run(s, withVideo(true, 0, "veryfast"));
}
void BM_RenderEncode_FXAA_ultrafast(benchmark::State& s) {
  run(s, withVideo(true, 0, "ultrafast"));
}
void BM_RenderEncode_FXAA_superfast(benchmark::State& s) {
  run(s, withVideo(true, 0, "superfast"));
}
void BM_RenderEncode_MSAA4_veryfast(benchmark::State& s) {
  run(s, withVideo(true, 4, "veryfast"));
}

}  // namespace

BENCHMARK(BM_Render_NoAA)->Unit(benchmark::kMillisecond)->Iterations(2)->UseRealTime();
BENCHMARK(BM_Render_FXAA)->Unit(benchmark::kMillisecond)->Iterations(2)->UseRealTime();
BENCHMARK(BM_Render_MSAA4)->Unit(benchmark::kMillisecond)->Iterations(2)->UseRealTime();
BENCHMARK(BM_RenderEncode_NoAA_ultrafast)
    ->Unit(benchmark::kMillisecond)
    ->Iterations(2)
    ->UseRealTime();
BENCHMARK(BM_RenderEncode_NoAA_veryfast)
    ->Unit(benchmark::kMillisecond)
    ->Iterations(2)
    ->UseRealTime();
BENCHMARK(BM_RenderEncode_FXAA_veryfast)
    ->Unit(benchmark::kMillisecond)
    ->Iterations(2)
    ->UseRealTime();
BENCHMARK(BM_RenderEncode_FXAA_ultrafast)
    ->Unit(benchmark::kMillisecond)
    ->Iterations(2)
    ->UseRealTime();
BENCHMARK(BM_RenderEncode_FXAA_superfast)
    ->Unit(benchmark::kMillisecond)
    ->Iterations(2)
    ->UseRealTime();
BENCHMARK(BM_RenderEncode_MSAA4_veryfast)
    ->Unit(benchmark::kMillisecond)
    ->Iterations(2)
    ->UseRealTime();
BENCHMARK(BM_Render_NoAA_EGL)->Unit(benchmark::kMillisecond)->Iterations(2)->UseRealTime();
BENCHMARK(BM_Render_NoAA_OSMesa)->Unit(benchmark::kMillisecond)->Iterations(2)->UseRealTime();
BENCHMARK(BM_Render_FXAA_EGL)->Unit(benchmark::kMillisecond)->Iterations(2)->UseRealTime();
BENCHMARK(BM_Render_FXAA_OSMesa)->Unit(benchmark::kMillisecond)->Iterations(2)->UseRealTime();
BENCHMARK(BM_RenderEncode_FXAA_superfast_EGL)
    ->Unit(benchmark::kMillisecond)
    ->Iterations(2)
    ->UseRealTime();
BENCHMARK(BM_RenderEncode_FXAA_superfast_OSMesa)
    ->Unit(benchmark::kMillisecond)
    ->Iterations(2)
    ->UseRealTime();
BENCHMARK_MAIN();
