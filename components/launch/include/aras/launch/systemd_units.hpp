// The systemd units of a launch file: on the vehicle each process of config/launch/vehicle.yaml
// runs as a service of its own, from the same process list the launcher runs on a bench, so the
// two never drift. One `aras-NAME.service` per process (NAME with '_' as '-') and `aras.target`:
// every service is PartOf= and WantedBy= the target and ordered After= the processes its `after`
// names; Type=notify (the runtime sends READY=1 and serves WatchdogSec=), Restart=on-failure, one
// static system user, the Fast DDS shared-memory files of dead processes removed before each
// start, and a sandbox: read-only system, no capabilities, only the socket families the bus and
// the CAN bus need.
#pragma once

#include <string>
#include <vector>

#include "aras/launch/launch_file.hpp"

namespace aras::launch {

struct SystemdOptions {
  std::string bindir = "/usr/bin";  // where a command without '/' is installed [-]
  std::string user = "aras";        // the one static system user (and group) of every service [-]
  // Read by every unit if it exists, for what one ECU changes on all of them (its DDS profile,
  // ARAS_DOMAIN_ID) without editing units [-].
  std::string environment_file = "/etc/aras/aras.env";
  std::string source = "config/launch/vehicle.yaml";  // the launch file, named in each header [-]
  double watchdog = 3.0;       // WatchdogSec=: the runtime beats every half of it [s] > 0
  double restart_delay = 0.5;  // RestartSec= after a failure [s] >= 0
};

struct UnitFile {
  std::string name;  // file name: aras-NAME.service, aras.target, aras.preset [-]
  std::string text;  // its contents [-]
};

// The services, the target, and a preset (systemd.preset: enable the target and every service
// but those `enabled: false`), in the file's order.
std::vector<UnitFile> systemd_units(const LaunchPlan& plan, const SystemdOptions& options);

// The unit name of a process: "speed_alert" -> "aras-speed-alert.service".
std::string service_name(const std::string& process);

}  // namespace aras::launch
