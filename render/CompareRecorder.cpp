#include "render/CompareRecorder.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <condition_variable>
#include <cstdio>
#include <deque>
#include <exception>
#include <mutex>
#include <numbers>
#include <optional>
#include <stdexcept>
#include <utility>

#include "render/CameraRig.hpp"
#include "render/FlightRecorder.hpp"
#include "render/FontAtlas.hpp"
#include "render/FrameWorker.hpp"
#include "render/FrameWriter.hpp"
#include "render/Hud.hpp"
#include "render/VideoEncoder.hpp"

namespace slungsim {

namespace {

using Rgb = std::array<std::uint8_t, 3>;
constexpr Rgb kBackground{18, 20, 26}, kStrip{34, 37, 46}, kText{232, 234, 238};
/// Each pane's number in its label and in the bar (orange, blue, green, pink).
constexpr std::array<Rgb, 4> kPaneColours{
    {{255, 170, 60}, {90, 180, 255}, {120, 220, 120}, {240, 110, 200}}};

void fill(Image& image, const PixelRect& r, const Rgb& c) {
  for (int y = r.y; y < r.y + r.h; ++y) {
    std::uint8_t* p = image.rgba.data() + (static_cast<std::size_t>(y) * image.width_px + r.x) * 4;
    for (int x = 0; x < r.w; ++x, p += 4) {
      p[0] = c[0], p[1] = c[1], p[2] = c[2], p[3] = 255;
    }
  }
}

/// `src` (exactly r's size) copied into `dst` at r.
void paste(Image& dst, const Image& src, const PixelRect& r) {
  for (int y = 0; y < r.h; ++y) {
    std::copy_n(src.pixel(0, y), static_cast<std::size_t>(r.w) * 4,
                dst.rgba.data() + (static_cast<std::size_t>(r.y + y) * dst.width_px + r.x) * 4);
  }
}

/// Text blended into `image` with its baseline at y, clipped to `clip`; returns the pen's x.
int text(Image& image, const FontAtlas& font, std::string_view utf8, int x, int y, const Rgb& c,
         const PixelRect& clip) {
  for (char32_t cp : FontAtlas::decodeUtf8(utf8)) {
    const FontAtlas::Glyph* g = font.glyph(cp);
    if (g == nullptr) continue;
    for (int gy = 0; gy < g->h; ++gy) {
      const int py = y - g->bearing_y + gy;
      if (py < clip.y || py >= clip.y + clip.h) continue;
      for (int gx = 0; gx < g->w; ++gx) {
        const int px = x + g->bearing_x + gx;
        if (px < clip.x || px >= clip.x + clip.w) continue;
        const int a =
            font.pixels()[static_cast<std::size_t>(g->y + gy) * font.width_px() + g->x + gx];
        std::uint8_t* p =
            image.rgba.data() + (static_cast<std::size_t>(py) * image.width_px + px) * 4;
        for (int k = 0; k < 3; ++k)
          p[k] = static_cast<std::uint8_t>(p[k] + (c[k] - p[k]) * a / 255);
      }
    }
    x += g->advance;
  }
  return x;
}

/// The baseline that centres a line of `font` in a strip.
int baseline(const FontAtlas& font, const PixelRect& r) {
  return r.y + (r.h - font.lineHeight_px()) / 2 + font.ascender_px();
}

/// `s` cut to fit `width_px`, ending in "..." when cut (at a UTF-8 character boundary).
std::string fitted(const FontAtlas& font, const std::string& s, int width_px) {
  if (font.textWidth_px(s) <= width_px) return s;
  std::string cut = s;
  while (!cut.empty() && font.textWidth_px(cut + "...") > width_px) {
    while (!cut.empty() && (static_cast<unsigned char>(cut.back()) & 0xC0) == 0x80) cut.pop_back();
    if (!cut.empty()) cut.pop_back();  // the character's first byte
  }
  return cut + "...";
}

std::string degrees(double rad) {
  const double tenths = std::round(rad * 1800.0 / std::numbers::pi);
  char buffer[32];
  std::snprintf(buffer, sizeof buffer, "%+.1f°", tenths == 0.0 ? 0.0 : tenths / 10.0);
  return buffer;
}

/// Pane images handed over from the panes' worker threads.
struct Mailbox {
  std::mutex mutex;
  std::condition_variable arrived;
  std::vector<std::deque<Image>> images;
  std::exception_ptr error;

  void put(std::size_t pane, const Image& image) {
    std::lock_guard lock(mutex);
    try {
      images[pane].push_back(image);
    } catch (...) {
      error = std::current_exception();
    }
    arrived.notify_all();
  }
  Image take(std::size_t pane) {
    std::unique_lock lock(mutex);
    arrived.wait(lock, [&] { return !images[pane].empty() || error; });
    if (error) std::rethrow_exception(error);
    Image image = std::move(images[pane].front());
    images[pane].pop_front();
    return image;
  }
};

}  // namespace

std::vector<double> rowTimes(const FlightLog& log) {
  std::vector<double> t;
  t.reserve(static_cast<std::size_t>(log.rows()));
  log.forEachSample([&](std::int64_t, const SimSample& s) {
    t.push_back(s.t_s);
    return true;
  });
  return t;
}

ComparePane comparePane(const FlightLog& log, const std::vector<double>& row_times,
                        std::string label, double fps, std::int64_t frames) {
  const std::vector<std::int64_t> rows = nearestRows(row_times, fps, frames);  // throws if empty
  ComparePane pane;
  pane.scene = log.scene();
  pane.label = std::move(label);
  pane.end_s = row_times.back();
  std::vector<std::int64_t> wanted = rows;  // increasing: frame times and their rows both are
  wanted.erase(std::unique(wanted.begin(), wanted.end()), wanted.end());
  std::size_t next = 0;
  log.forEachSample([&](std::int64_t i, const SimSample& s) {
    if (next < wanted.size() && i == wanted[next]) {
      pane.samples.push_back(s);
      ++next;
    }
    return next < wanted.size();
  });
  for (std::int64_t r : rows) {
    pane.sample_of_frame.push_back(std::lower_bound(wanted.begin(), wanted.end(), r) -
                                   wanted.begin());
  }
  return pane;
}

struct CompareRecorder::Impl {
  RenderConfig config;
  std::vector<ComparePane> panes;
  CompareLayout layout;
  std::int64_t frames = 0, done = 0;
  std::vector<std::int64_t> fed;  ///< per pane: the first frame whose sample is not yet given
  FontAtlas label_font, bar_font;
  Image canvas;
  Mailbox mailbox;
  std::vector<std::unique_ptr<FlightRecorder>> recorders;  // after mailbox: their sinks use it
  std::unique_ptr<VideoEncoder> encoder;
  std::unique_ptr<FrameWriter> writer;
  std::unique_ptr<FrameWorker> worker;  // last: destroyed first (it uses encoder and writer)
  bool finished = false;

  Impl(const RenderConfig& c, std::vector<ComparePane> p)
      : config(c),
        panes(std::move(p)),
        layout(compareLayout(static_cast<int>(panes.size()), c.width_px, c.height_px)),
        label_font(fontPath(c), std::max(8, layout.labels.front().h * 6 / 10)),
        bar_font(fontPath(c), std::max(8, layout.hud_bar.h / 2)) {
    frames = static_cast<std::int64_t>(panes.front().sample_of_frame.size());
    for (const ComparePane& pane : panes) {
      if (static_cast<std::int64_t>(pane.sample_of_frame.size()) != frames ||
          pane.samples.empty()) {
        throw std::invalid_argument("CompareRecorder: every pane needs samples for every frame");
      }
    }
    canvas.resize(c.width_px, c.height_px);
    fill(canvas, {0, 0, c.width_px, c.height_px}, kBackground);
    mailbox.images.resize(panes.size());
    fed.assign(panes.size(), 0);
    for (std::size_t i = 0; i < panes.size(); ++i) {
      drawLabel(i);
      RenderConfig pc = c;
      pc.width_px = layout.views[i].w;
      pc.height_px = layout.views[i].h;
      pc.video_path.clear();
      pc.frames_dir.clear();
      recorders.push_back(std::make_unique<FlightRecorder>(
          pc, panes[i].scene, [this, i](const Image& img, int) { mailbox.put(i, img); }));
    }
    if (!c.frames_dir.empty()) writer = std::make_unique<FrameWriter>(c.frames_dir);
    if (!c.video_path.empty()) {
      VideoEncoder::Options vo;
      vo.preset = c.video_preset;
      vo.crf = c.video_crf;
      vo.threads = c.video_threads;
      encoder = std::make_unique<VideoEncoder>(c.video_path, c.width_px, c.height_px, c.fps, vo);
    }
    worker = std::make_unique<FrameWorker>([this](const Image& img, int index) {
      if (writer) writer->write(img, index);
      if (encoder) encoder->encode(img.rgba.data());
    });
  }

  static std::string fontPath(const RenderConfig& c) {
    return c.font_path.empty() ? Hud::defaultFontPath() : c.font_path;
  }

  void drawLabel(std::size_t i) {
    const PixelRect& r = layout.labels[i];
    fill(canvas, r, kStrip);
    const int y = baseline(label_font, r), pad = r.h / 3;
    const int x = text(canvas, label_font, std::to_string(i + 1), r.x + pad, y, kPaneColours[i], r);
    const int room = r.x + r.w - pad - (x + pad);
    text(canvas, label_font, fitted(label_font, panes[i].label, room), x + pad, y, kText, r);
  }

  const SimSample& sampleAt(std::size_t pane, std::int64_t frame) const {
    const ComparePane& p = panes[pane];
    return p.samples[static_cast<std::size_t>(p.sample_of_frame[static_cast<std::size_t>(frame)])];
  }

  /// The bar's text at frame k in pieces: the time, then per run its number (in its pane's
  /// colour), its α and "(ended)" once the frame time is past its end.
  std::vector<std::pair<std::string, Rgb>> barPieces(std::int64_t k) const {
    double end_s = 0.0;
    for (const ComparePane& p : panes) end_s = std::max(end_s, p.end_s);
    const double t_s = static_cast<double>(k) / config.fps;
    char t[32];
    std::snprintf(t, sizeof t, "t %.2f s", std::min(t_s, end_s));
    std::vector<std::pair<std::string, Rgb>> pieces = {{t, kText}};
    for (std::size_t i = 0; i < panes.size(); ++i) {
      pieces.push_back({"   ", kText});
      pieces.push_back({std::to_string(i + 1), kPaneColours[i]});
      pieces.push_back({" α " + degrees(sampleAt(i, k).vehicles.front().alpha_rad) +
                            (t_s > panes[i].end_s ? " (ended)" : ""),
                        kText});
    }
    return pieces;
  }

  std::string hudLine(std::int64_t k) const {
    std::string line;
    for (const auto& [piece, colour] : barPieces(k)) line += piece;
    return line;
  }

  void drawBar(std::int64_t k) {
    const PixelRect& r = layout.hud_bar;
    fill(canvas, r, kStrip);
    const int y = baseline(bar_font, r);
    int x = r.x + r.h / 2;
    for (const auto& [piece, colour] : barPieces(k))
      x = text(canvas, bar_font, piece, x, y, colour, r);
  }

  bool freshAt(std::size_t pane, std::int64_t k) const {
    const auto& of = panes[pane].sample_of_frame;
    return k == 0 || of[static_cast<std::size_t>(k)] != of[static_cast<std::size_t>(k - 1)];
  }

  /// Gives pane i's recorder the fresh samples of the frames up to `upto`: a recorder renders a
  /// frame once the frames CameraRig::kLookAhead_s after it have come (its framing looks ahead,
  /// as in `render --from`), so the samples go ahead of the frame being composed. Once the
  /// pane's last sample is in, its recorder is finished: it renders what it still holds.
  void feed(std::size_t i, std::int64_t upto) {
    upto = std::min(upto, frames - 1);
    for (; fed[i] <= upto; ++fed[i]) {
      if (freshAt(i, fed[i])) recorders[i]->addSample(sampleAt(i, fed[i]));
    }
    const ComparePane& p = panes[i];
    const auto last = static_cast<std::int64_t>(p.samples.size()) - 1;
    if (p.sample_of_frame[static_cast<std::size_t>(upto)] == last) recorders[i]->finish();
  }

  void renderFrame(std::int64_t k) {
    // The look-ahead in frames, and one more: the window is measured between sample times.
    const auto ahead =
        static_cast<std::int64_t>(std::ceil(CameraRig::kLookAhead_s * config.fps)) + 1;
    std::vector<bool> fresh(panes.size());
    for (std::size_t i = 0; i < panes.size(); ++i) {
      fresh[i] = freshAt(i, k);
      feed(i, k + ahead);
    }
    for (std::size_t i = 0; i < panes.size(); ++i) {
      if (fresh[i]) paste(canvas, mailbox.take(i), layout.views[i]);
    }
    drawBar(k);
    Image out = worker->acquire();
    out.resize(canvas.width_px, canvas.height_px);
    std::copy(canvas.rgba.begin(), canvas.rgba.end(), out.rgba.begin());
    worker->submit(std::move(out));
    ++done;
  }
};

CompareRecorder::CompareRecorder(const RenderConfig& config, std::vector<ComparePane> panes)
    : impl_(std::make_unique<Impl>(config, std::move(panes))) {}

CompareRecorder::~CompareRecorder() = default;

bool CompareRecorder::render(const std::function<void(int)>& progress,
                             const std::atomic<bool>* stop) {
  Impl& m = *impl_;
  for (std::int64_t k = m.done; k < m.frames; ++k) {
    if (stop && stop->load()) return false;
    m.renderFrame(k);
    if (progress) progress(static_cast<int>(k + 1));
  }
  return true;
}

void CompareRecorder::finish() {
  Impl& m = *impl_;
  if (m.finished) return;
  for (auto& r : m.recorders) r->finish();
  m.worker->finish();
  if (m.encoder) m.encoder->finish();
  m.finished = true;
}

std::int64_t CompareRecorder::frames() const {
  return impl_->frames;
}
int CompareRecorder::framesWritten() const {
  return impl_->worker->framesDone();
}
const CompareLayout& CompareRecorder::layout() const {
  return impl_->layout;
}
std::string CompareRecorder::backendName() const {
  return impl_->recorders.front()->backendName();
}
std::string CompareRecorder::contextDescription() const {
  return impl_->recorders.front()->contextDescription();
}
std::string CompareRecorder::hudLine(std::int64_t frame) const {
  return impl_->hudLine(frame);
}

}  // namespace slungsim
