#include "aras/runtime/config.hpp"

#include <gtest/gtest.h>

#include <cstdio>
#include <fstream>
#include <functional>

#include "aras/runtime/node.hpp"

namespace aras::runtime {
namespace {

std::string error_of(const std::function<void()>& action) {
  try {
    action();
  } catch (const ConfigError& e) {
    return e.what();
  }
  return "";
}

TEST(Config, ReadsValuesWithinRange) {
  const auto config = ConfigNode::from_string(
      "planner:\n  rate: 10\n  name: cw\n  warm_start: true\n  nodes: 120\n", "cw.yaml");
  const auto planner = config.child("planner");
  EXPECT_DOUBLE_EQ(planner.number("rate", 0.1, 100), 10.0);
  EXPECT_EQ(planner.text("name"), "cw");
  EXPECT_TRUE(planner.flag_or("warm_start", false));
  EXPECT_EQ(planner.integer("nodes", 100, 1000), 120);
  EXPECT_DOUBLE_EQ(planner.number_or("absent", 2.5, 0, 10), 2.5);
  EXPECT_NO_THROW(config.finish());
}

TEST(Config, SetReplacesOrAddsAValueAndTheComponentStillJudgesIt) {
  const auto config = ConfigNode::from_string("map: a.xodr\nplanner:\n  rate: 10\n", "road.yaml");
  config.set("map=/maps/b.xodr");
  config.set("planner.rate=20");
  config.set("ahead.length=300");
  EXPECT_EQ(config.text("map"), "/maps/b.xodr");
  EXPECT_DOUBLE_EQ(config.child("planner").number("rate", 1, 100), 20.0);
  EXPECT_DOUBLE_EQ(config.child("ahead").number("length", 1, 1000), 300.0);
  EXPECT_NO_THROW(config.finish());

  const auto typo = ConfigNode::from_string("rate: 10\n", "cw.yaml");
  typo.set("rat=20");
  typo.number("rate", 1, 100);
  EXPECT_EQ(error_of([&] { typo.finish(); }), "cw.yaml: rat: unknown key");
  EXPECT_NE(error_of([&] { typo.set("rate.x=1"); }).find("a value, not a section"),
            std::string::npos);
  EXPECT_NE(error_of([&] { typo.set("rate"); }).find("expected KEY=VALUE"), std::string::npos);
}

TEST(Config, MissingFileNamesTheFile) {
  EXPECT_EQ(error_of([] { ConfigNode::load_file("/nonexistent/cw.yaml"); }),
            "/nonexistent/cw.yaml: cannot open: No such file or directory (a configuration file)");
  EXPECT_EQ(error_of([] { ConfigNode::load_file("/tmp"); }),
            "/tmp: is a directory, not a file (a configuration file)");
  EXPECT_EQ(error_of([] { ConfigNode::load_file("/dev/null"); }),
            "/dev/null: is not a regular file (a configuration file)");
}

TEST(Config, ADuplicatedKeyIsNamedWithBothLines) {
  EXPECT_EQ(error_of([] { ConfigNode::from_string("rate: 10\nother: 1\nrate: 20\n", "cw.yaml"); }),
            "cw.yaml:3: rate: given twice (first on line 1)");
  EXPECT_EQ(error_of([] {
              ConfigNode::from_string("planner:\n  nodes: 101\n  nodes: 201\n", "cw.yaml");
            }),
            "cw.yaml:3: planner.nodes: given twice (first on line 2)");
}

TEST(Config, SyntaxErrorNamesFileAndLine) {
  const std::string error =
      error_of([] { ConfigNode::from_string("a: 1\nb: [1, 2\n", "bad.yaml"); });
  EXPECT_EQ(error.rfind("bad.yaml:", 0), 0u) << error;
  EXPECT_NE(error.find("YAML syntax error"), std::string::npos) << error;
}

TEST(Config, OutOfRangeNamesFileKeyAndRange) {
  const auto config = ConfigNode::from_string("planner:\n  rate: 0\n", "cw.yaml");
  EXPECT_EQ(error_of([&] { config.child("planner").number("rate", 0.1, 100); }),
            "cw.yaml: planner.rate: 0 is out of range [0.1, 100]");
}

TEST(Config, NotANumber) {
  const auto config = ConfigNode::from_string("rate: fast\nnan: .nan\n", "cw.yaml");
  EXPECT_EQ(error_of([&] { config.number("rate", 0, 1); }),
            "cw.yaml: rate: 'fast' is not a finite number");
  EXPECT_EQ(error_of([&] { config.number("nan", 0, 1); }),
            "cw.yaml: nan: '.nan' is not a finite number");
}

TEST(Config, MissingKeyAndWrongShape) {
  const auto config = ConfigNode::from_string("planner: 3\nlist: [1, 2]\n", "cw.yaml");
  EXPECT_EQ(error_of([&] { config.number("rate", 0, 1); }), "cw.yaml: rate: missing value");
  EXPECT_EQ(error_of([&] { config.child("planner"); }), "cw.yaml: planner: must be a mapping");
  EXPECT_EQ(error_of([&] { config.number("list", 0, 1); }),
            "cw.yaml: list: must be a single value");
}

TEST(Config, UnknownKeyIsRejectedWithItsPath) {
  const auto config =
      ConfigNode::from_string("planner:\n  rate: 10\n  rtae: 5\nother: 1\n", "cw.yaml");
  config.child("planner").number("rate", 0, 100);
  config.number("other", 0, 10);
  EXPECT_EQ(error_of([&] { config.finish(); }), "cw.yaml: planner.rtae: unknown key");
}

TEST(Config, ChoiceAndFlag) {
  const auto config = ConfigNode::from_string("profile: daring\nwarm: yes\n", "cw.yaml");
  EXPECT_EQ(error_of([&] {
              config.choice("profile", {"novice", "normal", "expert"});
            }),
            "cw.yaml: profile: 'daring' is not one of novice, normal, expert");
  EXPECT_EQ(error_of([&] { config.flag_or("warm", false); }),
            "cw.yaml: warm: 'yes' is not true or false");
}

TEST(Config, NodeOptionsFromNodeSection) {
  const auto config = ConfigNode::from_string(
      "node:\n  health_period: 0.5\n  startup_timeout: 3\n  domain_id: 7\n", "road.yaml");
  const NodeOptions options = load_node_options(config, "road");
  EXPECT_EQ(options.component, "road");
  EXPECT_DOUBLE_EQ(options.health_period, 0.5);
  EXPECT_DOUBLE_EQ(options.startup_timeout, 3.0);
  EXPECT_NO_THROW(config.finish());
}

TEST(Config, NodeOptionsRejectBadValues) {
  const auto config = ConfigNode::from_string("node:\n  health_period: -1\n", "road.yaml");
  EXPECT_EQ(error_of([&] { load_node_options(config, "road"); }),
            "road.yaml: node.health_period: -1 is out of range [0.05, 60]");
}

}  // namespace
}  // namespace aras::runtime
