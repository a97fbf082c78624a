// which blas the process loaded. debian's libtorch runs ~10x slower on the
// reference blas; scripts/setup installs openblas, and this check warns when
// the reference one is in use.
#pragma once

#include <string>

namespace hipan {

/// The path of the loaded libblas, from /proc/self/maps ("" if none is loaded).
std::string loaded_blas();
/// True if the loaded blas is debian's reference implementation.
bool reference_blas_loaded();
/// Logs a warning (once) when the reference blas is loaded.
void warn_if_reference_blas();
/// Caps openblas's own thread pool at n (returns false when openblas is not loaded).
bool limit_blas_threads(int n);

}  // namespace hipan
