// a cairo image with a world-to-pixel transform, written to png atomically.
#pragma once

#include <cairo.h>

#include <filesystem>
#include <string>

#include "hipan/core/math.h"

namespace hipan {

struct Rgb {
  double r{0}, g{0}, b{0};
};

class Canvas {
 public:
  Canvas(int width, int height);
  ~Canvas();
  Canvas(const Canvas&) = delete;
  Canvas& operator=(const Canvas&) = delete;

  cairo_t* cr() const { return cr_; }
  int width() const { return width_; }
  int height() const { return height_; }

  /// Maps the world rectangle [0, size.x] x [0, size.y] onto the pixel box at
  /// (left, top) of the given width (y up in the world, down in pixels).
  void set_view(double left, double top, double pixels_per_metre, Vec2 world_size);
  Vec2 to_px(Vec2 world) const;
  double scale() const { return ppm_; }

  void set_color(const Rgb& c, double alpha = 1.0);
  void text(double x, double y, const std::string& s, double size, bool bold = false);
  /// The width text() would draw s at (its advance, px).
  double text_width(const std::string& s, double size, bool bold = false);
  /// Writes the image as png (temporary file, then rename).
  void save_png(const std::filesystem::path& path) const;

 private:
  int width_{0}, height_{0};
  cairo_surface_t* surface_{nullptr};
  cairo_t* cr_{nullptr};
  double left_{0}, top_{0}, ppm_{1};
  Vec2 size_{1, 1};
};

}  // namespace hipan
