#include "aras/launch/launch_file.hpp"

#include <algorithm>
#include <filesystem>

namespace aras::launch {

std::string substitute(const std::string& text, const std::map<std::string, std::string>& variables,
                       const std::string& where) {
  std::string out;
  std::size_t at = 0;
  while (true) {
    const std::size_t open = text.find("${", at);
    if (open == std::string::npos) break;
    const std::size_t close = text.find('}', open);
    if (close == std::string::npos)
      throw runtime::ConfigError(where + ": unclosed ${ in '" + text + "'");
    const std::string name = text.substr(open + 2, close - open - 2);
    const auto value = variables.find(name);
    if (value == variables.end())
      throw runtime::ConfigError(where + ": no variable '" + name + "'");
    out += text.substr(at, open - at) + value->second;
    at = close + 1;
  }
  return out + text.substr(at);
}

namespace {

std::map<std::string, std::string> load_environment(
    const runtime::ConfigNode& config, const std::string& key,
    const std::map<std::string, std::string>& vars) {
  std::map<std::string, std::string> out;
  if (!config.has(key)) return out;
  const runtime::ConfigNode env = config.child(key);
  for (const std::string& name : env.keys())
    out[name] = substitute(env.text(name), vars, env.where(name));
  return out;
}

}  // namespace

LaunchPlan load_launch_file(const std::string& path,
                            const std::map<std::string, std::string>& overrides) {
  const runtime::ConfigNode config = runtime::ConfigNode::load_file(path);
  std::map<std::string, std::string> vars;
  vars["launch_dir"] = std::filesystem::absolute(path).parent_path().lexically_normal().string();
  if (config.has("variables")) {
    const runtime::ConfigNode declared = config.child("variables");
    for (const std::string& name : declared.keys()) vars[name] = declared.text(name);
  }
  for (const auto& [name, value] : overrides) {
    if (vars.count(name) == 0 || name == "launch_dir")
      throw runtime::ConfigError(path + ": variables: no variable '" + name + "' to set");
    vars[name] = value;
  }
  // Defaults may refer to ${launch_dir} and to each other's final values.
  for (auto& [name, value] : vars) value = substitute(value, vars, path + ": variables." + name);

  LaunchPlan plan;
  plan.environment = load_environment(config, "environment", vars);
  plan.stop_timeout = config.number_or("stop_timeout", plan.stop_timeout, 0.1, 60.0);
  const runtime::ConfigNode processes = config.child("processes");
  bool have_main = false;
  for (const std::string& name : processes.keys()) {
    const runtime::ConfigNode p = processes.child(name);
    ProcessSpec spec;
    spec.name = name;
    spec.command = substitute(p.text("command"), vars, p.where("command"));
    if (p.has("args")) {
      for (const std::string& arg : p.texts("args"))
        spec.args.push_back(substitute(arg, vars, p.where("args")));
    }
    spec.environment = load_environment(p, "environment", vars);
    const std::string ready =
        p.has("ready") ? p.choice("ready", {"notify", "started", "health"}) : "notify";
    spec.ready = ready == "started"  ? Readiness::kStarted
                 : ready == "health" ? Readiness::kHealth
                                     : Readiness::kNotify;
    if (spec.ready == Readiness::kHealth) {
      spec.health_component =
          substitute(p.text_or("health_component", name), vars, p.where("health_component"));
      spec.ready_states =
          p.has("ready_states") ? p.texts("ready_states") : std::vector<std::string>{"OK"};
      for (const std::string& state : spec.ready_states) {
        if (state != "STARTING" && state != "OK" && state != "DEGRADED" && state != "FAULT")
          throw runtime::ConfigError(p.where("ready_states") + ": '" + state +
                                     "' is not STARTING, OK, DEGRADED or FAULT");
      }
      if (spec.ready_states.empty()) throw runtime::ConfigError(p.where("ready_states") + ": none");
    }
    spec.ready_timeout = p.number_or("ready_timeout", spec.ready_timeout, 0.1, 600.0);
    spec.output = p.has("output") && p.choice("output", {"inherit", "log"}) == "inherit"
                      ? Output::kInherit
                      : Output::kLog;
    spec.main = p.flag_or("main", false);
    if (spec.main && have_main)
      throw runtime::ConfigError(p.where("main") + ": a second main process");
    have_main = have_main || spec.main;
    if (p.has("after")) {
      for (const std::string& before : p.texts("after")) {
        const bool earlier = std::any_of(plan.processes.begin(), plan.processes.end(),
                                         [&](const ProcessSpec& q) { return q.name == before; });
        if (!earlier)
          throw runtime::ConfigError(p.where("after") + ": '" + before +
                                     "' is not a process earlier in the file");
        spec.after.push_back(before);
      }
    } else if (!plan.processes.empty()) {
      spec.after.push_back(plan.processes.back().name);
    }
    spec.nice = static_cast<int>(p.integer_or("nice", spec.nice, -20, 19));
    spec.cpu_weight = static_cast<int>(p.integer_or("cpu_weight", spec.cpu_weight, 1, 10000));
    spec.enabled = p.flag_or("enabled", spec.enabled);
    spec.state_directory = p.text_or("state_directory", "");
    if (spec.state_directory.find("..") != std::string::npos ||
        (!spec.state_directory.empty() && spec.state_directory.front() == '/'))
      throw runtime::ConfigError(p.where("state_directory") + ": '" + spec.state_directory +
                                 "' is not a relative path under /var/lib");
    plan.processes.push_back(std::move(spec));
  }
  if (plan.processes.empty()) throw runtime::ConfigError(path + ": processes: none");
  config.finish();
  return plan;
}

}  // namespace aras::launch
