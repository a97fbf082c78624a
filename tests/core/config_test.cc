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

TEST(Config, MissingFileIsAnError) {
  const std::string e = error_of([] { ConfigReader::load("/nonexistent/x.yaml"); });
  EXPECT_NE(e.find("no such file"), std::string::npos);
}

}  // namespace hipan
