#include "hipan/nav/navigator.h"

#include <fmt/format.h>

#include <functional>
#include <nlohmann/json.hpp>

#include "hipan/rl/policy_file.h"

#include "hipan/core/error.h"
#include "hipan/nav/classical.h"
#include "hipan/nav/hipan_student.h"
#include "hipan/nav/hipan_teacher.h"
#include "hipan/nav/oracle.h"

namespace hipan {

namespace {

// one registered method: how to make it from its configs/nav/navigators.yaml section, and for a
// learned one, its shipped policy and the loader that checks a file is of its kind
struct Entry {
  std::string name;
  std::function<std::unique_ptr<Navigator>(const ConfigReader& section, const NavContext& context)> make;
  std::function<std::filesystem::path()> default_policy;  // empty: the method takes no policy
  std::function<std::shared_ptr<const PolicyFile>(const std::filesystem::path&)> load_policy;
};

std::function<std::unique_ptr<Navigator>(const ConfigReader&, const NavContext&)> classical(ClassicalNavigator::Kind kind) {
  return [kind](const ConfigReader& c, const NavContext& context) {
    return std::make_unique<ClassicalNavigator>(kind, ClassicalConfig::from_config(c), context);
  };
}

const std::vector<Entry>& registry() {
  static const std::vector<Entry> r{
      {"oracle",
       [](const ConfigReader& c, const NavContext& context) {
         return std::make_unique<OracleNavigator>(OracleConfig::from_config(c), context);
       },
       {}, {}},
      {"bug", classical(ClassicalNavigator::Kind::kBug), {}, {}},
      {"wall-following", classical(ClassicalNavigator::Kind::kWallFollowing), {}, {}},
      {"goal-wall-following", classical(ClassicalNavigator::Kind::kGoalWallFollowing), {}, {}},
      {"hipan-teacher",
       [](const ConfigReader&, const NavContext& context) {
         return std::make_unique<HipanTeacherNavigator>(context.policy ? context.policy
                                                                       : load_teacher_policy(default_teacher_policy()));
       },
       default_teacher_policy, load_teacher_policy},
      {"hipan",
       [](const ConfigReader&, const NavContext& context) {
         return std::make_unique<HipanStudentNavigator>(context.policy ? context.policy
                                                                       : load_student_policy(default_student_policy()));
       },
       default_student_policy, load_student_policy},
  };
  return r;
}

const Entry& entry(const std::string& name) {
  for (const Entry& e : registry()) {
    if (e.name == name) return e;
  }
  throw UsageError(fmt::format("unknown method '{}' (known: {})", name, fmt::join(navigator_names(), ", ")));
}

}  // namespace

CameraConfig fitted_camera(CameraConfig c, const NavNeeds& needs) {
  if (needs.camera_width > 0) c.width = needs.camera_width, c.height = needs.camera_height;
  if (needs.hfov_deg > 0) c.hfov_deg = needs.hfov_deg, c.vfov_deg = needs.vfov_deg;
  if (needs.clip > 0) c.clip = needs.clip;
  return c;
}

CommandMap policy_command_map(const PolicyFile& policy) {
  const std::string md = policy.metadata("navigation", "{}");
  try {
    const nlohmann::json j = nlohmann::json::parse(md);
    if (!j.contains("action")) return CommandMap::spec();
    const auto centre = j["action"].at("centre").get<std::vector<double>>();
    const auto half = j["action"].at("half_width").get<std::vector<double>>();
    if (centre.size() != kNumCommands || half.size() != kNumCommands) throw Error("five channels expected");
    CommandMap m;
    std::copy(centre.begin(), centre.end(), m.centre.begin());
    std::copy(half.begin(), half.end(), m.half_width.begin());
    return m;
  } catch (const std::exception& e) {
    throw Error(fmt::format("{}: its 'navigation' metadata's action mapping is malformed ({})", policy.origin(), e.what()));
  }
}

std::vector<std::string> navigator_names() {
  std::vector<std::string> names;
  for (const Entry& e : registry()) names.push_back(e.name);
  return names;
}

void check_navigator_name(const std::string& name) { (void)entry(name); }

std::shared_ptr<const PolicyFile> load_navigator_policy(const std::string& name, const std::string& given,
                                                        std::filesystem::path* loaded) {
  const Entry& e = entry(name);
  if (!e.default_policy) {
    if (!given.empty()) throw UsageError(fmt::format("--policy: method '{}' takes no policy file", name));
    if (loaded != nullptr) loaded->clear();
    return nullptr;
  }
  const std::filesystem::path file = given.empty() ? e.default_policy() : std::filesystem::path(given);
  if (loaded != nullptr) *loaded = file;
  return e.load_policy(file);
}

std::unique_ptr<Navigator> make_navigator(const std::string& name, const NavContext& context) {
  const Entry& e = entry(name);
  // each method reads its own section, whose every field it must know
  const ConfigReader root = ConfigReader::load(
      context.navigators_file.empty() ? config_dir() / "nav" / "navigators.yaml" : context.navigators_file);
  const ConfigReader c = root.child(name);
  auto nav = e.make(c, context);
  c.check_unknown();
  return nav;
}

}  // namespace hipan
