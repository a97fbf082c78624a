// squared differences over fixed-size arrays: the rate and smoothness
// penalties of both reward tables.
#pragma once

#include <cstddef>

namespace hipan {

/// ||a - b||^2 over two arrays of one size.
template <class Array>
double squared_difference(const Array& a, const Array& b) {
  double s = 0;
  for (size_t k = 0; k < a.size(); ++k) s += (a[k] - b[k]) * (a[k] - b[k]);
  return s;
}

/// ||a - 2 b + c||^2: a second difference over time.
template <class Array>
double squared_second_difference(const Array& a, const Array& b, const Array& c) {
  double s = 0;
  for (size_t k = 0; k < a.size(); ++k) {
    const double d = a[k] - 2 * b[k] + c[k];
    s += d * d;
  }
  return s;
}

}  // namespace hipan
