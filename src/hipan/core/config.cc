#include "hipan/core/config.h"

#include <fmt/format.h>

#include <cmath>
#include <cstdlib>
#include <map>
#include <mutex>
#include <sstream>

#include "hipan/core/error.h"
#include "hipan/core/files.h"

namespace hipan {

std::filesystem::path config_dir() {
  if (const char* env = std::getenv("HIPAN_CONFIG_DIR"); env && *env) return std::filesystem::path(env);
  return std::filesystem::path(HIPAN_SOURCE_DIR) / "configs";
}

std::filesystem::path repository_dir() { return config_dir().parent_path(); }

namespace {
std::mutex& loaded_mutex() {
  static std::mutex m;
  return m;
}
std::map<std::string, std::string>& loaded() {
  static std::map<std::string, std::string> files;
  return files;
}
std::map<std::string, std::string>& replayed() {
  static std::map<std::string, std::string> files;
  return files;
}
}  // namespace

void ConfigReader::replay_inputs(const std::vector<std::pair<std::string, std::string>>& files) {
  const std::lock_guard<std::mutex> lock(loaded_mutex());
  replayed() = {files.begin(), files.end()};
}

bool ConfigReader::exists(const std::filesystem::path& path) {
  {
    const std::lock_guard<std::mutex> lock(loaded_mutex());
    if (replayed().count(path.string())) return true;
  }
  return std::filesystem::exists(path);
}

ConfigReader ConfigReader::load(const std::filesystem::path& path) {
  std::string text;
  bool recorded = false;
  {
    const std::lock_guard<std::mutex> lock(loaded_mutex());
    const auto it = replayed().find(path.string());
    if (it != replayed().end()) {
      text = it->second;
      recorded = true;
    }
  }
  if (!recorded) text = read_file(path);
  {
    const std::lock_guard<std::mutex> lock(loaded_mutex());
    loaded()[path.string()] = text;
  }
  ConfigReader r = parse(text, path.string());
  r.node_ = with_bases(r.node_, path);
  r.seen_->root = r.node_;
  return r;
}

namespace {
// `over` merged onto `base`: mappings field by field, anything else replaced
YAML::Node merged(const YAML::Node& base, const YAML::Node& over) {
  if (!base.IsMap() || !over.IsMap()) return YAML::Clone(over);
  YAML::Node out = YAML::Clone(base);
  for (const auto& kv : over) {
    const std::string k = kv.first.as<std::string>();
    out[k] = out[k] ? merged(out[k], kv.second) : YAML::Clone(kv.second);
  }
  return out;
}
}  // namespace

namespace {
bool names_a_base(const YAML::Node& node) {
  if (node.IsMap()) {
    for (const auto& kv : node) {
      if (kv.first.as<std::string>() == "base" || names_a_base(kv.second)) return true;
    }
  }
  return false;
}
}  // namespace

YAML::Node ConfigReader::with_bases(const YAML::Node& node, const std::filesystem::path& file) {
  if (!names_a_base(node)) return node;  // the file as parsed
  YAML::Node own(YAML::NodeType::Map);
  for (const auto& kv : node) {
    const std::string k = kv.first.as<std::string>();
    if (k != "base") own[k] = with_bases(kv.second, file);
  }
  if (!node["base"]) return own;
  // base: FILE or FILE:section.path, FILE beside this one
  if (!node["base"].IsScalar()) throw Error(file.string() + ": field 'base': expected FILE or FILE:section.path");
  const std::string spec = node["base"].as<std::string>();
  const size_t colon = spec.find(':');
  const std::filesystem::path base_file = file.parent_path() / spec.substr(0, colon);
  if (!exists(base_file)) {
    throw UsageError(fmt::format("{}: field 'base': {} does not exist", file.string(), base_file.string()));
  }
  // the nesting of bases through load(): a file that is its own base, directly or not, stops here
  static thread_local int nesting = 0;
  if (nesting > 8) throw Error(file.string() + ": `base` nests more than 8 deep (a cycle?)");
  struct Nested {
    Nested() { ++nesting; }
    ~Nested() { --nesting; }
  };
  const ConfigReader base = [&] {
    const Nested guard;
    return load(base_file);
  }();
  YAML::Node section = base.node_;
  if (colon != std::string::npos) {
    std::stringstream in(spec.substr(colon + 1));
    for (std::string k; std::getline(in, k, '.');) {
      if (!section.IsMap() || !section[k]) {
        throw UsageError(fmt::format("{}: field 'base': {} has no section '{}'", file.string(), base_file.string(),
                                     spec.substr(colon + 1)));
      }
      section = section[k];
    }
  }
  return merged(section, own);  // load() resolved the base's own bases
}

std::vector<std::pair<std::string, std::string>> ConfigReader::loaded_files() {
  const std::lock_guard<std::mutex> lock(loaded_mutex());
  return {loaded().begin(), loaded().end()};
}

namespace {
// every mapping key in the document is a plain name: a list or a mapping used as a key (`{[1, 2]: x}`)
// would otherwise escape as yaml-cpp's bad conversion where a reader asks for the keys (issue #23's
// fuzzing found it). yaml-cpp bounds the document's depth itself.
void check_keys(const YAML::Node& node, const std::string& origin) {
  if (node.IsMap()) {
    for (const auto& kv : node) {
      if (!kv.first.IsScalar()) {
        throw Error(origin + ": line " + std::to_string(kv.first.Mark().line + 1) +
                    ": expected a field name as the key (a list or a mapping is used as one)");
      }
      check_keys(kv.second, origin);
    }
  } else if (node.IsSequence()) {
    for (const auto& e : node) check_keys(e, origin);
  }
}
}  // namespace

ConfigReader ConfigReader::parse(const std::string& text, const std::string& origin) {
  YAML::Node root;
  try {
    root = YAML::Load(text);
  } catch (const YAML::Exception& e) {
    throw Error(origin + ": malformed YAML at line " + std::to_string(e.mark.line + 1) + ": " +
                e.msg);
  }
  if (!root.IsMap()) throw Error(origin + ": expected a YAML mapping at the top level");
  check_keys(root, origin);
  return ConfigReader(root, origin, "");
}

ConfigReader::ConfigReader(YAML::Node node, std::string file, std::string prefix)
    : node_(std::move(node)), file_(std::move(file)), prefix_(std::move(prefix)), seen_(std::make_shared<Seen>()) {
  seen_->root = node_;
}

void ConfigReader::mark(const std::string& key) const { seen_->keys.insert(path_of(key)); }

void ConfigReader::remember(const std::string& key, const YAML::Node& value) const {
  seen_->defaults.emplace(path_of(key), value);
}

YAML::Node ConfigReader::resolved() const {
  YAML::Node out = seen_->root && seen_->root.IsMap() ? YAML::Clone(seen_->root) : YAML::Node(YAML::NodeType::Map);
  for (const auto& [path, value] : seen_->defaults) {
    // walk "a.b[2].c": mappings made where missing, list items by index (they exist: list() read them)
    std::vector<YAML::Node> chain{out};
    std::string segment;
    std::stringstream in(path);
    std::vector<std::string> keys;
    for (std::string k; std::getline(in, k, '.');) keys.push_back(k);
    for (size_t i = 0; i < keys.size(); ++i) {
      std::string k = keys[i];
      int index = -1;
      if (const size_t b = k.find('['); b != std::string::npos) {
        index = std::stoi(k.substr(b + 1));
        k = k.substr(0, b);
      }
      const bool last = i + 1 == keys.size();
      if (last && index < 0) {
        chain.back()[k] = value;
        break;
      }
      YAML::Node next = chain.back()[k];
      if (index >= 0) next.reset(next[static_cast<size_t>(index)]);  // reset rebinds; = would assign into the tree
      if (last) break;  // a default for a list item as a whole: the list is in the file
      chain.push_back(next);
    }
  }
  return out;
}

namespace {

// the unknown keys under `node` at dotted `path`
void collect_unknown(const YAML::Node& node, const std::string& path, const std::set<std::string>& keys,
                     std::vector<std::string>& out) {
  if (node.IsMap()) {
    for (const auto& kv : node) {
      const std::string k = kv.first.as<std::string>();
      const std::string p = path.empty() ? k : path + "." + k;
      if (!keys.count(p)) {
        out.push_back(p);
        continue;
      }
      collect_unknown(kv.second, p, keys, out);
    }
  } else if (node.IsSequence()) {
    for (size_t i = 0; i < node.size(); ++i) {
      if (node[i].IsMap()) collect_unknown(node[i], path + "[" + std::to_string(i) + "]", keys, out);
    }
  }
}

}  // namespace

void ConfigReader::check_unknown() const {
  if (!node_ || !node_.IsMap()) return;
  std::vector<std::string> unknown;
  collect_unknown(node_, prefix_, seen_->keys, unknown);
  if (unknown.empty()) return;
  std::string list;
  for (size_t i = 0; i < unknown.size(); ++i) list += (i ? ", '" : "'") + unknown[i] + "'";
  throw UsageError(file_ + ": unknown field" + (unknown.size() > 1 ? "s " : " ") + list +
                   " (a typo, or a field this program does not read; docs name each config's fields)");
}

std::string ConfigReader::where(const std::string& key) const {
  return file_ + ": field '" + (prefix_.empty() ? key : prefix_ + "." + key) + "'";
}

void ConfigReader::fail(const std::string& key, const std::string& expected) const {
  throw Error(where(key) + ": expected " + expected);
}

bool ConfigReader::has(const std::string& key) const {
  mark(key);
  return node_ && node_.IsMap() && node_[key] && !node_[key].IsNull();
}

void ConfigReader::require_fields(const std::vector<std::string>& keys, const std::string& expected) const {
  for (const std::string& k : keys) {
    if (!has(k)) fail(k, expected);
  }
}

ConfigReader ConfigReader::child(const std::string& key) const {
  const std::string p = path_of(key);
  ConfigReader c(YAML::Node(), file_, p);
  c.seen_ = seen_;
  if (!has(key)) return c;
  if (!node_[key].IsMap()) fail(key, "a mapping");
  c.node_ = node_[key];
  return c;
}

std::vector<std::string> ConfigReader::keys() const {
  std::vector<std::string> out;
  if (!node_ || !node_.IsMap()) return out;
  for (const auto& kv : node_) out.push_back(kv.first.as<std::string>()), mark(out.back());
  return out;
}

std::vector<ConfigReader> ConfigReader::list(const std::string& key) const {
  std::vector<ConfigReader> out;
  if (!has(key)) return out;
  const YAML::Node seq = node_[key];
  if (!seq.IsSequence()) fail(key, "a list");
  const std::string p = prefix_.empty() ? key : prefix_ + "." + key;
  for (size_t i = 0; i < seq.size(); ++i) {
    if (!seq[i].IsMap()) fail(key + "[" + std::to_string(i) + "]", "a mapping");
    out.emplace_back(seq[i], file_, p + "[" + std::to_string(i) + "]");
    out.back().seen_ = seen_;
  }
  return out;
}

double ConfigReader::get_double(const std::string& key, double fallback) const {
  if (!has(key)) return remember(key, YAML::Node(fallback)), fallback;
  try {
    return node_[key].as<double>();
  } catch (const YAML::Exception&) {
    fail(key, "a number");
  }
}

double ConfigReader::get_positive(const std::string& key, double fallback) const {
  const double v = get_double(key, fallback);
  if (!(v > 0.0)) fail(key, "a positive number, got " + std::to_string(v));
  return v;
}

double ConfigReader::get_nonnegative(const std::string& key, double fallback) const {
  const double v = get_double(key, fallback);
  if (!(v >= 0.0)) fail(key, "a non-negative number, got " + std::to_string(v));
  return v;
}

int64_t ConfigReader::get_int(const std::string& key, int64_t fallback) const {
  if (!has(key)) return remember(key, YAML::Node(fallback)), fallback;
  try {
    return node_[key].as<int64_t>();
  } catch (const YAML::Exception&) {
    fail(key, "an integer");
  }
}

bool ConfigReader::get_bool(const std::string& key, bool fallback) const {
  if (!has(key)) return remember(key, YAML::Node(fallback)), fallback;
  try {
    return node_[key].as<bool>();
  } catch (const YAML::Exception&) {
    fail(key, "true or false");
  }
}

std::string ConfigReader::get_string(const std::string& key, const std::string& fallback) const {
  if (!has(key)) return remember(key, YAML::Node(fallback)), fallback;
  if (!node_[key].IsScalar()) fail(key, "a string");
  return node_[key].as<std::string>();
}

std::string ConfigReader::require_string(const std::string& key) const {
  if (!has(key)) fail(key, "a string (the field is missing)");
  return get_string(key, "");
}

std::vector<std::string> ConfigReader::get_strings(const std::string& key,
                                                   const std::vector<std::string>& fallback) const {
  if (!has(key)) return remember(key, YAML::Node(fallback)), fallback;
  try {
    return node_[key].as<std::vector<std::string>>();
  } catch (const YAML::Exception&) {
    fail(key, "a list of strings");
  }
}

std::vector<double> ConfigReader::get_doubles(const std::string& key,
                                              const std::vector<double>& fallback) const {
  if (!has(key)) return remember(key, YAML::Node(fallback)), fallback;
  try {
    return node_[key].as<std::vector<double>>();
  } catch (const YAML::Exception&) {
    fail(key, "a list of numbers");
  }
}

std::vector<double> ConfigReader::get_increasing(const std::string& key, const std::vector<double>& fallback,
                                                 double lower) const {
  const std::vector<double> v = get_doubles(key, fallback);
  bool ok = !v.empty();
  for (size_t i = 0; i < v.size() && ok; ++i) ok = v[i] >= lower && std::isfinite(v[i]) && (i == 0 || v[i] > v[i - 1]);
  if (!ok) {
    fail(key, std::isfinite(lower) ? fmt::format("a non-empty list of increasing numbers, none below {}", lower)
                                   : "a non-empty list of increasing numbers");
  }
  return v;
}

std::array<double, 2> ConfigReader::get_range(const std::string& key,
                                              std::array<double, 2> fallback) const {
  if (!has(key)) return remember(key, YAML::Node(std::vector<double>{fallback[0], fallback[1]})), fallback;
  std::vector<double> v;
  try {
    v = node_[key].as<std::vector<double>>();
  } catch (const YAML::Exception&) {
    fail(key, "a range [lo, hi]");
  }
  if (v.size() != 2 || !(v[0] <= v[1])) fail(key, "a range [lo, hi] with lo <= hi");
  return {v[0], v[1]};
}

// the config file with each --set KEY.PATH=VALUE applied (the value read as YAML: 0.5, true, [1, 2]);
// a key the trainer does not know is refused later by check_unknown, as in the file
ConfigReader ConfigReader::load_with_sets(const std::filesystem::path& path, const std::vector<std::string>& sets) {
  const ConfigReader file = load(path);  // records the file among the run's inputs
  if (sets.empty()) return file;
  YAML::Node root = YAML::Clone(file.node());
  for (const std::string& set : sets) {
    const size_t eq = set.find('=');
    if (eq == std::string::npos || eq == 0) {
      throw UsageError(fmt::format("--set {}: expected KEY.PATH=VALUE, e.g. env.physics.share=0.5", set));
    }
    std::vector<std::string> keys;
    std::stringstream path_in(set.substr(0, eq));
    for (std::string k; std::getline(path_in, k, '.');) {
      if (k.empty()) throw UsageError(fmt::format("--set {}: an empty key in the path", set));
      keys.push_back(k);
    }
    YAML::Node value;
    try {
      value = YAML::Load(set.substr(eq + 1));
    } catch (const YAML::Exception& e) {
      throw UsageError(fmt::format("--set {}: the value is not YAML ({})", set, e.msg));
    }
    std::vector<YAML::Node> chain{root};
    for (size_t i = 0; i + 1 < keys.size(); ++i) {
      YAML::Node next = chain.back()[keys[i]];
      if (next.IsDefined() && !next.IsMap()) {
        throw UsageError(fmt::format("--set {}: {} is not a section of {}", set, keys[i], path.string()));
      }
      chain.push_back(next);
    }
    chain.back()[keys.back()] = value;
  }
  return parse(YAML::Dump(root) + "\n", path.string() + " (with --set)");
}

}  // namespace hipan
