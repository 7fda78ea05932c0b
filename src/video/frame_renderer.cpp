#include "cbfstl/video/frame_renderer.hpp"

#include <charconv>
#include <cmath>
#include <cstring>
#include <string>

#include "cbfstl/error.hpp"
#include "cbfstl/video/frame_timeline.hpp"
#include "common/setting_check.hpp"
#include "video/cairo_draw.hpp"
#include "video/layers.hpp"

namespace cbfstl::video {

using internal::ContextPtr;
using internal::SurfacePtr;

namespace {

constexpr int kMinWidth = 320, kMinHeight = 240, kMaxWidth = 7680, kMaxHeight = 4320;

std::string size_text(const FrameSize& size) {
  return std::to_string(size.width) + "x" + std::to_string(size.height);
}

}  // namespace

FrameSize parse_frame_size(std::string_view text) {
  const auto bad = [&] {
    return Error("video size '" + std::string(text) + "': expected WIDTHxHEIGHT, e.g. 1280x720");
  };
  const std::size_t x = text.find('x');
  if (x == std::string_view::npos) throw bad();
  FrameSize size;
  const char* begin = text.data();
  const char* end = text.data() + text.size();
  const auto w = std::from_chars(begin, begin + x, size.width);
  const auto h = std::from_chars(begin + x + 1, end, size.height);
  if (w.ec != std::errc{} || w.ptr != begin + x || h.ec != std::errc{} || h.ptr != end ||
      size.width <= 0 || size.height <= 0) {
    throw bad();
  }
  return size;
}

void RenderSettings::validate() const {
  const std::string prefix = "video size = " + size_text(size) + ": ";
  if (size.width < kMinWidth || size.width > kMaxWidth || size.height < kMinHeight ||
      size.height > kMaxHeight) {
    throw Error(prefix + "must be between " + std::to_string(kMinWidth) + "x" +
                std::to_string(kMinHeight) + " and " + std::to_string(kMaxWidth) + "x" +
                std::to_string(kMaxHeight));
  }
  if (size.width % 2 != 0) throw Error(prefix + "width must be even (H.264, 4:2:0)");
  if (size.height % 2 != 0) throw Error(prefix + "height must be even (H.264, 4:2:0)");
  cbfstl::internal::require(std::isfinite(trail_seconds) && trail_seconds >= 0.0,
                            "video trail_seconds", trail_seconds,
                            cbfstl::internal::non_negative_rule(trail_seconds));
}

struct FrameRenderer::Impl {
  Impl(const RunFiles& r, const RenderSettings& s)
      : run(r),
        settings(s),
        layout(internal::compute_layout(r.scene(), s.size.width, s.size.height)),
        outcomes(internal::task_outcomes(r.signals())),
        trace_cursor(r.signals().time),
        people_cursor(r.signals().people_time) {}

  const RunFiles& run;
  RenderSettings settings;
  internal::Layout layout;
  std::vector<internal::TaskOutcome> outcomes;
  SampleCursor trace_cursor;
  SampleCursor people_cursor;
  SurfacePtr scene_layer;  // the static scene, drawn once
  SurfacePtr frame;
  ContextPtr cr;
};

FrameRenderer::FrameRenderer(const RunFiles& run, const RenderSettings& settings) {
  settings.validate();
  impl_ = std::make_unique<Impl>(run, settings);
  const int w = settings.size.width, h = settings.size.height;
  impl_->scene_layer = internal::make_image_surface(w, h);
  {
    const ContextPtr cr = internal::make_context(impl_->scene_layer.get());
    internal::draw_scene(cr.get(), run.scene(), impl_->layout);
  }
  cairo_surface_flush(impl_->scene_layer.get());
  impl_->frame = internal::make_image_surface(w, h);
  impl_->cr = internal::make_context(impl_->frame.get());
  // bgra() hands out the pixels as one block: Cairo pads ARGB32 rows to 4 bytes, i.e. never.
  if (cairo_image_surface_get_stride(impl_->frame.get()) != 4 * w) {
    throw Error("video: unexpected row stride of Cairo's image surface");
  }
}

FrameRenderer::~FrameRenderer() = default;

void FrameRenderer::render(double t) {
  Impl& m = *impl_;
  const RunSignals& sig = m.run.signals();
  internal::FrameSamples samples;
  samples.time = t;
  samples.trace = m.trace_cursor.at(t);
  samples.people = sig.people_time.empty() ? 0 : m.people_cursor.at(t);

  // Copying the cached scene is a memcpy; redrawing it would cost more than the agents.
  cairo_surface_flush(m.frame.get());
  const std::size_t bytes =
      static_cast<std::size_t>(4 * m.layout.width) * static_cast<std::size_t>(m.layout.height);
  std::memcpy(cairo_image_surface_get_data(m.frame.get()),
              cairo_image_surface_get_data(m.scene_layer.get()), bytes);
  cairo_surface_mark_dirty(m.frame.get());

  cairo_t* cr = m.cr.get();
  internal::draw_agents(cr, m.run, m.layout, samples, m.settings.trail_seconds);
  internal::draw_status_panel(cr, m.run, m.layout, samples, m.outcomes);
  cairo_surface_flush(m.frame.get());
  if (cairo_status(cr) != CAIRO_STATUS_SUCCESS) {
    throw Error(std::string("video: drawing failed: ") + cairo_status_to_string(cairo_status(cr)));
  }
}

std::span<const std::uint8_t> FrameRenderer::bgra() const noexcept {
  const std::size_t bytes = static_cast<std::size_t>(4 * impl_->layout.width) *
                            static_cast<std::size_t>(impl_->layout.height);
  return {cairo_image_surface_get_data(impl_->frame.get()), bytes};
}

int FrameRenderer::width() const noexcept { return impl_->layout.width; }
int FrameRenderer::height() const noexcept { return impl_->layout.height; }

std::array<double, 2> FrameRenderer::to_pixel(const io::ScenePoint& world) const noexcept {
  return impl_->layout.px(world);
}

void FrameRenderer::write_png(const std::filesystem::path& path) const {
  const cairo_status_t status =
      cairo_surface_write_to_png(impl_->frame.get(), path.string().c_str());
  if (status != CAIRO_STATUS_SUCCESS) {
    throw Error(path.string() + ": cannot write PNG: " + cairo_status_to_string(status));
  }
}

}  // namespace cbfstl::video
