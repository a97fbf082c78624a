#include "hipan/tasks/path_curriculum.h"

#include <algorithm>

#include "hipan/plan/path.h"

namespace hipan {

PathCurriculumConfig PathCurriculumConfig::from_config(const ConfigReader& c) {
  PathCurriculumConfig p;
  p.enabled = c.get_bool("enabled", p.enabled);
  p.spacing = c.get_positive("spacing", p.spacing);
  p.radius = c.get_positive("radius", p.radius);
  p.consistent_successes = static_cast<int>(c.get_int("consistent_successes", p.consistent_successes));
  p.demotion = static_cast<int>(c.get_int("demotion", p.demotion));
  p.max_failures = static_cast<int>(c.get_int("max_failures", p.max_failures));
  p.max_level = static_cast<int>(c.get_int("max_level", p.max_level));
  const std::string scope = c.get_string("level_scope", p.level_per_problem ? "problem" : "robot");
  if (scope != "problem" && scope != "robot") c.fail("level_scope", "problem (SPEC §5) or robot");
  p.level_per_problem = scope == "problem";
  if (p.consistent_successes < 1) c.fail("consistent_successes", "a positive integer");
  if (p.demotion < 0) c.fail("demotion", "an integer >= 0");
  if (p.max_failures < 1) c.fail("max_failures", "a positive integer");
  if (p.max_level < 1) c.fail("max_level", "a positive integer");
  return p;
}

double subgoal_spacing(const PathCurriculumConfig& c, int level) { return c.spacing * level; }

bool at_final_level(const PathCurriculumConfig& c, int level, double path_length) {
  return !c.enabled || subgoal_spacing(c, level) >= path_length || level >= c.max_level;
}

void begin_episode(const PathCurriculumConfig& c, const std::vector<Vec2>& path, PathCurriculumState& s) {
  s.next = 0;
  s.subgoals.clear();
  if (path.empty()) return;
  if (!c.enabled || path.size() < 2) {
    s.subgoals.push_back(path.back());
    return;
  }
  s.subgoals = resample_path(path, subgoal_spacing(c, s.level));
}

Vec2 observed_subgoal(const PathCurriculumState& s) {
  if (s.subgoals.empty()) return Vec2::Zero();
  return s.subgoals[std::min<size_t>(s.next, s.subgoals.size() - 1)];
}

bool reach_subgoal(const PathCurriculumConfig& c, Vec2 position, PathCurriculumState& s) {
  if (reached_goal(s)) return false;
  if ((position - s.subgoals[s.next]).norm() >= c.radius) return false;
  ++s.next;
  return true;
}

void begin_problem(const PathCurriculumConfig& c, PathCurriculumState& s) {
  s.failures = s.final_successes = 0;
  if (c.level_per_problem) s.level = 1;
}

bool reached_goal(const PathCurriculumState& s) { return s.next >= static_cast<int>(s.subgoals.size()); }

EpisodeOutcome end_episode(const PathCurriculumConfig& c, bool success, double path_length, PathCurriculumState& s) {
  EpisodeOutcome out;
  if (!c.enabled) {
    out.new_problem = true;
    return out;
  }
  if (success) {
    s.failures = 0;
    if (at_final_level(c, s.level, path_length)) {
      if (++s.final_successes >= c.consistent_successes) {
        out.new_problem = true;
        s.final_successes = 0;
      }
    } else {
      s.level = std::min(s.level + 1, c.max_level);
      out.level_up = true;
    }
    return out;
  }
  s.final_successes = 0;
  s.level = std::max(1, s.level - c.demotion);
  if (++s.failures >= c.max_failures) {
    out.new_problem = true;
    s.failures = 0;
  }
  return out;
}

}  // namespace hipan
