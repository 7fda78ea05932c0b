#include "video/cairo_draw.hpp"

#include <cmath>
#include <numbers>
#include <string>

#include "cbfstl/error.hpp"

namespace cbfstl::video::internal {

SurfacePtr make_image_surface(int width, int height) {
  SurfacePtr surface(cairo_image_surface_create(CAIRO_FORMAT_ARGB32, width, height));
  if (cairo_surface_status(surface.get()) != CAIRO_STATUS_SUCCESS) {
    throw Error("video: cannot create a " + std::to_string(width) + "x" + std::to_string(height) +
                " image: " + cairo_status_to_string(cairo_surface_status(surface.get())));
  }
  return surface;
}

ContextPtr make_context(cairo_surface_t* surface) {
  ContextPtr cr(cairo_create(surface));
  if (cairo_status(cr.get()) != CAIRO_STATUS_SUCCESS) {
    throw Error(std::string("video: cannot create a drawing context: ") +
                cairo_status_to_string(cairo_status(cr.get())));
  }
  return cr;
}

void set_colour(cairo_t* cr, Rgb c, double alpha) {
  cairo_set_source_rgba(cr, c.r, c.g, c.b, alpha);
}

void circle(cairo_t* cr, double x, double y, double radius) {
  cairo_new_sub_path(cr);
  cairo_arc(cr, x, y, radius, 0.0, 2.0 * std::numbers::pi);
  cairo_close_path(cr);
}

void arrow(cairo_t* cr, double x0, double y0, double x1, double y1, double head) {
  const double dx = x1 - x0, dy = y1 - y0;
  const double length = std::hypot(dx, dy);
  if (!(length > 1e-6)) return;
  const double ux = dx / length, uy = dy / length;
  // The shaft stops where the head begins, so that a thick line does not poke through its tip.
  const double shaft = std::max(0.0, length - head);
  cairo_move_to(cr, x0, y0);
  cairo_line_to(cr, x0 + ux * shaft, y0 + uy * shaft);
  cairo_stroke(cr);
  const double half = 0.55 * head;
  cairo_move_to(cr, x1, y1);
  cairo_line_to(cr, x1 - ux * head - uy * half, y1 - uy * head + ux * half);
  cairo_line_to(cr, x1 - ux * head + uy * half, y1 - uy * head - ux * half);
  cairo_close_path(cr);
  cairo_fill(cr);
}

void dashes(cairo_t* cr, double on, double off) {
  if (on <= 0.0) {
    cairo_set_dash(cr, nullptr, 0, 0.0);
    return;
  }
  const double pattern[2] = {on, off};
  cairo_set_dash(cr, pattern, 2, 0.0);
}

void font(cairo_t* cr, double size, Weight weight, bool mono) {
  cairo_select_font_face(
      cr, mono ? "DejaVu Sans Mono" : "DejaVu Sans", CAIRO_FONT_SLANT_NORMAL,
      weight == Weight::kBold ? CAIRO_FONT_WEIGHT_BOLD : CAIRO_FONT_WEIGHT_NORMAL);
  cairo_set_font_size(cr, size);
}

double text_width(cairo_t* cr, std::string_view text) {
  const std::string s(text);
  cairo_text_extents_t extents;
  cairo_text_extents(cr, s.c_str(), &extents);
  return extents.x_advance;
}

namespace {

// The x at which text `width` wide starts so that `x` is its left end, centre or right end.
double left_edge(double x, double width, Align align) {
  return align == Align::kLeft ? x : align == Align::kCentre ? x - 0.5 * width : x - width;
}

}  // namespace

double text(cairo_t* cr, std::string_view text, double x, double y, Align align) {
  const double width = text_width(cr, text);
  const double left = left_edge(x, width, align);
  const std::string s(text);
  cairo_move_to(cr, left, y);
  cairo_show_text(cr, s.c_str());
  return width;
}

std::string fit_text(cairo_t* cr, std::string_view text, double width) {
  if (text_width(cr, text) <= width) return std::string(text);
  static constexpr std::string_view kEllipsis = "\u2026";
  std::string s(text);
  while (!s.empty()) {
    s.pop_back();
    // Never cut a UTF-8 sequence in the middle: drop continuation bytes with their lead byte.
    while (!s.empty() && (static_cast<unsigned char>(s.back()) & 0xc0) == 0x80) s.pop_back();
    if (!s.empty() && (static_cast<unsigned char>(s.back()) & 0x80) != 0) s.pop_back();
    const std::string candidate = s + std::string(kEllipsis);
    if (text_width(cr, candidate) <= width) return candidate;
  }
  return std::string(kEllipsis);
}

void halo_text(cairo_t* cr, std::string_view text, double x, double y, Rgb colour, Rgb halo,
               Align align) {
  const double left = left_edge(x, text_width(cr, text), align);
  const std::string s(text);
  cairo_move_to(cr, left, y);
  cairo_text_path(cr, s.c_str());
  set_colour(cr, halo, 0.85);
  cairo_set_line_width(cr, 3.0);
  cairo_set_line_join(cr, CAIRO_LINE_JOIN_ROUND);
  cairo_stroke_preserve(cr);
  set_colour(cr, colour);
  cairo_fill(cr);
}

void rounded_rectangle(cairo_t* cr, double x, double y, double w, double h, double r) {
  const double pi = std::numbers::pi;
  r = std::min(r, 0.5 * std::min(w, h));
  cairo_new_sub_path(cr);
  cairo_arc(cr, x + w - r, y + r, r, -0.5 * pi, 0.0);
  cairo_arc(cr, x + w - r, y + h - r, r, 0.0, 0.5 * pi);
  cairo_arc(cr, x + r, y + h - r, r, 0.5 * pi, pi);
  cairo_arc(cr, x + r, y + r, r, pi, 1.5 * pi);
  cairo_close_path(cr);
}

}  // namespace cbfstl::video::internal
