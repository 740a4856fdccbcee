#include "aras/gateway/message_encoder.hpp"

#include <cmath>
#include <sstream>

#include "aras/gateway/signal_codec.hpp"

namespace aras::gateway {

CanFrame blank_frame(const DbcMessage& message) {
  CanFrame frame;
  frame.id = message.id;
  frame.extended = message.extended;
  frame.length = static_cast<std::uint8_t>(message.dlc);
  return frame;
}

bool set_physical(const DbcSignal& signal, double physical, CanFrame& frame, std::string& error) {
  std::int64_t raw = 0;
  if (!std::isfinite(physical) || !to_raw(signal, physical, raw)) {
    std::ostringstream out;
    out << signal.name << ": " << physical << " does not fit its " << signal.length << " bits";
    error = out.str();
    return false;
  }
  if (!encode_raw(signal, raw, frame)) {
    error = signal.name + " lies past the frame";
    return false;
  }
  return true;
}

bool MessageEncoder::encode(const std::string& name,
                            const std::vector<std::pair<std::string, double>>& values,
                            CanFrame& frame, std::string& error) {
  const DbcMessage* message = dbc_.message(name);
  if (message == nullptr) {
    error = "no message " + name + " in the DBC";
    return false;
  }
  frame = blank_frame(*message);
  for (const auto& [signal_name, value] : values) {
    const DbcSignal* signal = message->signal(signal_name);
    if (signal == nullptr) {
      error = name + ": no signal " + signal_name;
      return false;
    }
    if (!set_physical(*signal, value, frame, error)) {
      error = name + "." + error;
      return false;
    }
  }
  protect(*message, frame);
  return true;
}

bool MessageEncoder::encode(const DbcMessage& message, const Values& values, CanFrame& frame,
                            std::string& error) {
  frame = blank_frame(message);
  for (const auto& [signal, value] : values) {
    if (!set_physical(*signal, value, frame, error)) {
      error = message.name + "." + error;
      return false;
    }
  }
  protect(message, frame);
  return true;
}

void MessageEncoder::protect(const DbcMessage& message, CanFrame& frame) {
  auto found = e2e_.find(&message);
  if (found == e2e_.end()) found = e2e_.emplace(&message, e2e_signals(message)).first;
  if (found->second) protector_.protect(message, *found->second, frame);
}

void MessageEncoder::skip_counter(const DbcMessage& message, int count) {
  protector_.skip(message, count);
}

}  // namespace aras::gateway
