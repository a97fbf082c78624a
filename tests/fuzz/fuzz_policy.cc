// policy files (hipan-policy/1 in safetensors): bytes -> PolicyFile. an input that starts with
// '{' is a safetensors header alone, and the target appends the tensor data it declares (zeros,
// up to 8 MB), so that mutations reach the architecture and the layout rather than the weights;
// any other input is a whole file. what loads must run: its action, latent and estimates, and a
// recurrent policy's step, each of the declared size.
#include <nlohmann/json.hpp>

#include "fuzz_input.h"
#include "hipan/rl/policy_file.h"

using namespace hipan;

namespace {

// the header's largest data offset, or -1 when it is not a header this can complete
int64_t declared_data(const std::string& header) {
  const nlohmann::json j = nlohmann::json::parse(header, nullptr, false);
  if (!j.is_object()) return -1;
  int64_t end = 0;
  for (const auto& [name, t] : j.items()) {
    if (!t.is_object() || !t.contains("data_offsets") || !t["data_offsets"].is_array()) continue;
    for (const auto& o : t["data_offsets"]) {
      if (o.is_number_unsigned() && o.get<uint64_t>() <= (8u << 20)) end = std::max<int64_t>(end, o.get<int64_t>());
    }
  }
  return end;
}

std::string complete(const std::string& header) {
  const int64_t data = declared_data(header);
  if (data < 0) return header;
  std::string bytes(8, '\0');
  for (int i = 0; i < 8; ++i) bytes[i] = static_cast<char>((header.size() >> (8 * i)) & 0xff);
  return bytes + header + std::string(static_cast<size_t>(data), '\0');
}

}  // namespace

HIPAN_FUZZ_TARGET(policy) {
  std::string bytes = fuzz::text(data, size);
  if (!bytes.empty() && bytes[0] == '{') bytes = complete(bytes);
  const PolicyFile* p = nullptr;
  PolicyFile loaded;
  if (!fuzz::accepts([&] { loaded = PolicyFile::parse(bytes, "fuzz.safetensors"); })) return 0;
  p = &loaded;
  if (p->obs_dim() <= 0 || p->action_dim() <= 0) fuzz::finding("a policy loaded with no observation or no action");
  if (p->obs_dim() > (1 << 20)) return 0;  // a large but valid policy: too slow to run per input
  const std::vector<float> obs(static_cast<size_t>(p->obs_dim()), 0.0f);
  std::vector<float> action;
  if (p->recurrent()) {
    std::vector<float> memory(static_cast<size_t>(p->memory_dim()), 0.0f);
    std::vector<float> latent;
    action = p->act(obs, memory, &latent);
    if (memory.size() != static_cast<size_t>(p->memory_dim())) fuzz::finding("the memory changed size");
  } else {
    std::vector<float> latent;
    action = p->act(obs, &latent);
    if (p->has_encoder() && latent.size() != static_cast<size_t>(p->latent_dim())) {
      fuzz::finding("the latent is not latent_dim() long");
    }
  }
  if (action.size() != static_cast<size_t>(p->action_dim())) fuzz::finding("the action is not action_dim() long");
  return 0;
}
