// the benchmark's diagnostics (issue #44): what separates a missing skill from
// a missing strategy. SR by how much of a detour a task needs (l over the
// straight-line distance), time-outs by what the robot did in them (circling,
// pinned, wandering), and privileged sub-goals along the planner's path for
// navigators that take a goal (`eval nav --guide-every D`).
#pragma once

#include <array>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "hipan/body/response.h"

#include "hipan/core/math.h"

namespace hipan {

struct EpisodeRecord;
struct NavTask;
struct TrajectorySample;
class Planner;

/// l / straight buckets: < 1.1, 1.1-1.3, 1.3-1.6, 1.6-2, > 2.
inline constexpr int kDetourBuckets = 5;
const std::array<const char*, kDetourBuckets>& detour_bucket_names();
/// The bucket of a task whose shortest feasible path is `ratio` times its straight-line distance.
int detour_bucket(double ratio);

/// What a timed-out episode did in its second half: stayed within kConfinedRadius of where it was
/// on average and travelled at least kCirclingPath (circling: it loops), stayed so and travelled
/// less (pinned: stuck against something), or went further (wandering). kNone for other outcomes.
enum class TimeoutKind { kNone, kCircling, kPinned, kWandering };
inline constexpr double kConfinedRadius = 2.0;  // m (issue #44: "the last half within a 2 m radius")
inline constexpr double kCirclingPath = 2.0;    // m travelled in the second half
const char* timeout_kind_name(TimeoutKind k);   // "", "circling", "pinned", "wandering"
TimeoutKind timeout_kind_from_name(const std::string& name);
/// The kind of a time-out from its trajectory (timed samples, the start's included).
TimeoutKind classify_timeout(const std::vector<TrajectorySample>& trajectory);

/// Per method and tier over all its episodes, and per family: the episodes and arrivals of each
/// detour bucket, and the time-outs by kind (% of episodes).
nlohmann::json diagnostics_json(const std::vector<EpisodeRecord>& episodes);
/// The same as a markdown table: a row per method (tier), SR per bucket (with its episodes) and
/// the time-outs by kind.
std::string diagnostics_table(const std::vector<EpisodeRecord>& episodes);

/// The body tier's knock hazard measured on physics-tier episodes (issue #45): every collision a
/// trial in the cell of its approach (speed, height) on `grid`'s edges, and a fall within
/// grid.window s of a collision's onset (the last one before the fall) its failure. A cell with
/// fewer than `min_collisions` takes its speed row's pooled share, and a row with too few the whole
/// table's; `collisions` keeps each cell's own count. Episodes of other tiers are left out; none on
/// the physics tier is an Error.
KnockHazard measure_knock_hazard(const std::vector<EpisodeRecord>& episodes, const KnockHazard& grid,
                                 int min_collisions = 20);
/// The table as markdown: a row per speed cell, a column per height cell, share (collisions).
std::string knock_hazard_table(const KnockHazard& k);

/// Privileged sub-goals every `every` metres along the planner's gvd path from the task's start to
/// its goal, ending at the goal (the path-guided curriculum's placement); the goal alone when there
/// is no path.
std::vector<Vec2> guide_subgoals(const Planner& planner, const NavTask& task, double every);

}  // namespace hipan
