#include "hipan/world/world_io.h"

#include <cmath>
#include <nlohmann/json.hpp>

#include "hipan/core/error.h"
#include "hipan/core/files.h"
#include "hipan/core/json_fields.h"

namespace hipan {

using nlohmann::json;

json world_to_json(const World& w) {
  json boxes = json::array();
  for (const Box& b : w.boxes) {
    boxes.push_back({{"kind", box_kind_name(b.kind)},
                     {"center", {b.center.x(), b.center.y(), b.center.z()}},
                     {"half_extents", {b.half_extents.x(), b.half_extents.y(), b.half_extents.z()}},
                     {"yaw", b.yaw}});
  }
  return {{"format", kWorldFormat},
          {"family", w.family},
          {"seed", w.seed},
          {"attempt", w.attempt},
          {"size", {w.size.x(), w.size.y()}},
          {"heightfield",
           {{"resolution", w.ground.resolution},
            {"nx", w.ground.nx},
            {"ny", w.ground.ny},
            {"heights", w.ground.heights}}},
          {"boxes", boxes}};
}


World world_from_json(const json& j, const std::string& origin) {
  const JsonFields r{origin};
  if (!j.is_object()) throw Error(origin + ": expected a JSON object (a hipan world)");
  const json& format = r.get(j, "format", "format");
  if (!format.is_string() || format.get<std::string>() != kWorldFormat) {
    r.fail("format", std::string("\"") + kWorldFormat + "\"");
  }
  World w;
  w.family = r.string(r.get(j, "family", "family"), "family");
  w.seed = r.seed(r.get(j, "seed", "seed"), "seed");
  if (j.contains("attempt")) {  // worlds written before issue #44 have none: the first draw
    const json& a = j.at("attempt");
    if (!a.is_number_integer() || a.get<int64_t>() < 0 || a.get<int64_t>() > 1000) {
      r.fail("attempt", "the placement's draw, an integer in [0, 1000]");
    }
    w.attempt = a.get<int>();
  }
  const auto size = r.numbers(r.get(j, "size", "size"), 2, "size");
  if (!(size[0] > 0 && size[1] > 0)) r.fail("size", "two positive numbers [x, y] in metres");
  w.size = {size[0], size[1]};

  const json& hf = r.get(j, "heightfield", "heightfield");
  w.ground.resolution = r.number(r.get(hf, "resolution", "heightfield.resolution"),
                                 "heightfield.resolution");
  if (!(w.ground.resolution > 0)) r.fail("heightfield.resolution", "a positive number (metres)");
  w.ground.nx = r.positive_int(r.get(hf, "nx", "heightfield.nx"), "heightfield.nx");
  w.ground.ny = r.positive_int(r.get(hf, "ny", "heightfield.ny"), "heightfield.ny");
  const json& heights = r.get(hf, "heights", "heightfield.heights");
  const size_t n = static_cast<size_t>(w.ground.nx) * w.ground.ny;
  if (!heights.is_array() || heights.size() != n) {
    r.fail("heightfield.heights", "nx*ny = " + std::to_string(n) + " numbers, row-major");
  }
  w.ground.heights.resize(n);
  for (size_t i = 0; i < n; ++i) {
    w.ground.heights[i] = static_cast<float>(r.number(heights[i], "heightfield.heights"));
  }

  const json& boxes = r.get(j, "boxes", "boxes");
  if (!boxes.is_array()) r.fail("boxes", "a list of boxes");
  for (size_t i = 0; i < boxes.size(); ++i) {
    const std::string f = "boxes[" + std::to_string(i) + "]";
    const json& b = boxes[i];
    Box box;
    const json& kind = r.get(b, "kind", f + ".kind");
    if (!kind.is_string() || !parse_box_kind(kind.get<std::string>(), &box.kind)) {
      r.fail(f + ".kind", "one of wall, table, floating, block, tile");
    }
    const auto c = r.numbers(r.get(b, "center", f + ".center"), 3, f + ".center");
    const auto h = r.numbers(r.get(b, "half_extents", f + ".half_extents"), 3, f + ".half_extents");
    if (!(h[0] > 0 && h[1] > 0 && h[2] > 0)) r.fail(f + ".half_extents", "3 positive numbers");
    box.center = {c[0], c[1], c[2]};
    box.half_extents = {h[0], h[1], h[2]};
    box.yaw = b.contains("yaw") ? r.number(b.at("yaw"), f + ".yaw") : 0.0;
    w.boxes.push_back(box);
  }
  return w;
}

World load_world(const std::filesystem::path& path) {
  return world_from_json(read_json(path), path.string());
}

void save_world(const World& world, const std::filesystem::path& path) {
  // one line per box keeps the file readable and diffable
  const json j = world_to_json(world);
  std::string out = "{\n";
  const char* keys[] = {"format", "family", "seed", "attempt", "size", "heightfield"};
  for (const char* k : keys) out += " \"" + std::string(k) + "\": " + j.at(k).dump() + ",\n";
  out += " \"boxes\": [";
  const json& boxes = j.at("boxes");
  for (size_t i = 0; i < boxes.size(); ++i) {
    out += (i == 0 ? "\n  " : ",\n  ") + boxes[i].dump();
  }
  out += boxes.empty() ? "]\n}\n" : "\n ]\n}\n";
  write_file_atomic(path, out);
}

}  // namespace hipan
