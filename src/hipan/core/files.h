// file i/o: whole-file reads with clear errors, and atomic writes (temporary
// file in the same directory, then rename), so no half-written output survives.
#pragma once

#include <filesystem>
#include <nlohmann/json_fwd.hpp>
#include <string>

namespace hipan {

/// Reads a whole file; throws Error naming the file when it cannot.
std::string read_file(const std::filesystem::path& path);
/// A file's content digest (64-bit FNV-1a, 16 hex digits): to tell whether a file a run read has
/// changed since, not a cryptographic hash.
std::string file_digest(const std::filesystem::path& path);

/// A temporary path next to `path` (same directory, so a rename is atomic);
/// creates missing parent directories.
std::filesystem::path temp_path_for(const std::filesystem::path& path);
/// Moves a finished temporary file onto `path`; removes it and throws on failure.
void commit_temp_file(const std::filesystem::path& tmp, const std::filesystem::path& path);

/// A folder being written beside `target` (`target.tmp-PID`, emptied) and removed again unless
/// commit() moves it onto `target`: the old folder, if any, is renamed aside first and removed
/// last, so a kill at any moment leaves the old folder (maybe under `target.old-PID`) or the new
/// one, never a half-written folder under the real name.
class FolderTransaction {
 public:
  explicit FolderTransaction(std::filesystem::path target);
  ~FolderTransaction();
  FolderTransaction(const FolderTransaction&) = delete;
  FolderTransaction& operator=(const FolderTransaction&) = delete;
  const std::filesystem::path& path() const { return tmp_; }
  void commit();

 private:
  std::filesystem::path target_, tmp_;
  bool done_{false};
};

/// Writes content to path atomically; creates missing parent directories.
void write_file_atomic(const std::filesystem::path& path, const std::string& content);

/// Parses a JSON file; a syntax error names the file and the byte position.
nlohmann::json read_json(const std::filesystem::path& path);
/// The same from text; `origin` names it in the error.
nlohmann::json parse_json(const std::string& text, const std::string& origin);

/// Writes JSON atomically, with a trailing newline. indent < 0 writes one line.
void write_json_atomic(const std::filesystem::path& path, const nlohmann::json& j, int indent = 1);

/// Throws UsageError unless path's directory can be created and written.
void require_writable_output(const std::filesystem::path& path);

}  // namespace hipan
