// pictures of what the robot senses: the depth image, and the local maps.
#pragma once

#include <filesystem>

#include "hipan/sense/local_maps.h"

namespace hipan {

/// A normalised depth image (H x W, [0, 1]) as a greyscale png, near = black.
/// scale > 1 enlarges it.
void write_depth_png(const float* image, int width, int height, const std::filesystem::path& out,
                     int scale = 1);

/// Both crops side by side: M_2.5D as a heat map and M_3D as one panel per
/// height layer, with axes, the robot's place and a colour bar.
void write_local_maps_png(const LocalMapsConfig& config, const float* map3d, const float* map25d,
                          const std::string& title, const std::filesystem::path& out);

}  // namespace hipan
