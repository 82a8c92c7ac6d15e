#include "render/FlightRecorder.hpp"

#include <cmath>
#include <optional>
#include <stdexcept>

#include "render/CameraRig.hpp"
#include "render/FrameWorker.hpp"
#include "render/FrameWriter.hpp"
#include "render/Hud.hpp"
#include "render/RenderContext.hpp"
#include "render/SceneRenderer.hpp"
#include "render/VideoEncoder.hpp"

namespace slungsim {

namespace {
void validate(const RenderConfig& c) {
  auto bad = [](const std::string& field, const std::string& why) {
    throw std::invalid_argument("render config '" + field + "': " + why);
  };
  if (c.width_px < 16 || c.width_px > 8192) bad("width_px", "expected 16..8192");
  if (c.height_px < 16 || c.height_px > 8192) bad("height_px", "expected 16..8192");
  if (!(c.fps > 0.0 && c.fps <= 1000.0)) bad("fps", "expected a number in (0, 1000]");
  if (!(c.fov_deg > 1.0 && c.fov_deg < 170.0)) bad("fov_deg", "expected (1, 170)");
  if (!c.video_path.empty() && (c.width_px % 2 || c.height_px % 2)) {
    bad("width_px/height_px", "must be even for H.264 yuv420p video");
  }
  if (c.video_crf < 0 || c.video_crf > 51) bad("video_crf", "expected 0..51 (libx264)");
  if (c.msaa_samples < 0 || c.msaa_samples > 16) bad("msaa_samples", "expected 0..16");
  if (c.trail_max_points < 2) bad("trail_max_points", "expected >= 2");
  parseCameraMode(c.camera);
  parseGlBackend(c.gl, "render config 'gl'");
}

/// The context first: everything else creates GL objects in it.
std::unique_ptr<RenderContext> makeContext(const RenderConfig& c, std::string& fallback_reason) {
  validate(c);
  auto context = makeRenderContext(parseGlBackend(c.gl), c.width_px, c.height_px, &fallback_reason);
  context->makeCurrent();
  return context;
}

SceneRenderer::Options rendererOptions(const RenderConfig& c, const RenderContext& context) {
  SceneRenderer::Options o;
  o.target_framebuffer = context.framebuffer();
  o.width_px = c.width_px;
  o.height_px = c.height_px;
  o.antialias = !c.antialias         ? Antialias::None
                : c.msaa_samples > 1 ? Antialias::Msaa
                                     : Antialias::Fxaa;
  o.msaa_samples = c.msaa_samples;
  return o;
}
}  // namespace

struct FlightRecorder::Impl {
  RenderConfig config;
  SceneInfo scene;
  std::string fallback_reason;  // why auto did not use EGL (empty if it did)
  std::unique_ptr<RenderContext> context;
  SceneRenderer renderer;
  std::optional<Hud> hud;
  CameraRig rig;
  std::unique_ptr<VideoEncoder> encoder;
  std::unique_ptr<FrameWriter> writer;
  LookAheadQueue queue;  // frames wait for their look-ahead window (CameraRig.hpp)
  std::vector<Eigen::Vector3d> trail_W;
  std::array<double, 4> rotor_angle_rad{};
  std::optional<double> last_t_s;
  std::optional<Camera> last_camera;
  int rendered = 0;
  bool finished = false;
  std::unique_ptr<FrameWorker> worker;  // last: destroyed first (it uses encoder and writer)

  Impl(const RenderConfig& c, const SceneInfo& s, FrameSink sink)
      : config(c),
        scene(s),
        context(makeContext(c, fallback_reason)),
        renderer(rendererOptions(c, *context), s),
        rig(c, s) {
    if (c.hud) hud.emplace(c.width_px, c.height_px, c.font_path, context->framebuffer());
    if (!c.frames_dir.empty()) writer = std::make_unique<FrameWriter>(c.frames_dir);
    if (!c.video_path.empty()) {
      VideoEncoder::Options vo;
      vo.preset = c.video_preset;
      vo.crf = c.video_crf;
      vo.threads = c.video_threads;
      encoder = std::make_unique<VideoEncoder>(c.video_path, c.width_px, c.height_px, c.fps, vo);
    }
    worker = std::make_unique<FrameWorker>([this, sink](const Image& img, int index) {
      if (writer) writer->write(img, index);
      if (encoder) encoder->encode(img.rgba.data());
      if (sink) sink(img, index);
    });
  }
  // The GL objects of renderer and HUD are deleted in this context, whichever is current now.
  ~Impl() {
    try {
      context->makeCurrent();
    } catch (...) {  // nothing better to do in a destructor
    }
  }
};

FlightRecorder::FlightRecorder(const RenderConfig& config, const SceneInfo& scene, FrameSink sink)
    : impl_(std::make_unique<Impl>(config, scene, std::move(sink))) {}

FlightRecorder::~FlightRecorder() = default;

void FlightRecorder::addSample(const SimSample& s) {
  Impl& m = *impl_;
  if (m.finished) throw std::logic_error("FlightRecorder: addSample() after finish()");
  m.queue.push(s);
  renderReady();
}

void FlightRecorder::renderReady() {
  Impl& m = *impl_;
  for (; m.queue.ready(); m.queue.pop()) renderFrame(m.queue.front(), m.queue.ahead());
}

void FlightRecorder::renderFrame(const SimSample& s, std::span<const SimSample> ahead) {
  Impl& m = *impl_;
  m.context->makeCurrent();
  // History: blade angles (integrated over simulated time) and the trail.
  const double dt = m.last_t_s ? std::max(s.t_s - *m.last_t_s, 0.0) : 0.0;
  m.last_t_s = s.t_s;
  for (int i = 0; i < 4; ++i) {
    m.rotor_angle_rad[i] = std::remainder(
        m.rotor_angle_rad[i] + kBladeSpinRatio * s.vehicles.front().rotor_speed_rad_s[i] * dt,
        2.0 * M_PI);
  }
  const Eigen::Vector3d& p = s.body.vehicles.front().p_W;
  if (p.allFinite() && (m.trail_W.empty() || (p - m.trail_W.back()).norm() > 0.01)) {
    m.trail_W.push_back(p);
    if (static_cast<int>(m.trail_W.size()) > m.config.trail_max_points) {
      m.trail_W.erase(m.trail_W.begin());
    }
  }
  const Camera camera = m.rig.update(s, ahead);
  SceneFrame frame;
  frame.sample = s;
  frame.trail_W = m.trail_W;
  frame.rotor_angle_rad = m.rotor_angle_rad;
  frame.xz_backdrop = m.rig.mode() == CameraMode::Side || m.rig.mode() == CameraMode::SideOrtho;
  frame.ghost = m.config.ghost;
  m.renderer.render(frame, camera);
  if (m.hud) m.hud->draw(s, m.scene, camera, cameraModeName(m.rig.mode()), m.config.ghost);
  Image image = m.worker->acquire();
  m.context->readFrame(image);
  m.worker->submit(std::move(image));
  m.last_camera = camera;
  ++m.rendered;
}

void FlightRecorder::finish() {
  Impl& m = *impl_;
  if (m.finished) return;
  m.queue.close();
  renderReady();
  m.worker->finish();
  if (m.encoder) m.encoder->finish();
  m.finished = true;
}

int FlightRecorder::framesWritten() const {
  return impl_->worker->framesDone();
}
int FlightRecorder::framesRendered() const {
  return impl_->rendered;
}
const Camera& FlightRecorder::lastCamera() const {
  if (!impl_->last_camera) throw std::logic_error("FlightRecorder: no frame rendered yet");
  return *impl_->last_camera;
}
long FlightRecorder::lastTriangleCount() const {
  return impl_->renderer.lastTriangleCount();
}
std::string FlightRecorder::contextDescription() const {
  return impl_->context->description();
}
const char* FlightRecorder::backendName() const {
  return impl_->context->backendName();
}
const std::string& FlightRecorder::fallbackReason() const {
  return impl_->fallback_reason;
}

}  // namespace slungsim
