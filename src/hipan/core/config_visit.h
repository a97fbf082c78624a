// one list of a config struct's fields, read and written by the same
// function (after Drake's Serialize): a struct declares
//   template <class Self, class V> static void visit(Self& s, V& v) { v("seeds", s.seeds); ... }
// (Self is the struct, or the const struct when written)
// and ConfigIn reads it from a yaml mapping (over its current values, unknown
// keys refused by ConfigReader::check_unknown), ConfigOut writes the resolved
// values back. a record written by ConfigOut is json, which is yaml, so
// ConfigIn reads it again: what ran is what a re-run reads.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "hipan/core/config.h"

namespace hipan {

class ConfigIn {
 public:
  explicit ConfigIn(const ConfigReader& c) : c_(c) {}
  void operator()(const char* key, std::string& v) const { v = c_.get_string(key, v); }
  void operator()(const char* key, bool& v) const { v = c_.get_bool(key, v); }
  void operator()(const char* key, double& v) const { v = c_.get_double(key, v); }
  void operator()(const char* key, int& v) const { v = static_cast<int>(c_.get_int(key, v)); }
  void operator()(const char* key, int64_t& v) const { v = c_.get_int(key, v); }
  void operator()(const char* key, std::vector<std::string>& v) const { v = c_.get_strings(key, v); }
  const ConfigReader& reader() const { return c_; }

 private:
  const ConfigReader& c_;
};

class ConfigOut {
 public:
  template <class T>
  void operator()(const char* key, const T& v) {
    json_[key] = v;
  }
  const nlohmann::json& json() const { return json_; }

 private:
  nlohmann::json json_ = nlohmann::json::object();
};

/// A struct with a static visit(Self&, V&), read from `c` over its current values.
template <class T>
void read_config(const ConfigReader& c, T& value) {
  ConfigIn in(c);
  T::visit(value, in);
}

/// The resolved values of a struct with a static visit(Self&, V&), as json.
template <class T>
nlohmann::json resolved_config(const T& value) {
  ConfigOut out;
  T::visit(value, out);
  return out.json();
}

}  // namespace hipan
