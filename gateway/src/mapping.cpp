#include "aras/gateway/mapping.hpp"

#include <algorithm>
#include <cmath>

#include "aras/gateway/message_encoder.hpp"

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

// The field `name` of `topic`'s type, which must be one the gateway can map.
FieldRef field_of(const runtime::TopicInfo& topic, const ConfigNode& node, const std::string& key,
                  const std::string& name) {
  for (std::size_t i = 0; i < topic.field_count; ++i) {
    if (topic.fields[i].name == name) return {i, &topic.fields[i]};
  }
  std::string known;
  for (std::size_t i = 0; i < topic.field_count; ++i)
    known += (known.empty() ? "" : ", ") + std::string(topic.fields[i].name);
  throw ConfigError(node.where(key) + ": " + std::string(topic.type_name) + " has no number, " +
                    "boolean or enum field '" + name + "' (it has: " + known + ")");
}

const runtime::TopicInfo& bus_topic(const ConfigNode& section, const std::string& topic) {
  const runtime::TopicInfo* info = runtime::find_bus_topic(topic);
  if (info == nullptr) throw ConfigError(section.where(topic) + ": not a topic of the bus");
  return *info;
}

// An enumeration field maps by enumerator name, so it needs its `values`.
void require_values(const ConfigNode& node, const std::string& key, const FieldRef& field) {
  const runtime::FieldInfo& info = *field.info;
  if (info.kind != runtime::FieldKind::kEnumeration) return;
  throw ConfigError(node.where(key) + ": " + std::string(info.name) + " is a " +
                    std::string(info.type) + ": give its DBC values as {signal or field: ..., " +
                    "values: {" + std::string(info.enumerators[0]) + ": RAW, ...}}");
}

// `values: {ENUMERATOR: raw, ...}` of an enumeration field: enumerator index -> raw value.
std::map<std::size_t, std::int64_t> enumerator_values(const ConfigNode& spec, const FieldRef& field,
                                                      const std::string& key) {
  const runtime::FieldInfo& info = *field.info;
  if (!spec.has("values")) {
    require_values(spec, key, field);
    return {};
  }
  if (info.kind != runtime::FieldKind::kEnumeration) {
    throw ConfigError(spec.where("values") + ": " + std::string(info.name) + " is a " +
                      std::string(info.type) + ", not an enum");
  }
  const ConfigNode values = spec.child("values");
  std::map<std::size_t, std::int64_t> out;
  for (const std::string& name : values.keys()) {
    std::size_t index = 0;
    while (index < info.enumerator_count && info.enumerators[index] != name) ++index;
    if (index == info.enumerator_count) {
      throw ConfigError(values.where(name) + ": not an enumerator of " + std::string(info.type));
    }
    out[index] = values.integer(name, -(1LL << 62), 1LL << 62);
  }
  return out;
}

}  // namespace

GatewayMapping load_mapping(const ConfigNode& config, const Dbc& dbc) {
  GatewayMapping mapping;
  const ConfigNode receive = config.child("receive");
  for (const std::string& topic : receive.keys()) {
    const ConfigNode section = receive.child(topic);
    ReceiveMapping r;
    r.topic = &bus_topic(receive, topic);
    const std::string trigger = section.text("publish_on");
    r.publish_on = dbc.message(trigger);
    if (r.publish_on == nullptr) {
      throw ConfigError(section.where("publish_on") + ": no message '" + trigger + "' in the DBC");
    }
    const ConfigNode fields = section.child("fields");
    for (const std::string& field : fields.keys()) {
      FieldRule rule;
      rule.field = field_of(*r.topic, fields, field, field);
      if (fields.is_map(field)) {
        const ConfigNode spec = fields.child(field);
        rule.source = resolve(dbc, spec, "signal", spec.text("signal"));
        rule.scale = spec.number_or("scale", 1.0, -1e9, 1e9);
        rule.bit = static_cast<int>(spec.integer_or("bit", -1, -1, 63));
        for (const auto& [index, raw] : enumerator_values(spec, rule.field, "signal")) {
          if (!rule.enumerators.emplace(raw, index).second) {
            throw ConfigError(spec.where("values") + ": raw value " + std::to_string(raw) +
                              " given twice");
          }
        }
      } else {
        rule.source = resolve(dbc, fields, field, fields.text(field));
        require_values(fields, field, rule.field);
      }
      r.fields.push_back(rule);
    }
    if (section.has("validity")) {
      const ConfigNode validity = section.child("validity");
      for (const std::string& field : validity.keys()) {
        const ConfigNode spec = validity.child(field);
        ValidityRule rule;
        rule.field = field_of(*r.topic, validity, field, field);
        if (rule.field.info->kind != runtime::FieldKind::kBoolean) {
          throw ConfigError(validity.where(field) + ": " + field + " is a " +
                            std::string(rule.field.info->type) + "; validity fills booleans");
        }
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
      t.topic = &bus_topic(transmit, topic);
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
        std::map<std::size_t, std::int64_t> values;
        if (signals.is_map(signal_name)) {
          const ConfigNode spec = signals.child(signal_name);
          rule.field = field_of(*t.topic, spec, "field", spec.text("field"));
          rule.scale = spec.number_or("scale", 1.0, -1e9, 1e9);
          values = enumerator_values(spec, rule.field, "field");
          if (spec.has("negative")) {
            const std::string none = spec.text("negative");
            for (const auto& [raw, description] : rule.signal->values) {
              if (description == none) rule.raw_when_negative = raw;
            }
            if (!rule.raw_when_negative) {
              throw ConfigError(spec.where("negative") + ": the DBC gives " + signal_name +
                                " no value '" + none + "' (VAL_)");
            }
          }
        } else {
          rule.field = field_of(*t.topic, signals, signal_name, signals.text(signal_name));
          require_values(signals, signal_name, rule.field);
        }
        if (rule.field.info->kind == runtime::FieldKind::kEnumeration) {
          rule.raw_of_enumerator.resize(rule.field.info->enumerator_count);
          for (const auto& [index, raw] : values) rule.raw_of_enumerator[index] = raw;
        }
        t.signals.push_back(std::move(rule));
      }
      mapping.transmit.push_back(std::move(t));
    }
  }
  return mapping;
}

std::vector<std::string> unmapped_enumerators(const GatewayMapping& mapping) {
  std::vector<std::string> out;
  for (const TransmitMapping& t : mapping.transmit) {
    for (const TransmitRule& rule : t.signals) {
      for (std::size_t i = 0; i < rule.raw_of_enumerator.size(); ++i) {
        if (!rule.raw_of_enumerator[i]) {
          out.push_back(std::string(t.topic->name) + "." + std::string(rule.field.info->name) +
                        ": " + std::string(rule.field.info->enumerators[i]));
        }
      }
    }
  }
  return out;
}

SensorAssembler::SensorAssembler(const GatewayMapping& mapping) : mapping_(mapping) {
  for (const ReceiveMapping& r : mapping_.receive) {
    TopicSample sample;
    sample.mapping = &r;
    sample.values.resize(r.fields.size());
    sample.validity.resize(r.validity.size());
    samples_.push_back(std::move(sample));
  }
}

bool SensorAssembler::fresh(const DbcMessage* message, double now) const {
  const auto seen = last_seen_.find(message);
  if (seen == last_seen_.end()) return false;
  const double cycle = message->cycle_time_ms ? *message->cycle_time_ms * 1e-3 : 1.0;
  return now - seen->second <= 2.5 * cycle;
}

void SensorAssembler::on_frame(const DbcMessage& message, const std::vector<DecodedSignal>& signals,
                               double now, std::vector<const TopicSample*>& completed) {
  last_seen_[&message] = now;
  for (const DecodedSignal& d : signals) latest_[d.signal] = d;
  for (TopicSample& sample : samples_) {
    if (sample.mapping->publish_on != &message) continue;
    assemble(sample, now);
    completed.push_back(&sample);
  }
}

void SensorAssembler::assemble(TopicSample& sample, double now) {
  const ReceiveMapping& r = *sample.mapping;
  sample.timestamp = now;
  sample.error.clear();
  bool sources_fresh = true;
  for (std::size_t i = 0; i < r.fields.size(); ++i) {
    const FieldRule& f = r.fields[i];
    const runtime::FieldInfo& info = *f.field.info;
    const auto found = latest_.find(f.source.signal);
    sources_fresh = sources_fresh && found != latest_.end() && fresh(f.source.message, now);
    double value = 0.0;
    if (found != latest_.end()) {
      const DecodedSignal& d = found->second;
      if (f.bit >= 0) {
        value = static_cast<double>((static_cast<std::uint64_t>(d.raw) >> f.bit) & 1u);
      } else if (info.kind == runtime::FieldKind::kEnumeration) {
        const auto enumerator = f.enumerators.find(d.raw);
        if (enumerator == f.enumerators.end()) {
          sample.error = f.source.message->name + "." + f.source.signal->name + ": raw value " +
                         std::to_string(d.raw) + " is no " + std::string(info.type) +
                         " of the mapping";
          continue;
        }
        value = static_cast<double>(enumerator->second);
      } else {
        value = d.value * f.scale;
        if (info.kind == runtime::FieldKind::kInteger) value = std::round(value);
        if (info.kind == runtime::FieldKind::kBoolean) value = value != 0.0 ? 1.0 : 0.0;
      }
    }
    if (!(value >= info.minimum && value <= info.maximum)) {
      sample.error = f.source.message->name + "." + f.source.signal->name + ": " +
                     std::to_string(value) + " does not fit " + std::string(info.name) + " (" +
                     std::string(info.type) + ")";
      continue;
    }
    sample.values[i] = value;
  }
  for (std::size_t i = 0; i < r.validity.size(); ++i) {
    const ValidityRule& v = r.validity[i];
    const auto found = latest_.find(v.source.signal);
    bool valid = found != latest_.end() && fresh(v.source.message, now) && sources_fresh;
    if (valid && !v.at_least) {
      valid = (static_cast<std::uint64_t>(found->second.raw) & v.fault_mask) == 0;
    }
    if (valid && v.at_least) valid = found->second.value >= v.minimum;
    sample.validity[i] = valid;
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

bool encode_transmit(const TransmitMapping& mapping, const std::vector<double>& values,
                     CanFrame& frame, std::string& error) {
  frame = blank_frame(*mapping.message);
  for (std::size_t i = 0; i < mapping.signals.size(); ++i) {
    const TransmitRule& rule = mapping.signals[i];
    const runtime::FieldInfo& info = *rule.field.info;
    const double value = values.at(i);
    const std::string where = std::string(mapping.topic->name) + "." + std::string(info.name);
    std::int64_t raw = 0;
    if (info.kind == runtime::FieldKind::kEnumeration) {
      const std::string_view name = runtime::enumerator_name(info, value);
      if (name.empty()) {
        error = where + ": " + std::to_string(value) + " is no " + std::string(info.type);
        return false;
      }
      const auto& mapped = rule.raw_of_enumerator[static_cast<std::size_t>(value)];
      if (!mapped) {
        error = where + ": no DBC value for " + std::string(name);
        return false;
      }
      raw = *mapped;
    } else if (value < 0.0 && rule.raw_when_negative) {
      raw = *rule.raw_when_negative;
    } else {
      double physical = value * rule.scale;
      if (rule.signal->minimum != 0.0 || rule.signal->maximum != 0.0) {
        physical = std::clamp(physical, rule.signal->minimum, rule.signal->maximum);
      }
      if (!to_raw(*rule.signal, physical, raw)) {
        error = where + ": " + std::to_string(physical) + " does not fit " + rule.signal->name;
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
