// Replay vs live rendering at 1280x720: the same run rendered live (physics, telemetry and the
// recorder in one pass, like `slungsim render`) and replayed from the telemetry it wrote (read,
// check and stream the CSV, no physics, like `slungsim render --from`), at the same 25 fps, with
// and without encoding. The live case is the baseline measured in the same run; the replay
// should be as fast (the rendering is the cost, not the physics). items/s = frames/s; cpu_ms is
// the process CPU time per frame over all threads (see render_bench.cpp).

#include <benchmark/benchmark.h>
#include <sys/resource.h>

#include <filesystem>

#include "render/FlightLog.hpp"
#include "render/FlightRecorder.hpp"
#include "render/FlightReplay.hpp"
#include "render/scenario/ScenarioScene.hpp"
#include "worlds/Scenario.hpp"
#include "worlds/ScenarioLoader.hpp"
#include "worlds/ScenarioRunner.hpp"

namespace {

using namespace slungsim;
namespace fs = std::filesystem;

constexpr double kFps = 25.0;
const fs::path kRunDir = fs::temp_directory_path() / "slungsim_replay_bench_run";

double processCpu_s() {
  rusage u{};
  getrusage(RUSAGE_SELF, &u);
  return u.ru_utime.tv_sec + u.ru_stime.tv_sec + 1e-6 * (u.ru_utime.tv_usec + u.ru_stime.tv_usec);
}

/// 4.8 s of crosswind-hover (wind arrow, drift): 121 frames at 25 fps.
Scenario scenario() {
  return ScenarioLoader::loadFile(ScenarioLoader::resolve("crosswind-hover"), {"duration_s=4.8"});
}

RenderConfig config(bool encode) {
  RenderConfig c;  // 1280x720, FXAA, chase, HUD, auto GL
  c.fps = kFps;
  if (encode) c.video_path = (fs::temp_directory_path() / "slungsim_replay_bench.mp4").string();
  return c;
}

void report(benchmark::State& state, long frames, double cpu_s) {
  state.SetItemsProcessed(frames);
  state.counters["fps"] =
      benchmark::Counter(static_cast<double>(frames), benchmark::Counter::kIsRate);
  state.counters["cpu_ms"] = 1e3 * cpu_s / static_cast<double>(std::max(frames, 1L));
}

void live(benchmark::State& state, bool encode) {
  const Scenario sc = scenario();
  const int period = static_cast<int>(sc.setup.sim.rates.physics_rate_hz / kFps);
  long frames = 0;
  double cpu_s = 0.0;
  for (auto _ : state) {
    const double cpu0 = processCpu_s();
    FlightRecorder rec(config(encode), sceneInfoFor(sc));  // as `slungsim render` does
    double last_t = -1.0;
    RunOptions o;
    o.out_dir = kRunDir.string();  // the telemetry the replay cases read
    o.keep_samples = false;
    o.observers.push_back({period, [&](const SimSample& s) {
                             if (s.t_s <= last_t) return;
                             last_t = s.t_s;
                             rec.addSample(s);
                           }});
    runScenario(sc, o);
    rec.finish();
    frames += rec.framesWritten();
    cpu_s += processCpu_s() - cpu0;
  }
  report(state, frames, cpu_s);
}

void replay(benchmark::State& state, bool encode) {
  if (!fs::exists(kRunDir / "telemetry.csv")) {
    state.SkipWithError("run the live case first (it writes the run folder)");
    return;
  }
  long frames = 0;
  double cpu_s = 0.0;
  for (auto _ : state) {
    const double cpu0 = processCpu_s();
    const FlightLog log(kRunDir.string());  // reads and checks every row, like the CLI
    FlightRecorder rec(config(encode), log.scene());
    replayFlight(log, kFps, rec);
    rec.finish();
    frames += rec.framesWritten();
    cpu_s += processCpu_s() - cpu0;
  }
  report(state, frames, cpu_s);
}

void BM_Live_FXAA(benchmark::State& s) {
  live(s, false);
}
void BM_Replay_FXAA(benchmark::State& s) {
  replay(s, false);
}
void BM_Live_FXAA_Encode(benchmark::State& s) {
  live(s, true);
}
void BM_Replay_FXAA_Encode(benchmark::State& s) {
  replay(s, true);
}

}  // namespace

// Live first: it writes the run the replays read. Interleaved so that both see the same load.
BENCHMARK(BM_Live_FXAA)->Unit(benchmark::kMillisecond)->Iterations(3)->UseRealTime();
BENCHMARK(BM_Replay_FXAA)->Unit(benchmark::kMillisecond)->Iterations(3)->UseRealTime();
BENCHMARK(BM_Live_FXAA_Encode)->Unit(benchmark::kMillisecond)->Iterations(3)->UseRealTime();
BENCHMARK(BM_Replay_FXAA_Encode)->Unit(benchmark::kMillisecond)->Iterations(3)->UseRealTime();
BENCHMARK_MAIN();
