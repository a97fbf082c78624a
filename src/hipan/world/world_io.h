// world files: json, format "hipan-world/1" (docs/world-format.md).
#pragma once

#include <filesystem>
#include <nlohmann/json_fwd.hpp>

#include "hipan/world/world.h"

namespace hipan {

inline constexpr const char* kWorldFormat = "hipan-world/1";

nlohmann::json world_to_json(const World& world);
/// Validates every field; errors name `origin`, the field and the expected form.
World world_from_json(const nlohmann::json& j, const std::string& origin);

World load_world(const std::filesystem::path& path);
/// Writes atomically; the same world always gives the same bytes.
void save_world(const World& world, const std::filesystem::path& path);

}  // namespace hipan
