#include "hipan/rl/safetensors.h"

#include <cstring>
#include <nlohmann/json.hpp>

#include "hipan/core/error.h"
#include "hipan/core/files.h"

namespace hipan {

using nlohmann::json;

int64_t NamedTensor::numel() const {
  int64_t n = 1;
  for (int64_t d : shape) n *= d;
  return n;
}

const NamedTensor& SafetensorsFile::at(const std::string& name) const {
  for (const auto& t : tensors) {
    if (t.name == name) return t;
  }
  throw Error("safetensors: no tensor named '" + name + "'");
}

bool SafetensorsFile::has(const std::string& name) const {
  for (const auto& t : tensors) {
    if (t.name == name) return true;
  }
  return false;
}

std::string safetensors_bytes(const SafetensorsFile& f) {
  // the header's key order is the json library's (sorted); the data follow in file order
  json header = json::object();
  size_t offset = 0;
  for (const auto& t : f.tensors) {
    if (t.numel() != static_cast<int64_t>(t.data.size())) {
      throw Error("safetensors: tensor '" + t.name + "' has " + std::to_string(t.data.size()) +
                  " values for its shape");
    }
    const size_t bytes = t.data.size() * sizeof(float);
    header[t.name] = {{"dtype", "F32"}, {"shape", t.shape}, {"data_offsets", {offset, offset + bytes}}};
    offset += bytes;
  }
  if (!f.metadata.empty()) header["__metadata__"] = f.metadata;
  std::string h = header.dump();
  while (h.size() % 8 != 0) h += ' ';
  std::string out(8, '\0');
  const uint64_t n = h.size();
  for (int i = 0; i < 8; ++i) out[i] = static_cast<char>((n >> (8 * i)) & 0xff);
  out += h;
  for (const auto& t : f.tensors) {
    out.append(reinterpret_cast<const char*>(t.data.data()), t.data.size() * sizeof(float));
  }
  return out;
}

void save_safetensors(const SafetensorsFile& f, const std::filesystem::path& path) {
  write_file_atomic(path, safetensors_bytes(f));
}

SafetensorsFile parse_safetensors(const std::string& bytes, const std::string& origin) {
  auto fail = [&](const std::string& what) { throw Error(origin + ": not a valid safetensors file: " + what); };
  if (bytes.size() < 8) fail("shorter than its 8-byte header length");
  uint64_t n = 0;
  for (int i = 0; i < 8; ++i) n |= static_cast<uint64_t>(static_cast<unsigned char>(bytes[i])) << (8 * i);
  if (n > bytes.size() - 8) fail("the header length " + std::to_string(n) + " runs past the end of the file");
  json header;
  try {
    header = json::parse(bytes.substr(8, n));
  } catch (const json::exception&) {  // parse_error, and out_of_range for a number no json type holds
    fail("the header is not json");
  }
  if (!header.is_object()) fail("the header is not a json object");
  const size_t data_size = bytes.size() - 8 - n;
  SafetensorsFile f;
  struct Span {
    size_t begin, end;
    std::string name;
  };
  std::vector<Span> spans;
  for (const auto& [name, v] : header.items()) {
    if (name == "__metadata__") {
      if (!v.is_object()) fail("__metadata__ is not an object");
      for (const auto& [k, s] : v.items()) {
        if (!s.is_string()) fail("__metadata__ value '" + k + "' is not a string");
        f.metadata[k] = s.get<std::string>();
      }
      continue;
    }
    if (!v.is_object() || !v.contains("dtype") || !v.contains("shape") || !v.contains("data_offsets")) {
      fail("tensor '" + name + "' lacks dtype, shape or data_offsets");
    }
    if (v["dtype"] != "F32") fail("tensor '" + name + "' has dtype " + v["dtype"].dump() + ", expected \"F32\"");
    NamedTensor t;
    t.name = name;
    for (const auto& d : v["shape"]) {
      if (!d.is_number_integer() || d.get<int64_t>() < 0) fail("tensor '" + name + "' has a bad shape");
      t.shape.push_back(d.get<int64_t>());
    }
    const auto& off = v["data_offsets"];
    if (!off.is_array() || off.size() != 2 || !off[0].is_number_unsigned() || !off[1].is_number_unsigned()) {
      fail("tensor '" + name + "' has bad data_offsets");
    }
    const size_t b = off[0].get<size_t>(), e = off[1].get<size_t>();
    if (b > e || e > data_size) fail("tensor '" + name + "' lies outside the data");
    if (e - b != static_cast<size_t>(t.numel()) * sizeof(float)) {
      fail("tensor '" + name + "' has " + std::to_string(e - b) + " bytes for its shape");
    }
    t.data.resize(t.numel());
    std::memcpy(t.data.data(), bytes.data() + 8 + n + b, e - b);
    spans.push_back({b, e, name});
    f.tensors.push_back(std::move(t));
  }
  // the data must be covered exactly, without holes or overlaps
  std::sort(spans.begin(), spans.end(), [](const Span& a, const Span& b) { return a.begin < b.begin; });
  size_t at = 0;
  for (const auto& s : spans) {
    if (s.begin != at) fail("the data of '" + s.name + "' does not follow the previous tensor");
    at = s.end;
  }
  if (at != data_size) fail("the file has " + std::to_string(data_size - at) + " bytes after the last tensor");
  // keep file order
  std::vector<NamedTensor> ordered;
  for (const auto& s : spans) {
    for (auto& t : f.tensors) {
      if (t.name == s.name) ordered.push_back(std::move(t));
    }
  }
  f.tensors = std::move(ordered);
  return f;
}

SafetensorsFile load_safetensors(const std::filesystem::path& path) {
  return parse_safetensors(read_file(path), path.string());
}

}  // namespace hipan
