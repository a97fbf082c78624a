// one yaml (configs/sense.yaml) for what the robot senses: the camera, the
// training augmentation, the real-sensor preprocessing and the local maps.
#pragma once

#include <filesystem>

#include "hipan/sense/augment.h"
#include "hipan/sense/camera.h"
#include "hipan/sense/local_maps.h"
#include "hipan/sense/preprocess.h"

namespace hipan {

struct SenseConfig {
  CameraConfig camera;
  AugmentConfig augment;
  PreprocessConfig preprocess;
  LocalMapsConfig maps;

  static SenseConfig from_config(const ConfigReader& c);
  /// Loads a file; an empty path gives the defaults of configs/sense.yaml's shape (in code).
  static SenseConfig load(const std::filesystem::path& path);
};

}  // namespace hipan
