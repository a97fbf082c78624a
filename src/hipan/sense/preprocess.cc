#include "hipan/sense/preprocess.h"

#include <algorithm>
#include <cmath>
#include <cstring>

#include <fmt/format.h>

#include "hipan/core/error.h"

namespace hipan {

PreprocessConfig PreprocessConfig::from_config(const ConfigReader& c) {
  PreprocessConfig p;
  p.clip = c.get_positive("clip", p.clip);
  p.depth_unit = c.get_positive("depth_unit", p.depth_unit);
  const std::string fill = c.get_string("fill", "nearest");
  if (fill == "nearest") p.fill = HoleFill::kNearest;
  else if (fill == "farthest") p.fill = HoleFill::kFarthest;
  else if (fill == "none") p.fill = HoleFill::kNone;
  else c.fail("fill", "nearest, farthest or none");
  p.max_fill_passes = static_cast<int>(c.get_int("max_fill_passes", p.max_fill_passes));
  p.out_width = static_cast<int>(c.get_int("out_width", p.out_width));
  p.out_height = static_cast<int>(c.get_int("out_height", p.out_height));
  if (p.out_width <= 0 || p.out_height <= 0) c.fail("out_width", "positive image sizes");
  return p;
}

void fill_holes(HoleFill mode, int w, int h, int max_passes, std::vector<float>& d) {
  if (mode == HoleFill::kNone) return;
  std::vector<float> next = d;
  for (int pass = 0; pass < max_passes; ++pass) {
    bool any_hole = false, changed = false;
    for (int y = 0; y < h; ++y) {
      for (int x = 0; x < w; ++x) {
        const size_t i = static_cast<size_t>(y) * w + x;
        if (d[i] > 0) continue;
        any_hole = true;
        float best = 0;
        for (int dy = -1; dy <= 1; ++dy) {
          for (int dx = -1; dx <= 1; ++dx) {
            const int xx = x + dx, yy = y + dy;
            if ((dx == 0 && dy == 0) || xx < 0 || yy < 0 || xx >= w || yy >= h) continue;
            const float v = d[static_cast<size_t>(yy) * w + xx];
            if (v <= 0) continue;
            if (best <= 0 || (mode == HoleFill::kNearest ? v < best : v > best)) best = v;
          }
        }
        if (best > 0) {
          next[i] = best;
          changed = true;
        }
      }
    }
    if (!any_hole || !changed) break;
    d = next;
  }
}

namespace {

void finish(const PreprocessConfig& c, std::vector<float>& m, int w, int h, std::vector<float>& out) {
  fill_holes(c.fill, w, h, c.max_fill_passes, m);
  const float clip = static_cast<float>(c.clip);
  // clip and normalise; what is still a hole reads as the clip value (no return)
  for (float& v : m) v = (v > 0 ? std::min(v, clip) : clip) / clip;
  if (w == c.out_width && h == c.out_height) {
    out = std::move(m);
    return;
  }
  // resize: bilinear at the output pixel centres
  out.resize(static_cast<size_t>(c.out_width) * c.out_height);
  const double sx = static_cast<double>(w) / c.out_width, sy = static_cast<double>(h) / c.out_height;
  for (int y = 0; y < c.out_height; ++y) {
    const double fy = std::clamp((y + 0.5) * sy - 0.5, 0.0, h - 1.0);
    const int y0 = static_cast<int>(fy), y1 = std::min(y0 + 1, h - 1);
    const double ty = fy - y0;
    for (int x = 0; x < c.out_width; ++x) {
      const double fx = std::clamp((x + 0.5) * sx - 0.5, 0.0, w - 1.0);
      const int x0 = static_cast<int>(fx), x1 = std::min(x0 + 1, w - 1);
      const double tx = fx - x0;
      const double v = (1 - ty) * ((1 - tx) * m[y0 * w + x0] + tx * m[y0 * w + x1]) +
                       ty * ((1 - tx) * m[y1 * w + x0] + tx * m[y1 * w + x1]);
      out[static_cast<size_t>(y) * c.out_width + x] = static_cast<float>(v);
    }
  }
}

}  // namespace

void preprocess_depth(const PreprocessConfig& c, const float* metres, int w, int h, std::vector<float>& out) {
  require(w > 0 && h > 0, "preprocess_depth", "image sizes must be positive");
  std::vector<float> m(metres, metres + static_cast<size_t>(w) * h);
  for (float& v : m) {
    if (!std::isfinite(v) || v < 0) v = 0;
  }
  finish(c, m, w, h, out);
}

void preprocess_depth(const PreprocessConfig& c, const uint16_t* raw, int w, int h, std::vector<float>& out) {
  require(w > 0 && h > 0, "preprocess_depth", "image sizes must be positive");
  std::vector<float> m(static_cast<size_t>(w) * h);
  for (size_t i = 0; i < m.size(); ++i) m[i] = static_cast<float>(raw[i] * c.depth_unit);
  finish(c, m, w, h, out);
}

DepthFrameFormat depth_frame_format(const std::string& name, const std::string& where) {
  if (name == "u16") return DepthFrameFormat::kU16;
  if (name == "f32") return DepthFrameFormat::kF32;
  throw UsageError(fmt::format("{}: '{}' is not a depth frame format (expected u16 or f32)", where, name));
}

void preprocess_depth_frame(const PreprocessConfig& c, const std::string& bytes, int w, int h, DepthFrameFormat format,
                            const std::string& origin, std::vector<float>& out) {
  if (w <= 0 || h <= 0) throw UsageError(fmt::format("{}: the frame's width and height must be positive", origin));
  const size_t px = static_cast<size_t>(w) * static_cast<size_t>(h);
  const size_t each = format == DepthFrameFormat::kU16 ? 2 : 4;
  if (bytes.size() / each != px || bytes.size() % each != 0) {
    throw Error(fmt::format("{}: expected {} x {} {} pixels ({} bytes), the file has {} bytes", origin, w, h,
                            format == DepthFrameFormat::kU16 ? "u16" : "f32", px * each, bytes.size()));
  }
  if (format == DepthFrameFormat::kU16) {
    std::vector<uint16_t> raw(px);
    std::memcpy(raw.data(), bytes.data(), bytes.size());
    preprocess_depth(c, raw.data(), w, h, out);
  } else {
    std::vector<float> raw(px);
    std::memcpy(raw.data(), bytes.data(), bytes.size());
    preprocess_depth(c, raw.data(), w, h, out);
  }
}

}  // namespace hipan
