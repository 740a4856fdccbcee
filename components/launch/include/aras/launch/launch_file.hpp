// A launch file: the set of processes one ARAS system runs (the demo, a multi-process test, a
// developer's bench), in start order, each with its arguments and environment, how it says it
// is ready, and where its output goes. `${NAME}` in any string is a variable: the file's
// `variables:` give defaults, the command line (--set NAME=VALUE) overrides them, and
// `${launch_dir}` is the file's own directory.
#pragma once

#include <map>
#include <string>
#include <vector>

#include "aras/runtime/config.hpp"

namespace aras::launch {

enum class Readiness {
  kNotify,   // READY=1 on its NOTIFY_SOCKET (every ARAS node: the runtime's sd_notify)
  kStarted,  // as soon as it runs
  kHealth,   // its component's aras/health says one of ready_states
};

enum class Output {
  kInherit,  // the launcher's stdout and stderr
  kLog,      // LOG_DIR/NAME.log (stdout and stderr), or discarded without a log directory
};

struct ProcessSpec {
  std::string name;     // unique in the file [-]
  std::string command;  // a path, or a name looked up in --bin directories then PATH [-]
  std::vector<std::string> args;
  std::map<std::string, std::string> environment;  // over the launcher's and the file's [-]
  Readiness ready = Readiness::kNotify;
  // kHealth: the component_name of its aras/health samples (default: the process's name), and
  // the states that count as ready (STARTING, OK, DEGRADED, FAULT; default OK) [-].
  std::string health_component;
  std::vector<std::string> ready_states;
  double ready_timeout = 10.0;  // wall time to become ready before the launch fails [s] > 0
  Output output = Output::kLog;
  // The run ends when this process exits: with its status (0: success) once the others are
  // stopped. Exactly one process of a file is `main`, or none (the run lasts until a signal).
  bool main = false;
  // Processes that start before this one: the launcher's file order already keeps them first;
  // a systemd unit (systemd_units.hpp) is ordered After= them, so independent ones start
  // together. Default: the process before it in the file, none for the first [-].
  std::vector<std::string> after;
  // As a service only (the launcher runs every process with its own priority): its CPU
  // priority under load, systemd's Nice= [-] -20..19 and CPUWeight= [-] 1..10000, and whether
  // aras.target starts it (false: installed, started only when enabled by hand).
  int nice = 0;
  int cpu_weight = 100;
  bool enabled = true;
  // As a service only: a directory under /var/lib it may write (systemd's StateDirectory=, made
  // for it and owned by its user; everything else is read-only), "" for none [-].
  std::string state_directory;
};

struct LaunchPlan {
  std::map<std::string, std::string> environment;  // for every process [-]
  std::vector<ProcessSpec> processes;              // in start order
  double stop_timeout = 5.0;                       // SIGTERM to SIGKILL, per process [s] > 0
};

// The file's keys: `variables` (NAME: default), `environment` (NAME: value), `stop_timeout`, and
// `processes` (NAME: {command, args (a list), environment, ready: notify|started|health,
// health_component, ready_states, ready_timeout, output: inherit|log, main, after (a list of
// processes earlier in the file), nice, cpu_weight, enabled, state_directory}), started in the
// file's order. `overrides` replace variables' defaults (and may only name declared variables); a
// variable used but never given, an unknown key or a second `main` throws runtime::ConfigError
// naming file and key.
LaunchPlan load_launch_file(const std::string& path,
                            const std::map<std::string, std::string>& overrides);

// `${NAME}` replaced from `variables`; ConfigError (naming `where`) for an unknown one.
std::string substitute(const std::string& text, const std::map<std::string, std::string>& variables,
                       const std::string& where);

}  // namespace aras::launch
