// raw depth frames (a realsense's z16, or float32 metres, as `hipan sense preprocess` reads them):
// the input's first bytes choose the frame's shape, format and preprocessing, the rest is the
// frame. what is accepted must give the policy's image, every value in [0, 1].
#include <cmath>
#include <vector>

#include "fuzz_input.h"
#include "hipan/sense/preprocess.h"

using namespace hipan;

HIPAN_FUZZ_TARGET(depth_frame) {
  if (size < 6) return 0;
  PreprocessConfig c;
  const int width = data[0] % 65, height = data[1] % 65;  // 0 is a refused shape, kept in
  const DepthFrameFormat format = data[2] & 1 ? DepthFrameFormat::kF32 : DepthFrameFormat::kU16;
  c.fill = static_cast<HoleFill>((data[2] >> 1) % 3);
  c.out_width = 1 + data[3] % 48;
  c.out_height = 1 + data[4] % 48;
  c.max_fill_passes = data[5] % 70;
  c.clip = 0.5 + (data[5] >> 4);
  std::vector<float> out;
  if (!fuzz::accepts([&] { preprocess_depth_frame(c, fuzz::text(data + 6, size - 6), width, height, format, "fuzz.raw", out); })) {
    return 0;
  }
  if (out.size() != static_cast<size_t>(c.out_width) * c.out_height) fuzz::finding("the policy image has the wrong size");
  for (const float v : out) {
    if (!(v >= 0.0f && v <= 1.0f)) fuzz::finding("a policy image value outside [0, 1]");
  }
  return 0;
}
