// the fuzz corpus replayed in the normal build (issue #23): every seed and every earlier finding's
// input in tests/fuzz/corpus/TARGET/ goes through its target, compiled without libFuzzer. a target
// aborts on a finding, so an input that once failed fails this test again.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <iterator>
#include <string>

#include "fuzz_input.h"

HIPAN_FUZZ_TARGET(world);
HIPAN_FUZZ_TARGET(tasks);
HIPAN_FUZZ_TARGET(config);
HIPAN_FUZZ_TARGET(response);
HIPAN_FUZZ_TARGET(policy);
HIPAN_FUZZ_TARGET(depth_frame);

namespace {

namespace fs = std::filesystem;
using Target = int (*)(const uint8_t*, size_t);

int replay(const std::string& name, Target target) {
  const fs::path dir = fs::path(HIPAN_SOURCE_DIR) / "tests" / "fuzz" / "corpus" / name;
  int n = 0;
  for (const auto& e : fs::directory_iterator(dir)) {
    std::ifstream in(e.path(), std::ios::binary);
    const std::string bytes((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
    SCOPED_TRACE(e.path().string());
    target(reinterpret_cast<const uint8_t*>(bytes.data()), bytes.size());
    ++n;
  }
  return n;
}

}  // namespace

TEST(FuzzCorpus, EverySeedAndEveryEarlierFindingOfEveryTargetIsHandled) {
  const std::pair<const char*, Target> targets[] = {{"world", hipan_fuzz_world},       {"tasks", hipan_fuzz_tasks},
                                                    {"config", hipan_fuzz_config},     {"response", hipan_fuzz_response},
                                                    {"policy", hipan_fuzz_policy},     {"depth_frame", hipan_fuzz_depth_frame}};
  for (const auto& [name, target] : targets) {
    EXPECT_GE(replay(name, target), 3) << name << ": a target's corpus holds at least three inputs";
  }
}
