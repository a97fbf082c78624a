// seeded random streams. there is no global rng: every stream is derived from
// (seed, stream id), and the draws are defined here bit for bit (no std::
// distributions, whose output differs between standard libraries).
#pragma once

#include <array>
#include <cstdint>

namespace hipan {

/// SplitMix64 step, used to derive seeds.
uint64_t splitmix64(uint64_t& state);

/// Mixes a seed and a stream id into an independent 64-bit seed.
uint64_t derive_seed(uint64_t seed, uint64_t stream);

/// xoshiro256** generator with portable uniform and normal draws.
class Rng {
 public:
  explicit Rng(uint64_t seed = 0, uint64_t stream = 0);

  uint64_t next_u64();
  /// Uniform in [0, 1), 53 random bits.
  double uniform();
  /// Uniform in [lo, hi).
  double uniform(double lo, double hi) { return lo + (hi - lo) * uniform(); }
  /// Uniform integer in [0, n), unbiased; n > 0.
  uint64_t uniform_int(uint64_t n);
  /// Uniform integer in [lo, hi], inclusive.
  int64_t uniform_int(int64_t lo, int64_t hi);
  /// Standard normal (Box-Muller, no cached second value).
  double normal();
  double normal(double mean, double stddev) { return mean + stddev * normal(); }
  /// True with probability p.
  bool bernoulli(double p) { return uniform() < p; }
  /// The generator's state, to checkpoint and restore a stream exactly.
  std::array<uint64_t, 4> state() const { return {s_[0], s_[1], s_[2], s_[3]}; }
  void set_state(const std::array<uint64_t, 4>& s) {
    for (int i = 0; i < 4; ++i) s_[i] = s[i];
  }

 private:
  uint64_t s_[4]{};
};

}  // namespace hipan
