// yaml config reading with errors that name the file, the field and the
// expected form. config structs keep their defaults in code; a yaml file
// overrides them field by field.
#pragma once

#include <yaml-cpp/yaml.h>

#include <array>
#include <filesystem>
#include <limits>
#include <map>
#include <memory>
#include <set>
#include <string>
#include <vector>

namespace hipan {

/// The configs/ directory: $HIPAN_CONFIG_DIR, else the source tree's. Defaults name their files
/// under it (configs/sim/sim.yaml); every such path is a config field that a run may override.
std::filesystem::path config_dir();
/// The repository's root beside configs/ (models/ lies there): config_dir()'s parent.
std::filesystem::path repository_dir();

/// A view of one yaml mapping, remembering which file and field it came from.
class ConfigReader {
 public:
  /// Loads a yaml file; a syntax error names the file and line. Every loaded file is remembered
  /// (loaded_files) so that a run can record what it read. A mapping with `base: FILE` (or
  /// `base: FILE:section.path`; FILE beside this one) starts as that file (or its section), and
  /// its own fields override the base's, mappings field by field: a config names what it shares
  /// and lists only what differs.
  static ConfigReader load(const std::filesystem::path& path);
  /// Every yaml file this process loaded so far, by path, with its text (the latest load of each).
  static std::vector<std::pair<std::string, std::string>> loaded_files();
  /// Re-running a recorded run (issue #23): from now on, load() of a path in `files` (path -> text,
  /// as loaded_files() gave them) reads the recorded text instead of the file, so the run sees
  /// the configuration it saw then. Paths not in it are read from disk.
  static void replay_inputs(const std::vector<std::pair<std::string, std::string>>& files);
  /// Whether load(path) would find the file: recorded by replay_inputs, or on disk.
  static bool exists(const std::filesystem::path& path);
  /// Parses yaml text; `origin` names it in errors.
  static ConfigReader parse(const std::string& text, const std::string& origin);
  /// load(path) with each KEY.PATH=VALUE of `sets` applied over it (the value read as yaml: 0.5,
  /// true, [1, 2]); a malformed one is a UsageError. Keys nobody reads are refused later by
  /// check_unknown, as in the file.
  static ConfigReader load_with_sets(const std::filesystem::path& path, const std::vector<std::string>& sets);

  ConfigReader(YAML::Node node, std::string file, std::string prefix);

  bool has(const std::string& key) const;
  /// Fails (naming the first missing key) unless every key is present: a table that must be whole.
  void require_fields(const std::vector<std::string>& keys, const std::string& expected) const;
  /// The sub-mapping `key`; an empty reader when absent.
  ConfigReader child(const std::string& key) const;
  /// Keys of this mapping, in file order.
  std::vector<std::string> keys() const;
  /// Elements of the sequence `key` as readers (each a mapping).
  std::vector<ConfigReader> list(const std::string& key) const;

  double get_double(const std::string& key, double fallback) const;
  double get_positive(const std::string& key, double fallback) const;
  double get_nonnegative(const std::string& key, double fallback) const;
  int64_t get_int(const std::string& key, int64_t fallback) const;
  bool get_bool(const std::string& key, bool fallback) const;
  std::string get_string(const std::string& key, const std::string& fallback) const;
  std::string require_string(const std::string& key) const;
  std::vector<std::string> get_strings(const std::string& key,
                                       const std::vector<std::string>& fallback) const;
  /// A [lo, hi] pair with lo <= hi.
  std::array<double, 2> get_range(const std::string& key, std::array<double, 2> fallback) const;
  std::vector<double> get_doubles(const std::string& key, const std::vector<double>& fallback) const;
  /// A non-empty, strictly increasing list of numbers, none below `lower` (a grid, a table's axis).
  std::vector<double> get_increasing(const std::string& key, const std::vector<double>& fallback,
                                     double lower = -std::numeric_limits<double>::infinity()) const;

  /// "file: field 'a.b'" for error messages.
  std::string where(const std::string& key) const;
  const std::string& file() const { return file_; }
  /// The raw mapping (it does not count as read: check_unknown still checks its fields).
  const YAML::Node& node() const { return node_; }

  /// Throws Error naming `key` with the expected form.
  [[noreturn]] void fail(const std::string& key, const std::string& expected) const;

  /// Strict configs (issue #23): throws UsageError naming the file and every dotted key under this
  /// mapping that no reader of the same file has asked for (a typo, or a field that does nothing).
  /// Call it once the file's consumers have read it.
  void check_unknown() const;
  /// The values this file's readers used so far: the file, with every field that was asked for and
  /// absent written in with the default the reader gave (the code's). A run records it, so that
  /// reading it again gives the same values whatever the code's defaults become (issue #43).
  YAML::Node resolved() const;

 private:
  std::string path_of(const std::string& key) const { return prefix_.empty() ? key : prefix_ + "." + key; }
  void mark(const std::string& key) const;
  /// `node` with every `base:` in it resolved (load's).
  static YAML::Node with_bases(const YAML::Node& node, const std::filesystem::path& file);
  /// An absent field's default, for resolved().
  void remember(const std::string& key, const YAML::Node& value) const;
  // the dotted keys asked for, shared by every reader of one file
  struct Seen {
    std::set<std::string> keys;
    YAML::Node root;                                // the file's top level
    std::map<std::string, YAML::Node> defaults;     // dotted path -> the default used for an absent field
  };
  YAML::Node node_;
  std::string file_;
  std::string prefix_;
  std::shared_ptr<Seen> seen_;
};

}  // namespace hipan
