// depth preprocessing, one code path for the simulator and the robot (paper
// §IV-D, §V-D): metres -> clip -> hole filling -> normalise to [0, 1] ->
// resize to the policy's input. a realsense gives 16-bit depth units (mm by
// default) with 0 meaning invalid; the simulator gives float metres with no
// holes, for which this is exactly clip-and-normalise.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "hipan/core/config.h"

namespace hipan {

enum class HoleFill { kNone, kNearest, kFarthest };

struct PreprocessConfig {
  double clip{4.0};             // m (paper §IV-D)
  double depth_unit{0.001};     // m per raw unit for 16-bit input (realsense default: mm)
  HoleFill fill{HoleFill::kNearest};  // realsense hole filling: nearest or farthest valid neighbour
  int max_fill_passes{64};      // holes wider than this many pixels read the clip value
  int out_width{320}, out_height{180};

  static PreprocessConfig from_config(const ConfigReader& c);
};

/// Metres (H x W), invalid = 0 or not finite, to the normalised policy image
/// (out_height x out_width) in out.
void preprocess_depth(const PreprocessConfig& config, const float* metres, int width, int height,
                      std::vector<float>& out);
/// The same from raw 16-bit depth units.
void preprocess_depth(const PreprocessConfig& config, const uint16_t* raw, int width, int height,
                      std::vector<float>& out);

/// A raw depth frame as a file holds it: width x height pixels, row-major, little-endian, either
/// 16-bit depth units (a realsense's z16, format "u16") or float32 metres ("f32").
enum class DepthFrameFormat { kU16, kF32 };
DepthFrameFormat depth_frame_format(const std::string& name, const std::string& where);
/// Checks the frame's size against its shape (errors name `origin`) and preprocesses it.
void preprocess_depth_frame(const PreprocessConfig& config, const std::string& bytes, int width, int height,
                            DepthFrameFormat format, const std::string& origin, std::vector<float>& out);

/// Fills invalid pixels (<= 0) from their valid 8-neighbours, pass by pass.
void fill_holes(HoleFill mode, int width, int height, int max_passes, std::vector<float>& metres);

}  // namespace hipan
