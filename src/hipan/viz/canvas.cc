#include "hipan/viz/canvas.h"

#include "hipan/core/error.h"
#include "hipan/core/files.h"

namespace hipan {

namespace fs = std::filesystem;

Canvas::Canvas(int width, int height) : width_(width), height_(height) {
  surface_ = cairo_image_surface_create(CAIRO_FORMAT_RGB24, width, height);
  cr_ = cairo_create(surface_);
  cairo_set_source_rgb(cr_, 1, 1, 1);
  cairo_paint(cr_);
}

Canvas::~Canvas() {
  cairo_destroy(cr_);
  cairo_surface_destroy(surface_);
}

void Canvas::set_view(double left, double top, double ppm, Vec2 world_size) {
  left_ = left;
  top_ = top;
  ppm_ = ppm;
  size_ = world_size;
}

Vec2 Canvas::to_px(Vec2 w) const { return {left_ + w.x() * ppm_, top_ + (size_.y() - w.y()) * ppm_}; }

void Canvas::set_color(const Rgb& c, double alpha) { cairo_set_source_rgba(cr_, c.r, c.g, c.b, alpha); }

void Canvas::text(double x, double y, const std::string& s, double size, bool bold) {
  cairo_select_font_face(cr_, "sans-serif", CAIRO_FONT_SLANT_NORMAL,
                         bold ? CAIRO_FONT_WEIGHT_BOLD : CAIRO_FONT_WEIGHT_NORMAL);
  cairo_set_font_size(cr_, size);
  cairo_move_to(cr_, x, y);
  cairo_show_text(cr_, s.c_str());
}

double Canvas::text_width(const std::string& s, double size, bool bold) {
  cairo_select_font_face(cr_, "sans-serif", CAIRO_FONT_SLANT_NORMAL,
                         bold ? CAIRO_FONT_WEIGHT_BOLD : CAIRO_FONT_WEIGHT_NORMAL);
  cairo_set_font_size(cr_, size);
  cairo_text_extents_t ext;
  cairo_text_extents(cr_, s.c_str(), &ext);
  return ext.x_advance;
}

void Canvas::save_png(const fs::path& path) const {
  const fs::path tmp = temp_path_for(path);
  cairo_surface_flush(surface_);
  if (cairo_surface_write_to_png(surface_, tmp.c_str()) != CAIRO_STATUS_SUCCESS) {
    std::error_code ec;
    fs::remove(tmp, ec);
    throw Error(path.string() + ": cannot write the png");
  }
  commit_temp_file(tmp, path);
}

}  // namespace hipan
