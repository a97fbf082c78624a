#include "hipan/core/files.h"

#include <unistd.h>

#include <cstdio>
#include <fstream>
#include <nlohmann/json.hpp>
#include <sstream>

#include "hipan/core/error.h"

namespace hipan {

namespace fs = std::filesystem;

std::string read_file(const fs::path& path) {
  std::error_code ec;
  if (!fs::exists(path, ec)) throw Error(path.string() + ": no such file");
  if (fs::is_directory(path, ec)) throw Error(path.string() + ": is a directory, expected a file");
  std::ifstream in(path, std::ios::binary);
  if (!in) throw Error(path.string() + ": cannot open for reading");
  std::ostringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

std::string file_digest(const fs::path& path) {
  uint64_t h = 14695981039346656037ull;
  for (const char c : read_file(path)) {
    h ^= static_cast<unsigned char>(c);
    h *= 1099511628211ull;
  }
  char hex[17];
  std::snprintf(hex, sizeof hex, "%016llx", static_cast<unsigned long long>(h));
  return hex;
}

fs::path temp_path_for(const fs::path& path) {
  std::error_code ec;
  const fs::path parent = path.has_parent_path() ? path.parent_path() : fs::path(".");
  fs::create_directories(parent, ec);
  if (ec) throw Error(path.string() + ": cannot create directory " + parent.string());
  return parent / ("." + path.filename().string() + ".tmp." + std::to_string(getpid()));
}

void commit_temp_file(const fs::path& tmp, const fs::path& path) {
  std::error_code ec;
  fs::rename(tmp, path, ec);
  if (ec) {
    fs::remove(tmp, ec);
    throw Error(path.string() + ": cannot move the finished file into place");
  }
}

FolderTransaction::FolderTransaction(fs::path target)
    : target_(std::move(target)), tmp_(target_.string() + ".tmp-" + std::to_string(getpid())) {
  fs::remove_all(tmp_);
  fs::create_directories(tmp_);
}

FolderTransaction::~FolderTransaction() {
  std::error_code ec;
  if (!done_) fs::remove_all(tmp_, ec);
}

void FolderTransaction::commit() {
  const fs::path old = target_.string() + ".old-" + std::to_string(getpid());
  std::error_code ec;
  fs::remove_all(old, ec);
  if (fs::exists(target_)) fs::rename(target_, old);
  fs::rename(tmp_, target_, ec);
  if (ec) {
    if (fs::exists(old)) fs::rename(old, target_, ec);
    throw Error(target_.string() + ": cannot move the finished folder into place");
  }
  done_ = true;
  fs::remove_all(old, ec);
}

void write_file_atomic(const fs::path& path, const std::string& content) {
  const fs::path tmp = temp_path_for(path);
  {
    std::ofstream out(tmp, std::ios::binary | std::ios::trunc);
    if (!out) throw Error(path.string() + ": cannot open for writing");
    out.write(content.data(), static_cast<std::streamsize>(content.size()));
    out.flush();
    if (!out) {
      std::error_code ec;
      fs::remove(tmp, ec);
      throw Error(path.string() + ": write failed");
    }
  }
  commit_temp_file(tmp, path);
}

nlohmann::json read_json(const fs::path& path) { return parse_json(read_file(path), path.string()); }

nlohmann::json parse_json(const std::string& text, const std::string& origin) {
  try {
    return nlohmann::json::parse(text);
  } catch (const nlohmann::json::parse_error& e) {
    throw Error(origin + ": malformed JSON at byte " + std::to_string(e.byte) + " (expected a JSON document)");
  } catch (const nlohmann::json::exception& e) {
    // a number too large for any json number type (fuzzing found it: the parser throws out_of_range)
    throw Error(origin + ": malformed JSON (" + e.what() + ")");
  }
}

void write_json_atomic(const fs::path& path, const nlohmann::json& j, int indent) {
  write_file_atomic(path, j.dump(indent) + "\n");
}

void require_writable_output(const fs::path& path) {
  std::error_code ec;
  const fs::path parent = path.has_parent_path() ? path.parent_path() : fs::path(".");
  fs::create_directories(parent, ec);
  if (ec || !fs::is_directory(parent) || access(parent.c_str(), W_OK) != 0) {
    throw UsageError(path.string() + ": output directory " + parent.string() + " is not writable");
  }
}

}  // namespace hipan
