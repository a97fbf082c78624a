// hipan sense depth | maps | preprocess
#include <fmt/format.h>

#include <cstring>
#include <iostream>

#include "commands.h"
#include "hipan/core/error.h"
#include "hipan/core/files.h"
#include "hipan/core/rng.h"
#include "hipan/sense/depth_renderer.h"
#include "hipan/sense/sense_config.h"
#include "hipan/viz/sense_render.h"
#include "hipan/world/family.h"
#include "hipan/world/maps.h"
#include "hipan/world/world_io.h"

namespace hipan::cli {

namespace {

struct SenseArgs {
  std::string world, base, out, raw, raw3d, raw25d, config;
  int64_t augment{-1};
  int scale{1};
};

SenseConfig sense_config(const std::string& path) {
  return SenseConfig::load(path.empty() ? config_dir() / "sense.yaml" : std::filesystem::path(path));
}

// the base pose, refused when it is not finite or lies outside the world
BasePose checked_pose(const SenseArgs& a, const World& w) {
  const BasePose b = parse_base_pose(a.base, "--base");
  if (!w.inside(b.position.x(), b.position.y())) {
    throw UsageError(fmt::format("--base: ({}, {}) is outside the map [0, {}] x [0, {}]", b.position.x(),
                                 b.position.y(), w.size.x(), w.size.y()));
  }
  return b;
}

void write_floats(const std::string& path, const std::vector<float>& v) {
  // little-endian float32, as x86 stores them
  std::string bytes(v.size() * sizeof(float), '\0');
  std::memcpy(bytes.data(), v.data(), bytes.size());
  write_file_atomic(path, bytes);
}

// what both commands start from: a checked pose in a loaded world, and the sense config
struct SenseInputs {
  SenseConfig cfg;
  World world;
  BasePose base;
};

SenseInputs load_inputs(const SenseArgs& a) {
  parse_base_pose(a.base, "--base");  // a malformed pose is refused before any file is read
  require_writable_output(a.out);
  SenseInputs in{sense_config(a.config), load_world(a.world), {}};
  in.base = checked_pose(a, in.world);
  return in;
}

void run_depth(const SenseArgs& a) {
  const auto [cfg, w, base] = load_inputs(a);
  Rng rng(static_cast<uint64_t>(std::max<int64_t>(a.augment, 0)), 11);
  CameraJitter jitter;
  if (a.augment >= 0) jitter = draw_camera_jitter(cfg.augment, rng);
  const DepthRenderer renderer(w, cfg.camera);
  std::vector<float> metres(renderer.pixels());
  renderer.render(camera_pose(cfg.camera, base, jitter.offset, jitter.pitch), metres.data());
  std::vector<float> image;
  preprocess_depth(cfg.preprocess, metres.data(), cfg.camera.width, cfg.camera.height, image);
  if (a.augment >= 0) augment_depth(cfg.augment, cfg.preprocess.out_width, cfg.preprocess.out_height, image.data(), rng);
  write_depth_png(image.data(), cfg.preprocess.out_width, cfg.preprocess.out_height, a.out, a.scale);
  if (!a.raw.empty()) write_floats(a.raw, metres);
  double near = 1e9;
  for (float d : metres) near = std::min(near, static_cast<double>(d));
  std::cout << fmt::format("{}: {} x {} depth, nearest {:.3f} m{}\n", a.out, cfg.camera.width, cfg.camera.height,
                           near, a.augment >= 0 ? fmt::format(", augmented (seed {})", a.augment) : "");
}

void run_maps(const SenseArgs& a) {
  const auto [cfg, w, base] = load_inputs(a);
  const WorldMaps maps = WorldMaps::build(w);
  std::vector<float> m3(cfg.maps.map3d_size()), m25(cfg.maps.map25d_size());
  crop_local_maps(maps, cfg.maps, {base.position.x(), base.position.y(), base.yaw}, m3.data(), m25.data());
  write_local_maps_png(cfg.maps, m3.data(), m25.data(),
                       fmt::format("local maps at ({:.2f}, {:.2f}), yaw {:.2f} rad", base.position.x(),
                                   base.position.y(), base.yaw),
                       a.out);
  if (!a.raw3d.empty()) write_floats(a.raw3d, m3);
  if (!a.raw25d.empty()) write_floats(a.raw25d, m25);
  std::cout << a.out << "\n";
}

struct PreprocessArgs {
  std::string raw, format{"u16"}, out, config;
  int width{0}, height{0};
};

void run_preprocess(const PreprocessArgs& a) {
  require_writable_output(a.out);
  const SenseConfig cfg = sense_config(a.config);
  const DepthFrameFormat format = depth_frame_format(a.format, "--format");
  std::vector<float> image;
  preprocess_depth_frame(cfg.preprocess, read_file(a.raw), a.width, a.height, format, a.raw, image);
  write_depth_png(image.data(), cfg.preprocess.out_width, cfg.preprocess.out_height, a.out);
  std::cout << fmt::format("{}: {} x {} policy image\n", a.out, cfg.preprocess.out_width, cfg.preprocess.out_height);
}

}  // namespace

void add_sense_commands(CLI::App& app, Action& action) {
  CLI::App* sense = app.add_subcommand("sense", "what the robot senses: depth images and local maps");
  sense->require_subcommand(1);

  auto* depth = sense->add_subcommand("depth", "render the depth camera at a base pose");
  auto da = std::make_shared<SenseArgs>();
  depth->add_option("world", da->world, "world file")->required();
  depth->add_option("--base", da->base, "trunk pose x,y,z,roll,pitch,yaw (world frame, m and rad)")->required();
  depth->add_option("--out", da->out, "normalised depth as a greyscale png")->required();
  depth->add_option("--raw", da->raw, "also write float32 metres, row-major H x W");
  depth->add_option("--augment", da->augment, "apply the training augmentation with this seed")
      ->check(CLI::NonNegativeNumber);
  depth->add_option("--scale", da->scale, "enlarge the png by this factor")->check(CLI::Range(1, 8));
  depth->add_option("--config", da->config, "sense yaml (default configs/sense.yaml)");
  depth->callback([&action, da] { action = [da] { run_depth(*da); }; });

  auto* maps = sense->add_subcommand("maps", "crop the privileged local maps at a base pose");
  auto ma = std::make_shared<SenseArgs>();
  maps->add_option("world", ma->world, "world file")->required();
  maps->add_option("--base", ma->base, "trunk pose x,y,z,roll,pitch,yaw")->required();
  maps->add_option("--out", ma->out, "png of both crops")->required();
  maps->add_option("--raw-3d", ma->raw3d, "also write M_3D as float32 (14 x 11 x 11, x-major)");
  maps->add_option("--raw-25d", ma->raw25d, "also write M_2.5D as float32 (31 x 21, x-major)");
  maps->add_option("--config", ma->config, "sense yaml (default configs/sense.yaml)");
  maps->callback([&action, ma] { action = [ma] { run_maps(*ma); }; });

  auto* pre = sense->add_subcommand("preprocess", "turn a raw sensor depth image into the policy image");
  auto pa = std::make_shared<PreprocessArgs>();
  pre->add_option("raw", pa->raw, "raw image file, row-major, little-endian")->required();
  pre->add_option("--width", pa->width, "raw width in pixels")->required()->check(CLI::PositiveNumber);
  pre->add_option("--height", pa->height, "raw height in pixels")->required()->check(CLI::PositiveNumber);
  pre->add_option("--format", pa->format, "u16 (depth units, 0 = invalid) or f32 (metres)")
      ->check(CLI::IsMember({"u16", "f32"}));
  pre->add_option("--out", pa->out, "the policy image as a greyscale png")->required();
  pre->add_option("--config", pa->config, "sense yaml (default configs/sense.yaml)");
  pre->callback([&action, pa] { action = [pa] { run_preprocess(*pa); }; });
}

}  // namespace hipan::cli
