#include "hipan/nav/classical.h"

#include "hipan/deploy/high_level_obs.h"
#include "hipan/core/error.h"
#include "hipan/plan/planner.h"

#include <algorithm>
#include <cmath>

namespace hipan {

namespace {
// beyond this goal bearing (rad) the robot turns on the spot instead of driving
constexpr double kTurnInPlace = 0.8;
// m free towards the goal beyond stop_distance for the pledge rule to leave: heading for the goal
// then does not meet the wall again at once
constexpr double kLeaveClearance = 0.1;
}  // namespace

ClassicalConfig ClassicalConfig::from_config(const ConfigReader& c) {
  ClassicalConfig k;
  const ConfigReader s = c.child("scan");
  k.scan.beams = static_cast<int>(s.get_int("beams", k.scan.beams));
  k.scan.min_height = s.get_double("min_height", k.scan.min_height);
  k.scan.max_height = s.get_double("max_height", k.scan.max_height);
  k.scan.max_range = s.get_positive("max_range", k.scan.max_range);
  k.scan.memory_s = s.get_nonnegative("memory_s", k.scan.memory_s);
  k.speed = c.get_positive("speed", k.speed);
  k.turn_rate = c.get_positive("turn_rate", k.turn_rate);
  k.heading_gain = c.get_positive("heading_gain", k.heading_gain);
  k.stop_distance = c.get_positive("stop_distance", k.stop_distance);
  k.wall_distance = c.get_positive("wall_distance", k.wall_distance);
  k.wall_gain = c.get_positive("wall_gain", k.wall_gain);
  k.mline_tolerance = c.get_positive("mline_tolerance", k.mline_tolerance);
  k.leave_margin = c.get_nonnegative("leave_margin", k.leave_margin);
  k.open_distance = c.get_positive("open_distance", k.open_distance);
  k.loop_radius = c.get_positive("loop_radius", k.loop_radius);
  k.lost_wall_turn = c.get_nonnegative("lost_wall_turn", k.lost_wall_turn);
  k.sight = c.get_string("sight", k.sight);
  if (k.sight != "goal" && k.sight != "range" && k.sight != "line" && k.sight != "pledge") {
    c.fail("sight", "goal, range, line or pledge");
  }
  k.pledge_tolerance = c.get_positive("pledge_tolerance", k.pledge_tolerance);
  k.loop_exit = c.get_string("loop_exit", k.loop_exit);
  if (k.loop_exit != "hand" && k.loop_exit != "leave") c.fail("loop_exit", "hand or leave");
  k.side_choice = c.get_string("side_choice", k.side_choice);
  if (k.side_choice != "open" && k.side_choice != "goal" && k.side_choice != "left") {
    c.fail("side_choice", "open, goal or left");
  }
  k.stuck_time = c.get_positive("stuck_time", k.stuck_time);
  k.stuck_distance = c.get_nonnegative("stuck_distance", k.stuck_distance);
  k.recover_time = c.get_positive("recover_time", k.recover_time);
  return k;
}

ClassicalNavigator::ClassicalNavigator(Kind kind, const ClassicalConfig& config, const NavContext& context)
    : kind_(kind), config_(config), context_(context), scan_(config.scan) {
  if (needs().privileged && context_.planner == nullptr) {
    throw Error("wall-following with sight: line reads the world's map, and this harness gave it none");
  }
}

NavNeeds ClassicalNavigator::needs() const {
  // the depth image for the range scan; the true pose and the planner only for the line of sight
  return {true, false, kind_ == Kind::kWallFollowing && config_.sight == "line"};
}

bool ClassicalNavigator::line_walkable(Vec2 from, Vec2 to) const {
  // every cell the segment crosses (half-cell steps) fits the nominal posture at every heading
  const Planner& planner = *context_.planner;
  const Traversability& trav = planner.traversability();
  const double len = (to - from).norm(), step = 0.5 * trav.resolution;
  const int n = static_cast<int>(std::ceil(len / step));
  for (int i = 0; i <= n; ++i) {
    const int cell = planner.cell_of(from + (to - from) * (n == 0 ? 1.0 : static_cast<double>(i) / n));
    if (cell < 0 || !trav.standing[cell]) return false;
  }
  return true;
}

std::string ClassicalNavigator::name() const {
  switch (kind_) {
    case Kind::kBug: return "bug";
    case Kind::kWallFollowing: return "wall-following";
    case Kind::kGoalWallFollowing: return "goal-wall-following";
  }
  return "?";
}

void ClassicalNavigator::reset(const EpisodeStart& start) {
  scan_.clear();
  following_ = false;
  looped_ = false;
  side_ = 1;
  hit_distance_ = 0;
  follow_time_ = 0;
  arcing_ = false, arc_turn_ = 0, arc_yaw_ = 0;
  recover_until_ = -1, anchor_time_ = 0, anchor_x_ = 0, anchor_y_ = 0;
  // the goal in the start frame (the odometry's origin is the start pose)
  const double dx = start.goal.x() - start.start.x(), dy = start.goal.y() - start.start.y();
  const double c = std::cos(start.start.z()), s = std::sin(start.start.z());
  goal_odom_ = {c * dx + s * dy, -s * dx + c * dy};
  goal_world_ = start.goal;
}

Command ClassicalNavigator::go_to_goal(double bearing) const {
  const double wz = std::clamp(config_.heading_gain * bearing, -config_.turn_rate, config_.turn_rate);
  // turn on the spot when the goal is well off the nose
  const double vx = config_.speed * std::max(0.0, std::cos(bearing)) * (std::abs(bearing) > kTurnInPlace ? 0.0 : 1.0);
  return {vx, 0, wz, context_.nominal.height, context_.nominal.roll};
}

Command ClassicalNavigator::follow_wall(double x, double y, double yaw, bool* arcing) const {
  // side_ = +1 keeps the wall on the left: the sectors are mirrored for the right
  const double front = scan_.nearest(x, y, yaw, -0.35, 0.35);
  const double side = side_ > 0 ? scan_.nearest(x, y, yaw, 0.35, 2.0) : scan_.nearest(x, y, yaw, -2.0, -0.35);
  const double diag = side_ > 0 ? scan_.nearest(x, y, yaw, 0.2, 1.0) : scan_.nearest(x, y, yaw, -1.0, -0.2);
  Command c{0, 0, 0, context_.nominal.height, context_.nominal.roll};
  *arcing = false;
  if (front < config_.stop_distance || diag < 0.7 * config_.wall_distance) {
    c[0] = 0.0;
    c[2] = -side_ * config_.turn_rate;  // turn away from the wall
  } else if (side > config_.wall_distance + 0.4) {
    c[0] = 0.5 * config_.speed;  // the wall fell away: arc around its end
    c[2] = side_ * 0.8 * config_.turn_rate;
    *arcing = true;
  } else {
    c[0] = config_.speed;
    c[2] = std::clamp(side_ * config_.wall_gain * (side - config_.wall_distance), -config_.turn_rate, config_.turn_rate);
  }
  return c;
}

Command ClassicalNavigator::act(const NavObservation& obs) {
  const double x = obs.odom_x, y = obs.odom_y, yaw = obs.odom_yaw;
  if (obs.depth != nullptr && obs.camera != nullptr) {
    // the tier's measured height, roll and pitch
    const auto& q = obs.proprioception;
    ScanPose at{x, y, yaw, context_.nominal.height, 0.0, 0.0};
    if (q.size() > kPropPitch) at.height = q[kPropHeight], at.roll = q[kPropRoll], at.pitch = q[kPropPitch];
    scan_.add(obs.depth, *obs.camera, at, obs.time);
  }
  // stuck (pinned between obstacles, a turn blocked): back off for a moment, turning away; an arc
  // round a wall's end starts anew after it
  const auto back_off = [&]() -> Command {
    arcing_ = false, arc_turn_ = 0;
    return {-0.3, 0, -side_ * 0.6, context_.nominal.height, context_.nominal.roll};
  };
  if (obs.time < recover_until_) return back_off();
  if (obs.time - anchor_time_ > config_.stuck_time) {
    if (std::hypot(x - anchor_x_, y - anchor_y_) < config_.stuck_distance) {
      recover_until_ = obs.time + config_.recover_time;
      anchor_time_ = recover_until_, anchor_x_ = x, anchor_y_ = y;
      return back_off();
    }
    anchor_time_ = obs.time, anchor_x_ = x, anchor_y_ = y;
  }
  const double gx = goal_odom_.x() - x, gy = goal_odom_.y() - y;
  const double goal_distance = std::hypot(gx, gy);
  const double bearing = std::remainder(std::atan2(gy, gx) - yaw, 2 * kPi);
  const double toward_goal = scan_.nearest(x, y, yaw, bearing - 0.3, bearing + 0.3);
  if (!following_) {
    // while it turns on the spot towards the goal, what is in front is not in its way
    const double front = std::abs(bearing) < kTurnInPlace ? scan_.nearest(x, y, yaw, -0.35, 0.35) : config_.scan.max_range;
    if (front < config_.stop_distance && front < goal_distance) {
      following_ = true;
      hit_distance_ = goal_distance;
      hit_point_ = {x, y};
      left_hit_ = false;
      looped_ = false;
      follow_time_ = obs.time;
      turn_sum_ = 0, turn_yaw_ = yaw;
      // go round by the more open side (the wall then lies on the other); when both look alike,
      // by the goal's side
      const double left_open = scan_.nearest(x, y, yaw, 0.3, 1.3), right_open = scan_.nearest(x, y, yaw, -1.3, -0.3);
      if (config_.side_choice == "left") {
        side_ = 1;  // classic bug2: always the same way round (the wall on the left)
      } else if (config_.side_choice == "open" && std::abs(left_open - right_open) > 0.2) {
        side_ = left_open > right_open ? -1 : 1;
      } else {
        side_ = bearing >= 0 ? -1 : 1;
      }
      last_cross_ = 0;
    } else {
      return go_to_goal(bearing);
    }
  }
  // leave the boundary?
  bool leave = false;
  const bool settled = obs.time - follow_time_ > 1.0;
  if (kind_ == Kind::kBug) {
    // the m-line runs from the start (the odometry origin) to the goal
    const double len = std::max(1e-9, goal_odom_.norm());
    const double cross = (goal_odom_.x() * y - goal_odom_.y() * x) / len;  // signed distance to the m-line
    const bool on_line = std::abs(cross) < config_.mline_tolerance || (last_cross_ != 0 && cross * last_cross_ < 0);
    last_cross_ = cross;
    leave = settled && on_line && goal_distance < hit_distance_ - config_.leave_margin &&
            toward_goal > std::min(goal_distance, config_.open_distance);
  } else if (kind_ == Kind::kWallFollowing) {
    // the goal in sight (ahead, within the camera's view and the scan's range) with nothing before it
    const double to_hit = std::hypot(x - hit_point_.x(), y - hit_point_.y());
    if (to_hit > 2 * config_.loop_radius) left_hit_ = true;
    // the pledge counter: the signed turn since the wall was met
    turn_sum_ += std::remainder(yaw - turn_yaw_, 2 * kPi), turn_yaw_ = yaw;
    if (left_hit_ && to_hit < config_.loop_radius) {
      // round an island and back: the other hand, or the loop broken at the first opening
      if (config_.loop_exit == "hand") side_ = -side_;
      looped_ = true;
      left_hit_ = false;
    }
    // a full turn round what it follows is a loop too, wherever it passes the hit point
    if (std::abs(turn_sum_) > 2 * kPi) looped_ = true;
    const double range = config_.scan.max_range;
    // (the line's walk over the map only where leaving can follow)
    const bool ahead = settled && std::abs(bearing) < kTurnInPlace;
    // the way towards the goal free as far as the scan sees
    const bool way_open = ahead && toward_goal >= std::min(goal_distance, range) - 1e-6;
    if (config_.sight == "pledge") {
      leave = settled && std::abs(turn_sum_) < config_.pledge_tolerance &&
              toward_goal > config_.stop_distance + kLeaveClearance;
    } else if (config_.sight == "range") {
      leave = way_open;
    } else if (config_.sight == "goal") {
      leave = ahead && goal_distance < range && toward_goal >= goal_distance;
    } else {
      leave = ahead && obs.true_state != nullptr &&
              line_walkable({obs.true_state->x, obs.true_state->y}, goal_world_);
    }
    if (config_.loop_exit == "leave" && looped_) leave = leave || way_open;
  } else {
    leave = settled && std::abs(bearing) < kPi / 2 && toward_goal > std::min(goal_distance, config_.open_distance);
  }
  bool arcing = false;
  const Command c = leave ? Command{} : follow_wall(x, y, yaw, &arcing);
  // a full turn round a wall's end with no wall back beside it (a loop on the spot: on the physics
  // tier Bug did this in two thirds of its time-outs, 2026-12-22): the wall is lost
  arc_turn_ = arcing && arcing_ ? arc_turn_ + std::abs(std::remainder(yaw - arc_yaw_, 2 * kPi)) : 0.0;
  arcing_ = arcing, arc_yaw_ = yaw;
  if (leave || (config_.lost_wall_turn > 0 && arc_turn_ > config_.lost_wall_turn)) {
    following_ = false;
    arcing_ = false, arc_turn_ = 0;
    return go_to_goal(bearing);
  }
  return c;
}

}  // namespace hipan
