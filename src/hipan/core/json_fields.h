// reading the fields of a json document from outside (world, task and path files): each reader
// checks the value's type and range, and a wrong one is an Error that names the file, the field
// and the expected form. nlohmann's own exceptions never escape through these (issue #23's fuzzing).
#pragma once

#include <cmath>
#include <cstdint>
#include <limits>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "hipan/core/error.h"

namespace hipan {

struct JsonFields {
  const std::string& origin;

  [[noreturn]] void fail(const std::string& field, const std::string& expected) const {
    throw Error(origin + ": field '" + field + "': expected " + expected);
  }
  /// The member `key` of the object j (field: its dotted name, for the message).
  const nlohmann::json& get(const nlohmann::json& j, const char* key, const std::string& field) const {
    if (!j.is_object() || !j.contains(key)) fail(field, "a value (the field is missing)");
    return j.at(key);
  }
  double number(const nlohmann::json& v, const std::string& field) const {
    if (!v.is_number() || !std::isfinite(v.get<double>())) fail(field, "a finite number");
    return v.get<double>();
  }
  std::vector<double> numbers(const nlohmann::json& v, size_t n, const std::string& field) const {
    if (!v.is_array() || v.size() != n) fail(field, std::to_string(n) + " numbers");
    std::vector<double> out;
    for (size_t i = 0; i < n; ++i) out.push_back(number(v[i], field));
    return out;
  }
  /// An integer in [lo, hi].
  int64_t integer(const nlohmann::json& v, const std::string& field, int64_t lo, int64_t hi,
                  const std::string& expected) const {
    if (!v.is_number_integer() || (v.is_number_unsigned() && v.get<uint64_t>() > static_cast<uint64_t>(hi)) ||
        v.get<int64_t>() < lo || v.get<int64_t>() > hi) {
      fail(field, expected);
    }
    return v.get<int64_t>();
  }
  int positive_int(const nlohmann::json& v, const std::string& field) const {
    return static_cast<int>(integer(v, field, 1, 1000000, "a positive integer"));
  }
  uint64_t seed(const nlohmann::json& v, const std::string& field) const {
    if (!v.is_number_integer() || (!v.is_number_unsigned() && v.get<int64_t>() < 0)) {
      fail(field, "a non-negative integer");
    }
    return v.get<uint64_t>();
  }
  std::string string(const nlohmann::json& v, const std::string& field) const {
    if (!v.is_string()) fail(field, "a string");
    return v.get<std::string>();
  }
};

}  // namespace hipan
