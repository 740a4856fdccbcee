// aras-hmi: the HMI manager node. Reads every function's instance of aras/warning and publishes
// aras/hmi/command, which the gateway puts on CAN as HMI_Command for the devices. A warning
// sample is arbitrated as it arrives and a changed command goes out at once; silence and the
// minimum display time are judged at `check_rate`; the command is repeated at `rate` meanwhile.
// Each change is logged (the "off" setup's only output besides the bus).
//   aras-hmi [--config FILE]   (default: config/hmi/hmi.yaml)
#include <cstdio>
#include <string>

#include "aras/hmi/hmi_manager.hpp"
#include "aras/msg/hmiPubSubTypes.h"
#include "aras/msg/warningPubSubTypes.h"
#include "aras/runtime/log.hpp"
#include "aras/runtime/node.hpp"
#include "aras/runtime/run_node.hpp"
#include "aras/warning/warning_sample.hpp"

namespace {

namespace msg = aras::msg;
using namespace aras::hmi;

// The core's functions, icons and colours follow the IDL's order (idl/warning.idl, idl/hmi.idl).
bool to_core(const msg::Warning& m, FunctionWarning& out) {
  const auto function = static_cast<std::size_t>(m.function());
  const auto level = static_cast<int>(m.level());
  if (function >= kFunctionCount || level < 0 ||
      level > static_cast<int>(msg::WARNING_LEVEL_UNAVAILABLE))
    return false;
  out.function = static_cast<ArasFunction>(function);
  out.level = aras::warning::from_idl(m.level());
  out.risk_index = m.risk_index();
  out.reason = m.reason();
  return true;
}

msg::ArasFunction to_idl(ArasFunction f) { return static_cast<msg::ArasFunction>(f); }

void to_idl(const HmiCommand& c, msg::HmiCommand& m) {
  m.function(to_idl(c.function));
  m.level(aras::warning::to_idl(c.level));
  m.active().clear();
  for (const ArasFunction f : c.active) m.active().push_back(to_idl(f));
  m.unavailable().clear();
  for (const ArasFunction f : c.unavailable) m.unavailable().push_back(to_idl(f));
  m.reason(c.reason);
  m.icon(static_cast<msg::HmiIcon>(c.icon));
  m.colour(static_cast<msg::HmiColour>(c.devices.colour));
  m.blink(c.devices.blink);
  m.throttle_haptic(c.devices.throttle_haptic);
  m.glove_vibration(c.devices.glove_vibration);
  m.helmet_vibration(c.devices.helmet_vibration);
}

// What the rider is shown and the devices do (the reason aside): a log line when it changes.
std::string describe(const HmiCommand& c) {
  std::string text = std::string(to_string(c.function)) + " " + aras::warning::to_string(c.level);
  char devices[160];
  std::snprintf(devices, sizeof devices, ": icon %s %s%s, throttle %.2f, glove %.2f, helmet %.2f",
                to_string(c.icon), to_string(c.devices.colour), c.devices.blink ? " blinking" : "",
                c.devices.throttle_haptic, c.devices.glove_vibration, c.devices.helmet_vibration);
  text += devices;
  for (const ArasFunction f : c.active) text += std::string("; also ") + to_string(f);
  for (const ArasFunction f : c.unavailable) text += std::string("; unavailable ") + to_string(f);
  return text;
}

int run(const aras::runtime::ConfigNode& config) {
  const HmiOptions options = load_hmi_options(config, aras::bus::kWarning.info->deadline);
  const auto node_options = aras::runtime::load_node_options(config, "hmi");
  config.finish();
  HmiManager manager(options);

  aras::runtime::Node node(node_options);
  auto& writer = node.advertise(aras::bus::kHmiCommand);
  msg::HmiCommand command;
  const auto publish = [&] {
    to_idl(manager.command(), command);
    writer.publish(command);
  };
  std::string last_logged;
  // Publishes a changed command at once; true if it did.
  const auto arbitrate = [&] {
    if (!manager.update(node.now())) return false;
    publish();
    const HmiCommand& c = manager.command();
    if (std::string shown = describe(c); shown != last_logged) {
      aras::runtime::log(aras::runtime::LogLevel::kInfo,
                         "setup " + options.setup.name + ": " + shown +
                             (c.reason.empty() ? "" : " (" + c.reason + ")"));
      last_logged = std::move(shown);
    }
    return true;
  };
  FunctionWarning warning;
  // Optional: the manager judges each function's silence itself, by name.
  node.subscribe(
      aras::bus::kWarning,
      [&](const msg::Warning& m) {
        if (!to_core(m, warning)) {
          node.count_drop();
          return;
        }
        manager.on_warning(node.now(), warning);
        arbitrate();
      },
      aras::runtime::Node::InputRole::kOptional);
  node.every(1.0 / options.check_rate, arbitrate);
  node.every(1.0 / options.rate, [&] {
    if (!arbitrate()) publish();
    node.set_metric("functions unavailable [-]",
                    static_cast<double>(manager.command().unavailable.size()));
  });
  return node.spin();
}

}  // namespace

int main(int argc, char** argv) {
  return aras::runtime::run_node(argc, argv, "aras-hmi", "hmi/hmi.yaml", run);
}
