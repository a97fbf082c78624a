#include "hipan/tasks/command_curriculum.h"

#include <algorithm>
#include <cmath>
#include <cstring>
#include <fmt/format.h>

#include "hipan/core/error.h"

namespace hipan {

const std::array<const char*, kNumCommands>& command_channel_names() {
  static const std::array<const char*, kNumCommands> names{"vx", "vy", "wz", "h", "roll"};
  return names;
}

CurriculumConfig CurriculumConfig::from_config(const ConfigReader& c) {
  CurriculumConfig k;
  const auto& names = command_channel_names();
  for (int i = 0; i < kNumCommands; ++i) {
    const ConfigReader ch = c.child(names[i]);
    k.range[i] = ch.get_range("range", k.range[i]);
    k.bins[i] = static_cast<int>(ch.get_int("bins", k.bins[i]));
    k.start[i] = ch.get_double("start", k.start[i]);
    k.tolerance[i] = ch.get_positive("tolerance", k.tolerance[i]);
    if (k.bins[i] < 1) ch.fail("bins", "a positive number of bins");
    if (k.start[i] < k.range[i][0] || k.start[i] > k.range[i][1]) ch.fail("start", "a value inside range");
  }
  k.weight_step = c.get_positive("weight_step", k.weight_step);
  k.posture_gate = c.get_nonnegative("posture_gate", k.posture_gate);
  k.mastered_weight = c.get_positive("mastered_weight", k.mastered_weight);
  k.initial_planar_bins = static_cast<int>(c.get_int("initial_planar_bins", k.initial_planar_bins));
  if (k.initial_planar_bins < 0) c.fail("initial_planar_bins", "a bin count >= 0");
  return k;
}

CommandCurriculum::CommandCurriculum(const CurriculumConfig& config) : config_(config) {
  int n = 1;
  for (int i = kNumCommands - 1; i >= 0; --i) {
    stride_[i] = n;
    n *= config_.bins[i];
  }
  weights_.assign(n, 0.0);
  // the start cell and the planar cells around it (at the start's posture)
  const auto s = coords(cell_of(config_.start));
  const int b = config_.initial_planar_bins;
  for (int dx = -b; dx <= b; ++dx) {
    for (int dy = -b; dy <= b; ++dy) {
      for (int dw = -b; dw <= b; ++dw) {
        auto c = s;
        c[kCmdVx] += dx, c[kCmdVy] += dy, c[kCmdWz] += dw;
        bool inside = true;
        for (int i : {kCmdVx, kCmdVy, kCmdWz}) inside = inside && c[i] >= 0 && c[i] < config_.bins[i];
        if (inside) weights_[cell_at(c)] = config_.weight_step;
      }
    }
  }
}

double CommandCurriculum::bin_width(int ch) const {
  return (config_.range[ch][1] - config_.range[ch][0]) / config_.bins[ch];
}
double CommandCurriculum::bin_lo(int ch, int b) const { return config_.range[ch][0] + b * bin_width(ch); }

std::array<int, kNumCommands> CommandCurriculum::coords(int cell) const {
  std::array<int, kNumCommands> c{};
  for (int i = 0; i < kNumCommands; ++i) c[i] = (cell / stride_[i]) % config_.bins[i];
  return c;
}

int CommandCurriculum::cell_at(const std::array<int, kNumCommands>& c) const {
  int cell = 0;
  for (int i = 0; i < kNumCommands; ++i) cell += c[i] * stride_[i];
  return cell;
}

int CommandCurriculum::cell_of(const std::array<double, kNumCommands>& cmd) const {
  std::array<int, kNumCommands> c{};
  for (int i = 0; i < kNumCommands; ++i) {
    c[i] = std::clamp(static_cast<int>(std::floor((cmd[i] - config_.range[i][0]) / bin_width(i))), 0, config_.bins[i] - 1);
  }
  return cell_at(c);
}

int CommandCurriculum::sample(Rng& rng, std::array<double, kNumCommands>& cmd) const {
  // cells are laid out planar-major: the posture cells of one planar cell are contiguous
  const int posture = config_.bins[kCmdHeight] * config_.bins[kCmdRoll];
  const int planar = num_cells() / posture;
  // draws an index in [0, n) by the weights w(i) (the last positive one when rounding runs out)
  auto draw = [&](int n, auto&& w) {
    double total = 0;
    for (int i = 0; i < n; ++i) total += w(i);
    double u = rng.uniform() * total;
    int pick = 0;
    for (int i = 0; i < n; ++i) {
      if (w(i) <= 0) continue;
      pick = i;
      if (u < w(i)) break;
      u -= w(i);
    }
    return pick;
  };
  const auto best = [&](int p) {
    double m = 0;
    for (int q = 0; q < posture; ++q) m = std::max(m, weights_[p * posture + q]);
    return m;
  };
  std::vector<double> planar_weight(planar);
  for (int p = 0; p < planar; ++p) planar_weight[p] = best(p);
  const int p = draw(planar, [&](int i) { return planar_weight[i]; });
  const int q = draw(posture, [&](int i) { return weights_[p * posture + i]; });
  const int cell = p * posture + q;
  const auto c = coords(cell);
  for (int i = 0; i < kNumCommands; ++i) cmd[i] = bin_lo(i, c[i]) + rng.uniform() * bin_width(i);
  return cell;
}

void CommandCurriculum::update(const std::vector<int>& cells, const std::vector<std::array<double, kNumCommands>>& errors) {
  require(cells.size() == errors.size(), "CommandCurriculum::update", "one error row per cell");
  const bool planar_open = posture_mastery() >= config_.posture_gate;
  auto raise = [&](int cell) { weights_[cell] = std::min(1.0, weights_[cell] + config_.weight_step); };
  for (size_t k = 0; k < cells.size(); ++k) {
    if (!tracked(errors[k])) continue;
    raise(cells[k]);
    const auto c = coords(cells[k]);
    for (int i = 0; i < kNumCommands; ++i) {
      const bool planar = i == kCmdVx || i == kCmdVy || i == kCmdWz;
      if (planar && !planar_open) continue;
      for (int d : {-1, 1}) {
        auto n = c;
        n[i] += d;
        if (n[i] < 0 || n[i] >= config_.bins[i]) continue;
        raise(cell_at(n));
      }
    }
  }
}

bool CommandCurriculum::tracked(const std::array<double, kNumCommands>& error) const {
  for (int i = 0; i < kNumCommands; ++i) {
    if (!(error[i] <= config_.tolerance[i])) return false;
  }
  return true;
}

double CommandCurriculum::posture_mastery() const {
  auto c = coords(cell_of(config_.start));
  int mastered = 0, total = 0;
  for (int h = 0; h < config_.bins[kCmdHeight]; ++h) {
    for (int r = 0; r < config_.bins[kCmdRoll]; ++r) {
      c[kCmdHeight] = h, c[kCmdRoll] = r;
      ++total;
      if (weights_[cell_at(c)] >= config_.mastered_weight - 1e-9) ++mastered;
    }
  }
  return static_cast<double>(mastered) / total;
}

std::array<std::array<double, 2>, kNumCommands> CommandCurriculum::reached_ranges() const {
  std::array<std::array<double, 2>, kNumCommands> r;
  for (auto& x : r) x = {1e9, -1e9};
  for (int cell = 0; cell < num_cells(); ++cell) {
    if (weights_[cell] <= 0) continue;
    const auto c = coords(cell);
    for (int i = 0; i < kNumCommands; ++i) {
      r[i][0] = std::min(r[i][0], bin_lo(i, c[i]));
      r[i][1] = std::max(r[i][1], bin_lo(i, c[i]) + bin_width(i));
    }
  }
  return r;
}

double CommandCurriculum::open_share() const {
  int open = 0;
  for (double w : weights_) open += w > 0;
  return static_cast<double>(open) / num_cells();
}

std::string CommandCurriculum::save_state() const {
  std::string s(weights_.size() * sizeof(double), '\0');
  std::memcpy(s.data(), weights_.data(), s.size());
  return s;
}

void CommandCurriculum::load_state(const std::string& s) {
  if (s.size() != weights_.size() * sizeof(double)) {
    throw Error(fmt::format("command curriculum: the saved state has {} bytes, this grid needs {}", s.size(),
                            weights_.size() * sizeof(double)));
  }
  std::memcpy(weights_.data(), s.data(), s.size());
}

}  // namespace hipan
