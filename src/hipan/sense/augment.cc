#include "hipan/sense/augment.h"

#include <algorithm>
#include <cmath>
#include <vector>

namespace hipan {

AugmentConfig AugmentConfig::from_config(const ConfigReader& c) {
  AugmentConfig a;
  a.erase_prob = c.get_nonnegative("erase_prob", a.erase_prob);
  a.erase_max_count = static_cast<int>(c.get_int("erase_max_count", a.erase_max_count));
  a.erase_area = c.get_range("erase_area", a.erase_area);
  a.erase_aspect = c.get_range("erase_aspect", a.erase_aspect);
  a.erase_value = c.get_double("erase_value", a.erase_value);
  a.blur_prob = c.get_nonnegative("blur_prob", a.blur_prob);
  a.blur_sigma = c.get_range("blur_sigma", a.blur_sigma);
  a.noise_std = c.get_nonnegative("noise_std", a.noise_std);
  a.mount_offset = c.get_nonnegative("mount_offset", a.mount_offset);
  a.pitch_offset_deg = c.get_nonnegative("pitch_offset_deg", a.pitch_offset_deg);
  if (a.erase_prob > 1 || a.blur_prob > 1) c.fail("erase_prob", "probabilities in [0, 1]");
  if (a.erase_max_count < 0) c.fail("erase_max_count", "a non-negative count");
  if (a.erase_aspect[0] <= 0 || a.erase_area[0] < 0 || a.erase_area[1] > 1) {
    c.fail("erase_area", "areas in [0, 1] and positive aspect ratios");
  }
  return a;
}

CameraJitter draw_camera_jitter(const AugmentConfig& c, Rng& rng) {
  CameraJitter j;
  for (int k = 0; k < 3; ++k) j.offset[k] = rng.uniform(-c.mount_offset, c.mount_offset);
  j.pitch = deg_to_rad(rng.uniform(-c.pitch_offset_deg, c.pitch_offset_deg));
  return j;
}

void gaussian_blur(int w, int h, double sigma, float* img) {
  if (sigma <= 0) return;
  const int r = std::max(1, static_cast<int>(std::ceil(3 * sigma)));
  std::vector<float> k(2 * r + 1);
  double sum = 0;
  for (int i = -r; i <= r; ++i) sum += k[i + r] = static_cast<float>(std::exp(-0.5 * i * i / (sigma * sigma)));
  for (auto& x : k) x = static_cast<float>(x / sum);
  std::vector<float> tmp(static_cast<size_t>(w) * h);
  for (int y = 0; y < h; ++y) {
    for (int x = 0; x < w; ++x) {
      float acc = 0;
      for (int i = -r; i <= r; ++i) acc += k[i + r] * img[y * w + std::clamp(x + i, 0, w - 1)];
      tmp[y * w + x] = acc;
    }
  }
  for (int y = 0; y < h; ++y) {
    for (int x = 0; x < w; ++x) {
      float acc = 0;
      for (int i = -r; i <= r; ++i) acc += k[i + r] * tmp[std::clamp(y + i, 0, h - 1) * w + x];
      img[y * w + x] = acc;
    }
  }
}

void augment_depth(const AugmentConfig& c, int w, int h, float* img, Rng& rng) {
  // blur first, then erase (sharp-edged holes, as a sensor drops them), then noise
  if (rng.bernoulli(c.blur_prob)) gaussian_blur(w, h, rng.uniform(c.blur_sigma[0], c.blur_sigma[1]), img);
  if (c.erase_max_count > 0 && rng.bernoulli(c.erase_prob)) {
    const int count = static_cast<int>(rng.uniform_int(1, c.erase_max_count));
    for (int k = 0; k < count; ++k) {
      const double area = rng.uniform(c.erase_area[0], c.erase_area[1]) * w * h;
      const double aspect = std::exp(rng.uniform(std::log(c.erase_aspect[0]), std::log(c.erase_aspect[1])));
      const int rw = std::clamp(static_cast<int>(std::round(std::sqrt(area * aspect))), 1, w);
      const int rh = std::clamp(static_cast<int>(std::round(std::sqrt(area / aspect))), 1, h);
      const int x0 = static_cast<int>(rng.uniform_int(0, w - rw)), y0 = static_cast<int>(rng.uniform_int(0, h - rh));
      for (int y = y0; y < y0 + rh; ++y) {
        std::fill(img + y * w + x0, img + y * w + x0 + rw, static_cast<float>(c.erase_value));
      }
    }
  }
  if (c.noise_std > 0) {
    const size_t n = static_cast<size_t>(w) * h;
    for (size_t i = 0; i < n; ++i) {
      img[i] = std::clamp(img[i] + static_cast<float>(c.noise_std * rng.normal()), 0.0f, 1.0f);
    }
  }
}

}  // namespace hipan
