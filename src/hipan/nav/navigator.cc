#include "hipan/nav/navigator.h"

#include <fmt/format.h>

#include "hipan/core/error.h"
#include "hipan/nav/classical.h"
#include "hipan/nav/hipan_student.h"
#include "hipan/nav/hipan_teacher.h"
#include "hipan/nav/oracle.h"
#include "hipan/world/family.h"

namespace hipan {

std::vector<std::string> navigator_names() { return {"oracle", "bug", "wall-following", "goal-wall-following", "hipan-teacher", "hipan"}; }

std::unique_ptr<Navigator> make_navigator(const std::string& name, const NavContext& context) {
  const auto file = config_dir() / "nav" / "navigators.yaml";
  const ConfigReader root = ConfigReader::load(file);
  // each method reads its own section, whose every field it must know
  auto checked = [&](auto make) -> std::unique_ptr<Navigator> {
    const ConfigReader c = root.child(name);
    auto nav = make(c);
    c.check_unknown();
    return nav;
  };
  auto classical = [&](ClassicalNavigator::Kind kind) {
    return checked([&](const ConfigReader& c) {
      return std::make_unique<ClassicalNavigator>(kind, ClassicalConfig::from_config(c), context);
    });
  };
  if (name == "oracle") {
    return checked(
        [&](const ConfigReader& c) { return std::make_unique<OracleNavigator>(OracleConfig::from_config(c), context); });
  }
  if (name == "bug") return classical(ClassicalNavigator::Kind::kBug);
  if (name == "wall-following") return classical(ClassicalNavigator::Kind::kWallFollowing);
  if (name == "goal-wall-following") return classical(ClassicalNavigator::Kind::kGoalWallFollowing);
  if (name == "hipan") {
    return std::make_unique<HipanStudentNavigator>(context.policy ? context.policy
                                                                  : load_student_policy(default_student_policy()));
  }
  if (name == "hipan-teacher") {
    return std::make_unique<HipanTeacherNavigator>(context.policy ? context.policy
                                                                  : load_teacher_policy(default_teacher_policy()));
  }
  throw UsageError(fmt::format("unknown method '{}' (known: {})", name, fmt::join(navigator_names(), ", ")));
}

}  // namespace hipan
