#include "aras/gateway/mapping.hpp"

#include <algorithm>

namespace aras::gateway {

using runtime::ConfigError;
using runtime::ConfigNode;

namespace {

SignalRef resolve(const Dbc& dbc, const ConfigNode& node, const std::string& key,
                  const std::string& reference) {
  const std::size_t dot = reference.find('.');
  const DbcMessage* message = dbc.message(reference.substr(0, dot));
  if (dot == std::string::npos || message == nullptr) {
    throw ConfigError(node.where(key) + ": '" + reference + "' is not MESSAGE.SIGNAL of the DBC");
  }
  const DbcSignal* signal = message->signal(reference.substr(dot + 1));
  if (signal == nullptr) {
    throw ConfigError(node.where(key) + ": message " + message->name + " has no signal '" +
                      reference.substr(dot + 1) + "'");
  }
  return {message, signal};
}

}  // namespace

GatewayMapping load_mapping(const ConfigNode& config, const Dbc& dbc) {
  GatewayMapping mapping;
  const ConfigNode receive = config.child("receive");
  for (const std::string& topic : receive.keys()) {
    const ConfigNode section = receive.child(topic);
    ReceiveMapping r;
    r.topic = topic;
    const std::string trigger = section.text("publish_on");
    r.publish_on = dbc.message(trigger);
    if (r.publish_on == nullptr) {
      throw ConfigError(section.where("publish_on") + ": no message '" + trigger + "' in the DBC");
    }
    const ConfigNode fields = section.child("fields");
    for (const std::string& field : fields.keys()) {
      FieldRule rule;
      rule.field = field;
      if (fields.is_map(field)) {
        const ConfigNode spec = fields.child(field);
        rule.source = resolve(dbc, spec, "signal", spec.text("signal"));
        rule.scale = spec.number_or("scale", 1.0, -1e9, 1e9);
        rule.bit = static_cast<int>(spec.integer_or("bit", -1, -1, 63));
      } else {
        rule.source = resolve(dbc, fields, field, fields.text(field));
      }
      r.fields.push_back(rule);
    }
    if (section.has("validity")) {
      const ConfigNode validity = section.child("validity");
      for (const std::string& field : validity.keys()) {
        const ConfigNode spec = validity.child(field);
        ValidityRule rule;
        rule.field = field;
        if (spec.has("status")) {
          rule.source = resolve(dbc, spec, "status", spec.text("status"));
          rule.fault_mask = static_cast<std::uint64_t>(spec.integer("fault_mask", 1, 1LL << 62));
        } else {
          rule.source = resolve(dbc, spec, "at_least", spec.text("at_least"));
          rule.at_least = true;
          rule.minimum = spec.number("value", -1e12, 1e12);
        }
        r.validity.push_back(rule);
      }
    }
    mapping.receive.push_back(std::move(r));
  }
  if (config.has("transmit")) {
    const ConfigNode transmit = config.child("transmit");
    for (const std::string& topic : transmit.keys()) {
      const ConfigNode section = transmit.child(topic);
      TransmitMapping t;
      t.topic = topic;
      const std::string name = section.text("message");
      t.message = dbc.message(name);
      if (t.message == nullptr) {
        throw ConfigError(section.where("message") + ": no message '" + name + "' in the DBC");
      }
      const ConfigNode signals = section.child("signals");
      for (const std::string& signal_name : signals.keys()) {
        TransmitRule rule;
        rule.signal = t.message->signal(signal_name);
        if (rule.signal == nullptr) {
          throw ConfigError(signals.where(signal_name) + ": message " + name +
                            " has no such signal");
        }
        if (signals.is_map(signal_name)) {
          const ConfigNode spec = signals.child(signal_name);
          rule.field = spec.text("field");
          rule.scale = spec.number_or("scale", 1.0, -1e9, 1e9);
          if (spec.has("values")) {
            const ConfigNode values = spec.child("values");
            for (const std::string& enumerator : values.keys()) {
              rule.values[enumerator] = values.integer(enumerator, -(1LL << 62), 1LL << 62);
            }
          }
        } else {
          rule.field = signals.text(signal_name);
        }
        t.signals.push_back(std::move(rule));
      }
      mapping.transmit.push_back(std::move(t));
    }
  }
  return mapping;
}

bool SensorAssembler::fresh(const DbcMessage* message, double now) const {
  const auto seen = last_seen_.find(message);
  if (seen == last_seen_.end()) return false;
  const double cycle = message->cycle_time_ms ? *message->cycle_time_ms * 1e-3 : 1.0;
  return now - seen->second <= 2.5 * cycle;
}

void SensorAssembler::on_frame(const DbcMessage& message, const std::vector<DecodedSignal>& signals,
                               double now, std::vector<TopicSample>& out) {
  last_seen_[&message] = now;
  for (const DecodedSignal& d : signals) latest_[d.signal] = d;
  for (const ReceiveMapping& r : mapping_.receive) {
    if (r.publish_on != &message) continue;
    TopicSample sample;
    sample.mapping = &r;
    sample.timestamp = now;
    bool sources_fresh = true;
    for (const FieldRule& f : r.fields) {
      const auto found = latest_.find(f.source.signal);
      const bool ok = found != latest_.end() && fresh(f.source.message, now);
      sources_fresh = sources_fresh && ok;
      double value = 0.0;
      if (found != latest_.end()) {
        value =
            f.bit >= 0
                ? static_cast<double>((static_cast<std::uint64_t>(found->second.raw) >> f.bit) & 1u)
                : found->second.value * f.scale;
      }
      sample.values[f.field] = value;
    }
    for (const ValidityRule& v : r.validity) {
      const auto found = latest_.find(v.source.signal);
      bool valid = found != latest_.end() && fresh(v.source.message, now) && sources_fresh;
      if (valid && !v.at_least) {
        valid = (static_cast<std::uint64_t>(found->second.raw) & v.fault_mask) == 0;
      }
      if (valid && v.at_least) valid = found->second.value >= v.minimum;
      sample.validity[v.field] = valid;
    }
    out.push_back(std::move(sample));
  }
}

std::vector<std::string> SensorAssembler::overdue(double now) const {
  std::vector<std::string> late;
  for (const ReceiveMapping& r : mapping_.receive) {
    for (const FieldRule& f : r.fields) {
      if (!fresh(f.source.message, now) &&
          std::find(late.begin(), late.end(), f.source.message->name) == late.end()) {
        late.push_back(f.source.message->name);
      }
    }
  }
  return late;
}

bool encode_transmit(const TransmitMapping& mapping,
                     const std::map<std::string, FieldValue>& fields, CanFrame& frame,
                     std::string& error) {
  frame = CanFrame{};
  frame.id = mapping.message->id;
  frame.extended = mapping.message->extended;
  frame.length = static_cast<std::uint8_t>(mapping.message->dlc);
  for (const TransmitRule& rule : mapping.signals) {
    const auto found = fields.find(rule.field);
    if (found == fields.end()) {
      error = mapping.topic + ": no field '" + rule.field + "'";
      return false;
    }
    std::int64_t raw = 0;
    if (const auto* name = std::get_if<std::string>(&found->second)) {
      const auto value = rule.values.find(*name);
      if (value == rule.values.end()) {
        error = mapping.topic + "." + rule.field + ": no DBC value for " + *name;
        return false;
      }
      raw = value->second;
    } else {
      double physical = std::get<double>(found->second) * rule.scale;
      // Clamp to the signal's DBC range: the HMI must still get the frame when, say, the time
      // to the event exceeds what the signal can carry.
      if (rule.signal->minimum != 0.0 || rule.signal->maximum != 0.0) {
        physical = std::clamp(physical, rule.signal->minimum, rule.signal->maximum);
      }
      if (!to_raw(*rule.signal, physical, raw)) {
        error = mapping.topic + "." + rule.field + ": " + std::to_string(physical) +
                " does not fit " + rule.signal->name;
        return false;
      }
    }
    if (!encode_raw(*rule.signal, raw, frame)) {
      error = rule.signal->name + " lies past the frame";
      return false;
    }
  }
  return true;
}

}  // namespace aras::gateway
