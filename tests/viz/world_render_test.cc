#include "hipan/viz/world_render.h"

#include <cairo.h>
#include <gtest/gtest.h>

#include "../test_worlds.h"
#include "../test_dirs.h"

namespace hipan {

TEST(WorldRender, DrawsBoxesWhereTheyAre) {
  World w = make_flat_world({10, 10});
  w.boxes.push_back(testing::make_box(BoxKind::kWall, 2.5, 5.0, -0.05, 1.0, 0.5, 2.0));
  w.boxes.push_back(testing::make_box(BoxKind::kFloating, 7.5, 5.0, 0.25, 0.8, 1.0, 1.0));
  PlannedPath path;
  path.found = true;
  path.points = {{1, 1}, {9, 1}};
  path.segments = {PathSegment{}};
  path.length = 8;
  RenderOptions o;
  o.paths = {&path};
  const testing::TempDir dir("render");
  const auto out = dir / "world.png";
  render_world_png(w, o, out);
  cairo_surface_t* img = cairo_image_surface_create_from_png(out.c_str());
  ASSERT_EQ(cairo_surface_status(img), CAIRO_STATUS_SUCCESS);
  EXPECT_GE(cairo_image_surface_get_width(img), 1000);
  EXPECT_GE(cairo_image_surface_get_height(img), 1000);
  const unsigned char* data = cairo_image_surface_get_data(img);
  const int stride = cairo_image_surface_get_stride(img);
  // map: 1000 px over 10 m, 40 px margin, 20 px title; world (x, y) -> (40 + 100x, 60 + 100(10-y))
  auto pixel = [&](double x, double y) {
    const int px = static_cast<int>(40 + 100 * x), py = static_cast<int>(60 + 100 * (10 - y));
    const unsigned char* p = data + py * stride + 4 * px;
    return std::array<int, 3>{p[2], p[1], p[0]};
  };
  const auto wall = pixel(2.5, 6.0);
  EXPECT_LT(wall[0] + wall[1] + wall[2], 200);  // dark wall
  const auto ground = pixel(5.0, 8.0);
  EXPECT_GT(ground[0] + ground[1] + ground[2], 600);  // light ground
  const auto path_px = pixel(5.0, 1.0);
  EXPECT_GT(path_px[2], path_px[0] + 100);  // blue path
  cairo_surface_destroy(img);
}

}  // namespace hipan
