#include "aras/runtime/cli.hpp"

#include <gtest/gtest.h>

#include <optional>
#include <string>
#include <vector>

#include "aras/runtime/config.hpp"
#include "aras/runtime/paths.hpp"

namespace {

using aras::runtime::UserError;

// A tool shaped like aras-topic: a common option, two commands, one with a positional.
struct Tool {
  std::unique_ptr<CLI::App> app = aras::runtime::make_cli("aras-test", "usage: aras-test ...");
  double step = 1.0;
  std::optional<double> s;
  std::int64_t count = 0;
  std::string topic;
  bool json = false;
  CLI::App* list = nullptr;
  CLI::App* echo = nullptr;

  Tool() {
    app->add_option("--step", step, "step [m]")->check(aras::runtime::number_in(1e-6, 10.0));
    app->add_option("--s", s, "station [m]")->check(aras::runtime::any_number());
    list = app->add_subcommand("list", "list things");
    list->add_flag("--json", json, "JSON lines");
    echo = app->add_subcommand("echo", "print one thing");
    echo->add_option("TOPIC", topic, "topic")->required();
    echo->add_option("--count", count, "how many")
        ->check(aras::runtime::integer_in(1, 1'000'000'000'000));
  }
};

// The message parse_cli() throws for `args`; empty when parsing succeeds.
std::string error_of(CLI::App& app, std::vector<const char*> args) {
  args.insert(args.begin(), "aras-test");
  try {
    aras::runtime::parse_cli(app, static_cast<int>(args.size()), args.data());
  } catch (const UserError& e) {
    return e.what();
  }
  return "";
}

std::string error_of(Tool& tool, std::vector<const char*> args) {
  return error_of(*tool.app, std::move(args));
}

std::string error_of(std::vector<const char*> args) {
  Tool tool;
  return error_of(tool, std::move(args));
}

TEST(Cli, ParsesIntoTheVariables) {
  Tool tool;
  EXPECT_EQ(error_of(tool, {"--step", "0.5", "echo", "aras/imu", "--count", "3", "--s", "-2"}), "");
  EXPECT_EQ(tool.step, 0.5);
  EXPECT_EQ(tool.topic, "aras/imu");
  EXPECT_EQ(tool.count, 3);
  ASSERT_TRUE(tool.s.has_value());
  EXPECT_EQ(*tool.s, -2.0);
  EXPECT_TRUE(tool.echo->parsed());
  EXPECT_FALSE(tool.list->parsed());
}

TEST(Cli, LastValueOfARepeatedFlagWins) {
  Tool tool;
  EXPECT_EQ(error_of(tool, {"--step", "2", "--step", "3", "list"}), "");
  EXPECT_EQ(tool.step, 3.0);
}

TEST(Cli, WordsNobodyExpectsAreNamed) {
  EXPECT_EQ(error_of({"list", "--bogus"}), "unknown option --bogus");
  EXPECT_EQ(error_of({"list", "--bogus=3"}), "unknown option --bogus");
  EXPECT_EQ(error_of({"list", "stray"}), "unexpected argument 'stray'");
  EXPECT_EQ(error_of({"frob"}), "unknown command 'frob' (list or echo)");
  EXPECT_EQ(error_of({"list", "echo"}), "unexpected argument 'echo'");
  // Reported before what the unknown word may have caused (here a missing TOPIC).
  EXPECT_EQ(error_of({"echo", "--bogus"}), "unknown option --bogus");
}

TEST(Cli, MissingPiecesAreNamed) {
  EXPECT_EQ(error_of({"list", "--step"}), "--step: missing value");
  EXPECT_EQ(error_of({"echo"}), "TOPIC is required");
  EXPECT_EQ(error_of({}), "missing command (list or echo)");
}

TEST(Cli, NumbersAreWholeFiniteAndInRange) {
  EXPECT_EQ(error_of({"--step", "1e-6x", "list"}), "--step: '1e-6x' is not a number");
  EXPECT_EQ(error_of({"--step", "", "list"}), "--step: '' is not a number");
  EXPECT_EQ(error_of({"--step", " 1", "list"}), "--step: ' 1' is not a number");
  EXPECT_EQ(error_of({"--step", "inf", "list"}), "--step: 'inf' is not a finite number");
  EXPECT_EQ(error_of({"--step", "20", "list"}), "--step: 20 is out of range [1e-06, 10]");
  EXPECT_EQ(error_of({"--step", "1e-6", "list"}), "");
  EXPECT_EQ(error_of({"--s", "nan", "list"}), "--s: 'nan' is not a finite number");
}

TEST(Cli, IntegersAreDecimal) {
  EXPECT_EQ(error_of({"echo", "t", "--count", "many"}), "--count: 'many' is not an integer");
  EXPECT_EQ(error_of({"echo", "t", "--count", "1.5"}), "--count: '1.5' is not an integer");
  EXPECT_EQ(error_of({"echo", "t", "--count", "0x10"}), "--count: '0x10' is not an integer");
  EXPECT_EQ(error_of({"echo", "t", "--count", "010"}), "--count: '010' is not an integer");
  EXPECT_EQ(error_of({"echo", "t", "--count", "0"}),
            "--count: 0 is out of range [1, 1000000000000]");
  EXPECT_EQ(error_of({"echo", "t", "--count", "99999999999999999999"}),
            "--count: 99999999999999999999 is out of range [1, 1000000000000]");
  Tool tool;
  EXPECT_EQ(error_of(tool, {"echo", "t", "--count", "1000000000000"}), "");
  EXPECT_EQ(tool.count, 1'000'000'000'000);
}

TEST(Cli, PositiveMeansAboveZero) {
  auto app = aras::runtime::make_cli("aras-test", "usage: aras-test --length L");
  double length = 1.0;
  app->add_option("--length", length)->check(aras::runtime::positive());
  EXPECT_EQ(error_of(*app, {"--length", "0"}), "--length: 0 is not positive");
  EXPECT_EQ(error_of(*app, {"--length", "-1"}), "--length: -1 is not positive");
  EXPECT_EQ(error_of(*app, {"--length", "1e-300"}), "");
  EXPECT_EQ(length, 1e-300);
}

TEST(Cli, HelpShowsTheSynopsisAndReadableRanges) {
  Tool tool;
  const char* args[] = {"aras-test", "--help"};
  EXPECT_THROW(aras::runtime::parse_cli(*tool.app, 2, args), CLI::CallForHelp);
  const std::string help = tool.app->help();
  EXPECT_EQ(help.rfind("usage: aras-test ...\n", 0), 0u) << help;
  EXPECT_NE(help.find("in [1e-06, 10]"), std::string::npos) << help;
  EXPECT_EQ(help.find("Usage:"), std::string::npos) << help;
}

int run(Tool& tool, std::vector<const char*> args, const std::function<int()>& body) {
  args.insert(args.begin(), "aras-test");
  return aras::runtime::run_cli(*tool.app, static_cast<int>(args.size()), args.data(), body);
}

TEST(Cli, ExitCodesOfEveryProgram) {
  Tool tool;
  testing::internal::CaptureStdout();
  testing::internal::CaptureStderr();
  EXPECT_EQ(run(tool, {"--help"}, [] { return 5; }), 0);
  EXPECT_EQ(testing::internal::GetCapturedStderr(), "");
  EXPECT_NE(testing::internal::GetCapturedStdout().find("usage: aras-test"), std::string::npos);

  Tool second;
  testing::internal::CaptureStderr();
  EXPECT_EQ(run(second, {"--nope"}, [] { return 5; }), 2);
  EXPECT_EQ(testing::internal::GetCapturedStderr(), "aras-test: unknown option --nope\n");

  Tool third;
  testing::internal::CaptureStderr();
  EXPECT_EQ(
      run(third, {"list"}, []() -> int { throw aras::runtime::ConfigError("a.yaml: x: bad"); }), 2);
  EXPECT_EQ(testing::internal::GetCapturedStderr(), "aras-test: a.yaml: x: bad\n");

  Tool fourth;
  testing::internal::CaptureStderr();
  EXPECT_EQ(run(fourth, {"list"}, []() -> int { throw std::runtime_error("socket: gone"); }), 1);
  EXPECT_EQ(testing::internal::GetCapturedStderr(), "aras-test: socket: gone\n");

  Tool fifth;
  EXPECT_EQ(run(fifth, {"list"}, [] { return 5; }), 5);
}

TEST(Cli, ConfigFileDefaultsToTheConfigDirectory) {
  auto app = aras::runtime::make_cli("aras-test", "usage: aras-test [--config FILE]");
  std::string file;
  aras::runtime::add_config_option(*app, file, "road/road.yaml");
  EXPECT_EQ(error_of(*app, {}), "");
  EXPECT_EQ(file, aras::runtime::config_dir() + "/road/road.yaml");
  EXPECT_EQ(error_of(*app, {"--config", "/tmp/x.yaml"}), "");
  EXPECT_EQ(file, "/tmp/x.yaml");
}

}  // namespace

namespace aras::runtime {
namespace {

// An installed binary finds the configuration where `cmake --install` put it for its prefix; a
// build-tree binary (not in a bin directory) has none and uses the source tree's.
TEST(Paths, InstalledConfigurationIsBesideThePrefix) {
  EXPECT_EQ(installed_config_dir("/usr/bin/aras-cw"), "/etc/aras");
  EXPECT_EQ(installed_config_dir("/usr/local/bin/aras-cw"), "/usr/local/etc/aras");
  EXPECT_EQ(installed_config_dir("/tmp/stage/opt/aras/bin/aras-hmi"),
            "/tmp/stage/opt/aras/etc/aras");
  EXPECT_EQ(installed_config_dir("/work/build/components/cw/aras-cw"), "");
  EXPECT_EQ(install_prefix("/opt/aras/bin/aras-eval"), "/opt/aras");
  EXPECT_EQ(install_prefix("/work/build/components/eval/aras-eval"), "");
}

}  // namespace
}  // namespace aras::runtime
