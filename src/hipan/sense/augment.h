// depth augmentation for training (paper §IV-D): random erasing, gaussian
// blur, additive gaussian noise, and a per-episode camera pose offset. all
// draws come from the caller's seeded stream.
#pragma once

#include "hipan/core/config.h"
#include "hipan/core/rng.h"
#include "hipan/core/math.h"

namespace hipan {

struct AugmentConfig {
  // random erasing (Zhong et al. 2020): rectangles set to a value
  double erase_prob{0.5};            // chance per image that erasing happens at all
  int erase_max_count{3};            // 1..max rectangles when it does
  std::array<double, 2> erase_area{0.01, 0.06};  // share of the image per rectangle
  std::array<double, 2> erase_aspect{0.3, 3.3};  // width / height
  double erase_value{0.0};           // normalised depth written into the rectangle (0 = near/invalid)
  // gaussian blur
  double blur_prob{0.3};
  std::array<double, 2> blur_sigma{0.5, 1.5};  // px
  // additive gaussian noise on the normalised image
  double noise_std{0.01};
  // camera pose randomisation, drawn per episode (paper §IV-D)
  double mount_offset{0.05};       // m: each axis ~ U(-a, a)
  double pitch_offset_deg{2.5};    // deg: ~ U(-a, a)

  static AugmentConfig from_config(const ConfigReader& c);
};

/// A per-episode camera mount offset.
struct CameraJitter {
  Vec3 offset{Vec3::Zero()};
  double pitch{0};
};

CameraJitter draw_camera_jitter(const AugmentConfig& config, Rng& rng);

/// Augments a normalised depth image (H x W, values in [0, 1]) in place;
/// the result stays in [0, 1].
void augment_depth(const AugmentConfig& config, int width, int height, float* image, Rng& rng);

/// Separable gaussian blur in place (clamped borders).
void gaussian_blur(int width, int height, double sigma, float* image);

}  // namespace hipan
