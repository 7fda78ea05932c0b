#pragma once
// Small drawing helpers over Cairo, in pixel coordinates (y down). Internal to the video module.

#include <cairo.h>

#include <memory>
#include <string>
#include <string_view>

#include "video/palette.hpp"

namespace cbfstl::video::internal {

struct SurfaceDeleter {
  void operator()(cairo_surface_t* s) const noexcept { cairo_surface_destroy(s); }
};
struct ContextDeleter {
  void operator()(cairo_t* c) const noexcept { cairo_destroy(c); }
};
using SurfacePtr = std::unique_ptr<cairo_surface_t, SurfaceDeleter>;
using ContextPtr = std::unique_ptr<cairo_t, ContextDeleter>;

/// An ARGB32 image surface; throws cbfstl::Error if Cairo cannot create it.
[[nodiscard]] SurfacePtr make_image_surface(int width, int height);
/// A context on `surface`; throws cbfstl::Error if Cairo cannot create it.
[[nodiscard]] ContextPtr make_context(cairo_surface_t* surface);

void set_colour(cairo_t* cr, Rgb c, double alpha = 1.0);
void circle(cairo_t* cr, double x, double y, double radius);
/// An arrow from (x0, y0) to (x1, y1) with a filled head of `head` pixels, stroked with the
/// current source and line width. Nothing for a zero-length arrow.
void arrow(cairo_t* cr, double x0, double y0, double x1, double y1, double head);
/// Dashes of `on` then `off` pixels (0, 0 = solid).
void dashes(cairo_t* cr, double on, double off);

enum class Weight { kNormal, kBold };
enum class Align { kLeft, kCentre, kRight };
/// Sets the sans-serif face (DejaVu Sans, fontconfig's fallback if missing) at `size` pixels.
void font(cairo_t* cr, double size, Weight weight = Weight::kNormal, bool mono = false);
/// Draws `text` with its baseline at y, aligned on x; returns its advance width [px].
double text(cairo_t* cr, std::string_view text, double x, double y, Align align = Align::kLeft);
/// Text width [px] in the current font.
[[nodiscard]] double text_width(cairo_t* cr, std::string_view text);
/// `text` shortened with an ellipsis to fit `width` pixels in the current font.
[[nodiscard]] std::string fit_text(cairo_t* cr, std::string_view text, double width);
/// A label with a translucent halo, readable over any background.
void halo_text(cairo_t* cr, std::string_view text, double x, double y, Rgb colour, Rgb halo,
               Align align = Align::kLeft);
/// A rounded rectangle path.
void rounded_rectangle(cairo_t* cr, double x, double y, double w, double h, double r);

}  // namespace cbfstl::video::internal
