// the safetensors format (huggingface): an 8-byte little-endian header
// length, a json header {name: {dtype, shape, data_offsets}, "__metadata__":
// {string: string}}, then the raw little-endian tensor bytes. only F32 here.
// torch-free, so deployment code can read policies without libtorch.
#pragma once

#include <cstdint>
#include <filesystem>
#include <map>
#include <string>
#include <vector>

namespace hipan {

struct NamedTensor {
  std::string name;
  std::vector<int64_t> shape;
  std::vector<float> data;
  int64_t numel() const;
};

struct SafetensorsFile {
  std::vector<NamedTensor> tensors;  // in file order
  std::map<std::string, std::string> metadata;

  const NamedTensor& at(const std::string& name) const;
  bool has(const std::string& name) const;
};

/// Serialises to bytes (header padded with spaces to a multiple of 8).
std::string safetensors_bytes(const SafetensorsFile& file);
/// Writes atomically.
void save_safetensors(const SafetensorsFile& file, const std::filesystem::path& path);
/// Parses and validates: header length, json, dtypes, shapes against offsets,
/// offsets contiguous and inside the file. Errors name `origin`.
SafetensorsFile parse_safetensors(const std::string& bytes, const std::string& origin);
SafetensorsFile load_safetensors(const std::filesystem::path& path);

}  // namespace hipan
