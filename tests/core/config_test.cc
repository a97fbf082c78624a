#include "hipan/core/config.h"

#include <gtest/gtest.h>

#include "hipan/core/error.h"

namespace hipan {

namespace {

std::string error_of(const std::function<void()>& fn) {
  try {
    fn();
  } catch (const Error& e) {
    return e.what();
  }
  return "";
}

}  // namespace

TEST(Config, ReadsValuesAndDefaults) {
  const auto c = ConfigReader::parse("a: 1.5\nb: {c: 3, r: [1, 2]}\nname: x\n", "test.yaml");
  EXPECT_DOUBLE_EQ(c.get_double("a", 0), 1.5);
  EXPECT_DOUBLE_EQ(c.get_double("missing", 7), 7);
  EXPECT_EQ(c.child("b").get_int("c", 0), 3);
  EXPECT_EQ(c.child("b").get_range("r", {0, 0})[1], 2);
  EXPECT_EQ(c.get_string("name", ""), "x");
}

TEST(Config, ErrorsNameTheFileTheFieldAndTheExpectedForm) {
  const auto c = ConfigReader::parse("a: abc\nb: {r: [3, 1], n: -2}\n", "cfg.yaml");
  const std::string e1 = error_of([&] { c.get_double("a", 0); });
  EXPECT_NE(e1.find("cfg.yaml"), std::string::npos);
  EXPECT_NE(e1.find("'a'"), std::string::npos);
  EXPECT_NE(e1.find("a number"), std::string::npos);
  const std::string e2 = error_of([&] { c.child("b").get_range("r", {0, 0}); });
  EXPECT_NE(e2.find("'b.r'"), std::string::npos);
  EXPECT_NE(e2.find("lo <= hi"), std::string::npos);
  const std::string e3 = error_of([&] { c.child("b").get_positive("n", 1); });
  EXPECT_NE(e3.find("positive"), std::string::npos);
}

TEST(Config, MalformedYamlNamesTheLine) {
  const std::string e = error_of([] { ConfigReader::parse("a: 1\nb: [1, 2\n", "bad.yaml"); });
  EXPECT_NE(e.find("bad.yaml"), std::string::npos);
  EXPECT_NE(e.find("malformed YAML"), std::string::npos);
}

// issue #23: a field no reader asked for is a usage error naming the file and the dotted key
TEST(Config, UnknownFieldsAreUsageErrorsNamingTheDottedKey) {
  const std::string text = "a: 1\nb: {c: 2, d: 3}\nitems: [{x: 1}, {x: 2, y: 3}]\nlist: [1, 2]\n";
  {
    const ConfigReader r = ConfigReader::parse(text, "f.yaml");
    (void)r.get_int("a", 0);
    const ConfigReader b = r.child("b");
    (void)b.get_int("c", 0), (void)b.get_int("d", 0);
    for (const ConfigReader& i : r.list("items")) (void)i.get_int("x", 0), (void)i.get_int("y", 0);
    (void)r.get_doubles("list", {});
    EXPECT_NO_THROW(r.check_unknown());
  }
  const ConfigReader r = ConfigReader::parse(text + "typo: 4\n", "f.yaml");
  (void)r.get_int("a", 0);
  const ConfigReader b = r.child("b");
  (void)b.get_int("c", 0);
  for (const ConfigReader& i : r.list("items")) (void)i.get_int("x", 0);
  try {
    r.check_unknown();
    FAIL() << "no error";
  } catch (const UsageError& e) {
    const std::string m = e.what();
    EXPECT_NE(m.find("f.yaml"), std::string::npos) << m;
    EXPECT_NE(m.find("'typo'"), std::string::npos) << m;
    EXPECT_NE(m.find("'b.d'"), std::string::npos) << m;
    EXPECT_NE(m.find("'items[1].y'"), std::string::npos) << m;
    EXPECT_NE(m.find("'list'"), std::string::npos) << m;  // never read at all
    EXPECT_EQ(m.find("'a'"), std::string::npos) << m;
  }
  // a section checked alone answers for itself only
  EXPECT_THROW(b.check_unknown(), UsageError);
  const ConfigReader fresh = ConfigReader::parse(text, "g.yaml");
  const ConfigReader c = fresh.child("b");
  (void)c.get_int("c", 0), (void)c.get_int("d", 0);
  EXPECT_NO_THROW(c.check_unknown());
}

// issue #23: a re-run reads the config files as its record holds them, whatever is on disk now
TEST(Config, ARerunReadsTheRecordedTextOfEachFileItRecorded) {
  const std::string gone = "/nonexistent/recorded.yaml";
  EXPECT_FALSE(ConfigReader::exists(gone));
  ConfigReader::replay_inputs({{gone, "a: 2\n"}});
  EXPECT_TRUE(ConfigReader::exists(gone));
  const ConfigReader r = ConfigReader::load(gone);
  EXPECT_EQ(r.get_int("a", 0), 2);
  // and it is recorded again, so the re-run's own record is the same
  bool recorded = false;
  for (const auto& [path, text] : ConfigReader::loaded_files()) recorded = recorded || (path == gone && text == "a: 2\n");
  EXPECT_TRUE(recorded);
  // files not in the record are read from disk
  EXPECT_NE(error_of([] { ConfigReader::load("/nonexistent/other.yaml"); }).find("no such file"), std::string::npos);
  ConfigReader::replay_inputs({});
  EXPECT_FALSE(ConfigReader::exists(gone));
}

// issue #43: a config names its base and lists only what differs; mappings merge field by field
TEST(Config, ABaseFileOrSectionIsMergedUnderTheFieldsThatDiffer) {
  ConfigReader::replay_inputs({{"/virtual/teacher.yaml", "ppo: {lr: 1}\nenv: {a: 1, b: {c: 2, d: 3}, l: [1, 2]}\n"},
                               {"/virtual/student.yaml", "algorithm: dagger\nenv: {base: \"teacher.yaml:env\", b: {d: 4}, l: [5]}\n"},
                               {"/virtual/whole.yaml", "base: teacher.yaml\nppo: {lr: 2}\n"},
                               {"/virtual/loop.yaml", "base: loop.yaml\na: 1\n"},
                               {"/virtual/bad.yaml", "env: {base: \"teacher.yaml:nothing\"}\n"}});
  const ConfigReader s = ConfigReader::load("/virtual/student.yaml");
  const ConfigReader env = s.child("env");
  EXPECT_EQ(env.get_int("a", 0), 1);                     // from the base section
  EXPECT_EQ(env.child("b").get_int("c", 0), 2);          // merged field by field
  EXPECT_EQ(env.child("b").get_int("d", 0), 4);          // overridden
  EXPECT_EQ(env.get_doubles("l", {}), std::vector<double>{5});  // a list is replaced, not merged
  EXPECT_FALSE(s.has("ppo"));                            // only the section was taken
  EXPECT_FALSE(env.has("base"));
  const ConfigReader w = ConfigReader::load("/virtual/whole.yaml");
  EXPECT_EQ(w.child("ppo").get_int("lr", 0), 2);
  EXPECT_EQ(w.child("env").child("b").get_int("d", 0), 3);
  EXPECT_NE(error_of([] { ConfigReader::load("/virtual/loop.yaml"); }).find("8 deep"), std::string::npos);
  EXPECT_NE(error_of([] { ConfigReader::load("/virtual/bad.yaml"); }).find("no section 'nothing'"), std::string::npos);
  ConfigReader::replay_inputs({});
}

// issue #43: the resolved config holds the file and every default a reader used for an absent field
TEST(Config, TheResolvedConfigHoldsTheDefaultsThatWereUsed) {
  const ConfigReader c = ConfigReader::parse("a: 1\nsub: {x: 2}\nitems: [{k: 1}]\n", "r.yaml");
  EXPECT_EQ(c.get_int("a", 9), 1);
  EXPECT_EQ(c.child("sub").get_int("x", 9), 2);
  EXPECT_DOUBLE_EQ(c.child("sub").get_double("y", 0.5), 0.5);
  EXPECT_EQ(c.child("absent").get_string("name", "n"), "n");
  EXPECT_EQ(c.list("items")[0].get_bool("on", true), true);
  const YAML::Node r = c.resolved();
  EXPECT_EQ(r["a"].as<int>(), 1);
  EXPECT_EQ(r["sub"]["x"].as<int>(), 2);
  EXPECT_DOUBLE_EQ(r["sub"]["y"].as<double>(), 0.5);
  EXPECT_EQ(r["absent"]["name"].as<std::string>(), "n");
  EXPECT_TRUE(r["items"][0]["on"].as<bool>());
  // read again, it gives the same values with no defaults left to use
  const ConfigReader again = ConfigReader::parse(YAML::Dump(r), "again.yaml");
  EXPECT_DOUBLE_EQ(again.child("sub").get_double("y", 7), 0.5);
  EXPECT_EQ(again.child("absent").get_string("name", "other"), "n");
}

// issue #23's fuzzing, finding 3: a list used as a mapping key escaped as yaml-cpp's bad conversion
// when a reader listed the keys; it is refused at parse time, naming the file and the line
TEST(Config, AListOrAMappingUsedAsAKeyIsRefusedNamingTheLine) {
  const std::string e = error_of([] { ConfigReader::parse("a: 1\nweights: {flat: 3, [2.5, 5.0]}\n", "f.yaml"); });
  EXPECT_NE(e.find("f.yaml: line 2"), std::string::npos) << e;
  EXPECT_NE(error_of([] { ConfigReader::parse("b:\n  - {? {x: 1} : 2}\n", "g.yaml"); }).find("g.yaml"), std::string::npos);
  EXPECT_EQ(error_of([] { ConfigReader::parse("a: {b: [1, 2]}\n", "h.yaml"); }), "");
}

TEST(Config, MissingFileIsAnError) {
  const std::string e = error_of([] { ConfigReader::load("/nonexistent/x.yaml"); });
  EXPECT_NE(e.find("no such file"), std::string::npos);
}

}  // namespace hipan
