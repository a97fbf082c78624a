// path-guided curriculum learning (PGCL, SPEC §5), one robot's state and its
// rules as small pure functions:
//  - level k spaces sub-goals d = k * spacing metres apart along the
//    privileged global path (a* over the gvd), ending at the goal;
//  - the goal observation is always the next unreached sub-goal, and a
//    sub-goal counts as reached within `radius`, in order;
//  - reaching all N_k sub-goals (the goal is the last) raises k by one;
//  - at the final level (d >= the path's length: only the goal remains), a
//    problem solved `consistent_successes` times in a row is replaced by a
//    new one (random start and goal).
//  - the level belongs to the problem: each new problem starts again at k = 1
//    (SPEC §5; `level_scope: problem`). v1-v2f trained with `level_scope:
//    robot`, the level carried over to the robot's next problem (issue #44:
//    it made the teacher greedy);
// our declared rules where the paper is silent (docs/navigation-teacher.md):
//  - a time-out lowers k by `demotion` (not below 1) and retries the same
//    problem; `max_failures` time-outs in a row on one problem draw a new one.
// disabled (the "w/o PGCL" ablation): the goal alone, a new problem every episode.
#pragma once

#include <vector>

#include "hipan/core/config.h"
#include "hipan/core/math.h"

namespace hipan {

struct PathCurriculumConfig {
  bool enabled{true};
  double spacing{1.0};            // m per level (SPEC §5: d = 1 m at k = 1, +1 m per level)
  double radius{0.1};             // m, xy: a sub-goal is reached (SPEC §5)
  int consistent_successes{2};    // at the final level, solved this often in a row -> a new problem
  int demotion{1};                // levels lost by a time-out
  int max_failures{3};            // time-outs in a row on one problem -> a new problem
  int max_level{40};              // d never needs to exceed the longest path (30 m tasks)
  bool level_per_problem{true};   // `level_scope`: problem (SPEC §5, k = 1 for each new problem) or robot
  static PathCurriculumConfig from_config(const ConfigReader& c);
};

struct PathCurriculumState {
  int level{1};
  std::vector<Vec2> subgoals;  // this episode's, in order; the last is the goal
  int next{0};                 // index of the next unreached sub-goal
  int final_successes{0};      // in a row, at the final level, on this problem
  int failures{0};             // time-outs in a row on this problem
};

/// The sub-goal spacing of a level, m.
double subgoal_spacing(const PathCurriculumConfig& c, int level);
/// True when the level's spacing reaches the path's length (only the goal remains).
bool at_final_level(const PathCurriculumConfig& c, int level, double path_length);
/// Places this episode's sub-goals on `path` (start to goal) and clears the progress.
void begin_episode(const PathCurriculumConfig& c, const std::vector<Vec2>& path, PathCurriculumState& s);
/// The sub-goal the robot observes: the next unreached one (the goal once all are reached).
Vec2 observed_subgoal(const PathCurriculumState& s);
/// Marks the next sub-goal reached if the robot is within the radius of it (one per step, in
/// order); returns true if one was reached.
bool reach_subgoal(const PathCurriculumConfig& c, Vec2 position, PathCurriculumState& s);
/// A new problem: the paper's level starts again at k = 1 (level_per_problem); the problem's
/// counters are cleared either way.
void begin_problem(const PathCurriculumConfig& c, PathCurriculumState& s);
/// True once every sub-goal (the goal included) is reached.
bool reached_goal(const PathCurriculumState& s);

struct EpisodeOutcome {
  bool level_up{false};
  bool new_problem{false};
};
/// Applies the end of an episode (success: the goal reached; else a time-out) to the level and
/// the problem's counters; says whether the next episode needs a new problem.
EpisodeOutcome end_episode(const PathCurriculumConfig& c, bool success, double path_length, PathCurriculumState& s);

}  // namespace hipan
