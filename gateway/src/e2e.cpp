#include "aras/gateway/e2e.hpp"

#include <string>

#include "aras/gateway/signal_codec.hpp"

namespace aras::gateway {

namespace {

bool ends_with(const std::string& text, const std::string& suffix) {
  return text.size() >= suffix.size() &&
         text.compare(text.size() - suffix.size(), suffix.size(), suffix) == 0;
}

}  // namespace

std::uint8_t crc8_sae_j1850(const std::uint8_t* data, std::size_t length) {
  std::uint8_t crc = 0xFF;
  for (std::size_t i = 0; i < length; ++i) {
    crc ^= data[i];
    for (int bit = 0; bit < 8; ++bit) {
      crc = static_cast<std::uint8_t>((crc & 0x80) ? (crc << 1) ^ 0x1D : crc << 1);
    }
  }
  return static_cast<std::uint8_t>(crc ^ 0xFF);
}

std::uint8_t e2e_crc(std::uint32_t id, const std::uint8_t* payload) {
  std::uint8_t bytes[9] = {static_cast<std::uint8_t>(id & 0xFF),
                           static_cast<std::uint8_t>((id >> 8) & 0xFF)};
  for (int i = 0; i < 7; ++i) bytes[2 + i] = payload[i];
  return crc8_sae_j1850(bytes, sizeof bytes);
}

std::optional<E2eSignals> e2e_signals(const DbcMessage& message) {
  for (const DbcSignal& counter : message.signals) {
    if (!ends_with(counter.name, "Counter")) continue;
    const std::string prefix = counter.name.substr(0, counter.name.size() - 7);
    if (const DbcSignal* crc = message.signal(prefix + "CRC")) return E2eSignals{&counter, crc};
  }
  return std::nullopt;
}

const char* to_string(E2eResult result) {
  switch (result) {
    case E2eResult::kOk:
      return "ok";
    case E2eResult::kBadCrc:
      return "wrong CRC";
    case E2eResult::kRepeatedCounter:
      return "repeated counter";
    case E2eResult::kSkippedCounter:
      return "skipped counter";
    case E2eResult::kTooShort:
      return "frame too short for its protection";
  }
  return "unknown";
}

E2eResult E2eChecker::check(const DbcMessage& message, const E2eSignals& signals,
                            const CanFrame& frame) {
  std::int64_t counter = 0, crc = 0;
  if (frame.length < 8 || !decode_raw(*signals.counter, frame, counter) ||
      !decode_raw(*signals.crc, frame, crc)) {
    return E2eResult::kTooShort;
  }
  if (static_cast<std::uint8_t>(crc) != e2e_crc(message.id, frame.data.data())) {
    return E2eResult::kBadCrc;
  }
  const int value = static_cast<int>(counter & 0xF);
  const auto found = last_counter_.find(message.id);
  const bool first = found == last_counter_.end();
  const int previous = first ? 0 : found->second;
  last_counter_[message.id] = value;  // resynchronise on every CRC-valid frame
  last_lost_ = 0;
  if (first) return E2eResult::kOk;
  const int delta = (value - previous + 16) % 16;
  if (delta == 0) return E2eResult::kRepeatedCounter;
  if (delta > max_delta_) return E2eResult::kSkippedCounter;
  last_lost_ = delta - 1;
  return E2eResult::kOk;
}

void E2eProtector::protect(const DbcMessage& message, const E2eSignals& signals, CanFrame& frame) {
  int& next = next_counter_[message.id];
  encode_raw(*signals.counter, next, frame);
  next = (next + 1) % 16;
  encode_raw(*signals.crc, e2e_crc(message.id, frame.data.data()), frame);
}

void E2eProtector::skip(const DbcMessage& message, int count) {
  int& next = next_counter_[message.id];
  next = ((next + count) % 16 + 16) % 16;
}

}  // namespace aras::gateway
