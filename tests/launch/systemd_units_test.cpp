// The systemd units of a launch file: ordering from `after`, the service-only keys, quoting of
// arguments and environment as systemd reads them, the preset, and the keys' errors.
#include "aras/launch/systemd_units.hpp"

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>

namespace aras::launch {
namespace {

LaunchPlan plan_of(const std::string& text) {
  const auto dir = std::filesystem::temp_directory_path() / "aras_systemd_units_test";
  std::filesystem::create_directories(dir);
  const std::string path = (dir / "vehicle.yaml").string();
  std::ofstream(path) << text;
  return load_launch_file(path, {});
}

const UnitFile& unit(const std::vector<UnitFile>& units, const std::string& name) {
  for (const UnitFile& u : units) {
    if (u.name == name) return u;
  }
  throw std::runtime_error("no unit " + name);
}

bool has_line(const UnitFile& unit, const std::string& line) {
  return ("\n" + unit.text).find("\n" + line + "\n") != std::string::npos;
}

TEST(SystemdUnits, OrderedByAfterOrTheFilesOrder) {
  const auto units =
      systemd_units(plan_of("processes:\n"
                            "  gateway: {command: aras-gateway}\n"
                            "  fusion: {command: aras-fusion}\n"
                            "  cw: {command: aras-cw}\n"
                            "  speed_alert: {command: aras-speed-alert, "
                            "after: [fusion]}\n"
                            "  hmi: {command: aras-hmi, after: [cw, speed_alert]}\n"),
                    SystemdOptions{});
  ASSERT_EQ(units.size(), 7u);  // five services, the target, the preset
  EXPECT_TRUE(has_line(unit(units, "aras-gateway.service"), "After=network-online.target"));
  EXPECT_TRUE(has_line(unit(units, "aras-fusion.service"),
                       "After=network-online.target aras-gateway.service"));
  EXPECT_TRUE(
      has_line(unit(units, "aras-cw.service"), "After=network-online.target aras-fusion.service"));
  EXPECT_TRUE(has_line(unit(units, "aras-speed-alert.service"),
                       "After=network-online.target aras-fusion.service"));
  EXPECT_TRUE(has_line(unit(units, "aras-hmi.service"),
                       "After=network-online.target aras-cw.service aras-speed-alert.service"));
  for (const UnitFile& u : units) {
    if (u.name.size() < 8 || u.name.compare(u.name.size() - 8, 8, ".service") != 0) continue;
    EXPECT_TRUE(has_line(u, "PartOf=aras.target")) << u.name;
    EXPECT_TRUE(has_line(u, "WantedBy=aras.target")) << u.name;
    EXPECT_TRUE(has_line(u, "Type=notify")) << u.name;
    EXPECT_TRUE(has_line(u, "WatchdogSec=3s")) << u.name;
    EXPECT_TRUE(has_line(u, "Restart=on-failure")) << u.name;
    EXPECT_TRUE(has_line(u, "User=aras")) << u.name;
    EXPECT_TRUE(has_line(u, "CapabilityBoundingSet=")) << u.name;
    EXPECT_TRUE(has_line(u, "ExecStartPre=/usr/bin/aras-shm-clean")) << u.name;
  }
  EXPECT_TRUE(has_line(unit(units, "aras.target"), "WantedBy=multi-user.target"));
}

TEST(SystemdUnits, ServiceKeysArgumentsAndEnvironmentAsSystemdReadsThem) {
  SystemdOptions options;
  options.bindir = "/opt/aras/bin";
  options.watchdog = 1.5;
  const auto units = systemd_units(
      plan_of("environment: {ARAS_CLOCK: wall, GONE: ''}\n"
              "stop_timeout: 2.5\n"
              "processes:\n"
              "  record:\n"
              "    command: aras-record\n"
              "    args: [--output, '/var/lib/a b/x.mcap', --meta, 'cost=5% of $HOME', plain]\n"
              "    environment: {NOTE: 'say \"hi\" at 100%'}\n"
              "    nice: -7\n"
              "    cpu_weight: 50\n"
              "    enabled: false\n"
              "    state_directory: aras/recordings\n"
              "  bench: {command: ./local-tool, ready: started}\n"),
      options);
  const UnitFile& record = unit(units, "aras-record.service");
  EXPECT_TRUE(has_line(record,
                       "ExecStart=/opt/aras/bin/aras-record --output \"/var/lib/a b/x.mcap\""
                       " --meta \"cost=5%% of $$HOME\" plain"))
      << record.text;
  EXPECT_TRUE(has_line(record, "Environment=\"NOTE=say \\\"hi\\\" at 100%%\"")) << record.text;
  EXPECT_TRUE(has_line(record, "Environment=ARAS_CLOCK=wall")) << record.text;
  EXPECT_EQ(record.text.find("GONE"), std::string::npos);  // "" removes a variable
  EXPECT_TRUE(has_line(record, "Nice=-7"));
  EXPECT_TRUE(has_line(record, "CPUWeight=50"));
  EXPECT_TRUE(has_line(record, "StateDirectory=aras/recordings"));
  EXPECT_TRUE(has_line(record, "WatchdogSec=1500ms"));
  EXPECT_TRUE(has_line(record, "TimeoutStopSec=2500ms"));
  EXPECT_TRUE(has_line(record, "ExecStartPre=/opt/aras/bin/aras-shm-clean"));
  const UnitFile& bench = unit(units, "aras-bench.service");
  EXPECT_TRUE(has_line(bench, "Type=exec"));
  EXPECT_TRUE(has_line(bench, "ExecStart=./local-tool"));
  EXPECT_EQ(bench.text.find("WatchdogSec"), std::string::npos);  // it may not notify
  const UnitFile& preset = unit(units, "aras.preset");
  EXPECT_TRUE(has_line(preset, "enable aras.target"));
  EXPECT_TRUE(has_line(preset, "disable aras-record.service"));
  EXPECT_TRUE(has_line(preset, "enable aras-bench.service"));
}

TEST(SystemdUnits, ServiceKeysOutOfRangeAreErrorsNamingFileAndKey) {
  const auto error_of = [](const std::string& text) -> std::string {
    try {
      plan_of(text);
    } catch (const runtime::ConfigError& e) {
      return e.what();
    }
    return "";
  };
  EXPECT_NE(error_of("processes:\n  a: {command: x, after: [b]}\n  b: {command: y}\n")
                .find("processes.a.after: 'b' is not a process earlier in the file"),
            std::string::npos);
  EXPECT_NE(error_of("processes:\n  a: {command: x, nice: -21}\n").find("processes.a.nice"),
            std::string::npos);
  EXPECT_NE(
      error_of("processes:\n  a: {command: x, cpu_weight: 0}\n").find("processes.a.cpu_weight"),
      std::string::npos);
  EXPECT_NE(error_of("processes:\n  a: {command: x, state_directory: ../etc}\n")
                .find("is not a relative path under /var/lib"),
            std::string::npos);
}

}  // namespace
}  // namespace aras::launch
