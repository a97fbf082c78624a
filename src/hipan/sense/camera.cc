#include "hipan/sense/camera.h"

#include <cmath>
#include <sstream>
#include <vector>

#include "hipan/core/error.h"

namespace hipan {

double CameraConfig::fx() const { return 0.5 * width / std::tan(0.5 * deg_to_rad(hfov_deg)); }
double CameraConfig::fy() const { return 0.5 * height / std::tan(0.5 * deg_to_rad(vfov_deg)); }

CameraConfig CameraConfig::from_config(const ConfigReader& c) {
  CameraConfig cam;
  cam.width = static_cast<int>(c.get_int("width", cam.width));
  cam.height = static_cast<int>(c.get_int("height", cam.height));
  if (cam.width <= 0 || cam.height <= 0 || cam.width > 4096 || cam.height > 4096) {
    c.fail("width", "image sizes between 1 and 4096 pixels");
  }
  cam.hfov_deg = c.get_positive("hfov_deg", cam.hfov_deg);
  cam.vfov_deg = c.get_positive("vfov_deg", cam.vfov_deg);
  if (cam.hfov_deg >= 180 || cam.vfov_deg >= 180) c.fail("hfov_deg", "fields of view below 180 degrees");
  const auto pos = c.get_doubles("position", {cam.position.x(), cam.position.y(), cam.position.z()});
  if (pos.size() != 3) c.fail("position", "[x, y, z] in the body frame, metres");
  cam.position = {pos[0], pos[1], pos[2]};
  cam.pitch = c.get_double("pitch", cam.pitch);
  cam.clip = c.get_positive("clip", cam.clip);
  cam.near = c.get_positive("near", cam.near);
  return cam;
}

BasePose parse_base_pose(const std::string& text, const std::string& option) {
  std::vector<double> v;
  std::stringstream ss(text);
  std::string item;
  while (std::getline(ss, item, ',')) {
    try {
      size_t used = 0;
      v.push_back(std::stod(item, &used));
      if (used != item.size()) throw std::invalid_argument("trailing");
    } catch (const std::exception&) {
      throw UsageError(option + ": expected x,y,z,roll,pitch,yaw (metres, radians), got '" + text + "'");
    }
  }
  if (v.size() != 6) {
    throw UsageError(option + ": expected 6 numbers x,y,z,roll,pitch,yaw, got '" + text + "'");
  }
  for (double x : v) {
    if (!std::isfinite(x)) throw UsageError(option + ": every number must be finite, got '" + text + "'");
  }
  return {{v[0], v[1], v[2]}, v[3], v[4], v[5]};
}

CameraPose camera_pose(const CameraConfig& camera, const BasePose& base, const Vec3& mount_offset,
                       double pitch_offset) {
  const Mat3 r_wb = rotation_xyz(base.roll, base.pitch, base.yaw);
  CameraPose pose;
  pose.origin = base.position + r_wb * (camera.position + mount_offset);
  pose.rotation = r_wb * rotation_xyz(0.0, camera.pitch + pitch_offset, 0.0);
  return pose;
}

Vec3 pixel_ray(const CameraConfig& c, int u, int v) {
  return {1.0, -(u + 0.5 - 0.5 * c.width) / c.fx(), -(v + 0.5 - 0.5 * c.height) / c.fy()};
}

}  // namespace hipan
