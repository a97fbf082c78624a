// the fuzz targets' common rule (issue #23): a parser of outside data either returns a value or
// throws hipan::Error, whose message names the input; any other exception, a crash, a hang or a
// sanitizer report is a finding. each target is a libFuzzer entry point built by scripts/fuzz.
#pragma once

#include <cstddef>
#include <cstdint>
#include <string>

#include "hipan/core/error.h"

// a target's entry point: libFuzzer's in the fuzz build; in the normal build's corpus replay
// (test_fuzz_replay, ctest), a function per target, so that every seed and every earlier
// finding's input runs through the same code on every commit
#ifdef HIPAN_FUZZ_REPLAY
#define HIPAN_FUZZ_TARGET(name) int hipan_fuzz_##name(const uint8_t* data, size_t size)
#else
#define HIPAN_FUZZ_TARGET(name) extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size)
#endif

namespace hipan::fuzz {

inline std::string text(const uint8_t* data, size_t size) { return std::string(reinterpret_cast<const char*>(data), size); }

/// Runs f; hipan::Error is the expected refusal of a bad input. Returns whether f returned.
template <class F>
bool accepts(F&& f) {
  try {
    f();
    return true;
  } catch (const Error&) {
    return false;
  }
}

/// A finding that is not a crash: the message goes to stderr and the process aborts, which
/// libFuzzer reports with the input (and the replay test as a death).
[[noreturn]] void finding(const std::string& what);

}  // namespace hipan::fuzz
