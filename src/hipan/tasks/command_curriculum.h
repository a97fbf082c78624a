// the grid-adaptive command curriculum (Margolis et al. 2024, "walk these
// ways"): the command space c = [vx, vy, wz, h, roll] is cut into a grid of
// cells, each with a sampling weight. a command is drawn in two stages: the
// planar cell (vx, vy, wz) by the largest weight among its posture cells, then
// the posture cell (h, roll) within it by weight, then uniformly inside the
// cell (drawing the 5-d cell by weight alone lets the many posture cells drown
// the few moving ones). a cell the policy tracks well gains weight and opens
// its neighbours. the planar cells next to the start are open from the
// beginning; higher planar speeds open only once the postural commands (h,
// roll) are tracked reliably (SPEC §4).
#pragma once

#include <array>
#include <cstdint>
#include <string>
#include <vector>

#include "hipan/core/config.h"
#include "hipan/core/rng.h"
#include "hipan/robot/obs_layout.h"

namespace hipan {

enum CommandChannel { kCmdVx = 0, kCmdVy, kCmdWz, kCmdHeight, kCmdRoll };
const std::array<const char*, kNumCommands>& command_channel_names();  // "vx", "vy", "wz", "h", "roll"

struct CurriculumConfig {
  // the paper's full ranges (SPEC §3)
  std::array<std::array<double, 2>, kNumCommands> range = kCommandRanges;  // SPEC §3
  std::array<int, kNumCommands> bins{7, 5, 7, 6, 9};
  std::array<double, kNumCommands> start{0.0, 0.0, 0.0, 0.28, 0.0};  // the first open cell holds this command
  // a command period counts as tracked when every channel's error (the env's: |mean achieved -
  // command| over the period) is at most this
  std::array<double, kNumCommands> tolerance{0.2, 0.2, 0.3, 0.03, 0.1};
  double weight_step{0.2};       // weight gained by a tracked cell and each of its neighbours
  double posture_gate{0.3};      // share of the posture cells (at the start's planar cell) that must be
                                 // mastered before planar neighbours open
  double mastered_weight{1.0};   // a cell with this weight counts as mastered
  int initial_planar_bins{1};    // planar cells within this many bins of the start are open at the start

  static CurriculumConfig from_config(const ConfigReader& c);
};

class CommandCurriculum {
 public:
  explicit CommandCurriculum(const CurriculumConfig& config = {});

  int num_cells() const { return static_cast<int>(weights_.size()); }
  /// Draws a cell by weight, then a command uniformly inside it.
  int sample(Rng& rng, std::array<double, kNumCommands>& command) const;
  /// Folds tracking results in: for each (cell, tracking error per channel) of finished command
  /// periods (the env's: |mean achieved - command| over the period).
  void update(const std::vector<int>& cells, const std::vector<std::array<double, kNumCommands>>& errors);
  /// Whether a period's errors are within every channel's tolerance.
  bool tracked(const std::array<double, kNumCommands>& error) const;

  double weight(int cell) const { return weights_[cell]; }
  void set_weight(int cell, double w) { weights_[cell] = w; }
  int cell_of(const std::array<double, kNumCommands>& command) const;
  std::array<int, kNumCommands> coords(int cell) const;
  int cell_at(const std::array<int, kNumCommands>& coords) const;
  /// The share of posture cells at the start's planar cell that are mastered.
  double posture_mastery() const;
  /// Per channel, the [lo, hi] spanned by cells with positive weight.
  std::array<std::array<double, 2>, kNumCommands> reached_ranges() const;
  /// Share of cells with positive weight.
  double open_share() const;
  const CurriculumConfig& config() const { return config_; }

  std::string save_state() const;
  void load_state(const std::string& state);

 private:
  double bin_lo(int channel, int bin) const;
  double bin_width(int channel) const;
  CurriculumConfig config_;
  std::array<int, kNumCommands> stride_{};
  std::vector<double> weights_;
};

}  // namespace hipan
