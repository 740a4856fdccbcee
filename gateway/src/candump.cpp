#include "aras/gateway/candump.hpp"

#include <cctype>
#include <cstdio>
#include <cstdlib>
#include <sstream>

namespace aras::gateway {

namespace {

int hex_digit(char c) {
  if (c >= '0' && c <= '9') return c - '0';
  if (c >= 'a' && c <= 'f') return c - 'a' + 10;
  if (c >= 'A' && c <= 'F') return c - 'A' + 10;
  return -1;
}

constexpr std::uint32_t kErrorFlag = 0x20000000;

}  // namespace

bool parse_candump_line(const std::string& line, CanFrame& frame, std::string& error) {
  frame = CanFrame{};
  std::istringstream in(line);
  std::string stamp, channel, body;
  if (!(in >> stamp >> channel >> body)) {
    error = "expected '(timestamp) channel id#data'";
    return false;
  }
  if (stamp.size() < 3 || stamp.front() != '(' || stamp.back() != ')') {
    error = "timestamp '" + stamp + "' is not in parentheses";
    return false;
  }
  char* end = nullptr;
  const std::string seconds = stamp.substr(1, stamp.size() - 2);
  frame.timestamp = std::strtod(seconds.c_str(), &end);
  if (*end != '\0' || seconds.empty()) {
    error = "timestamp '" + seconds + "' is not a number";
    return false;
  }
  // Seconds since the epoch (or since boot): never negative, and not beyond the year 5000.
  if (!(frame.timestamp >= 0.0 && frame.timestamp < 1e11)) {
    error = "timestamp '" + seconds + "' is not a time";
    return false;
  }
  frame.channel = channel;
  const std::size_t hash = body.find('#');
  if (hash == std::string::npos || hash == 0) {
    error = "no 'id#' in '" + body + "'";
    return false;
  }
  const std::string id = body.substr(0, hash);
  if (id.size() != 3 && id.size() != 8) {
    error = "identifier '" + id + "' must have 3 or 8 hex digits";
    return false;
  }
  std::uint32_t value = 0;
  for (const char c : id) {
    const int digit = hex_digit(c);
    if (digit < 0) {
      error = "identifier '" + id + "' is not hexadecimal";
      return false;
    }
    value = value * 16 + static_cast<std::uint32_t>(digit);
  }
  frame.extended = id.size() == 8;
  frame.error = frame.extended && (value & kErrorFlag) != 0;
  frame.id = frame.extended ? value & 0x1FFFFFFF : value;
  if (!frame.extended && frame.id > 0x7FF) {
    error = "standard identifier above 0x7FF";
    return false;
  }
  std::string data = body.substr(hash + 1);
  if (!data.empty() && data[0] == '#') {
    frame.fd = true;
    if (data.size() < 2 || hex_digit(data[1]) < 0) {
      error = "CAN FD frame without flags";
      return false;
    }
    const int flags = hex_digit(data[1]);
    frame.brs = flags & 1;
    frame.esi = flags & 2;
    data = data.substr(2);
  } else if (!data.empty() && (data[0] == 'R' || data[0] == 'r')) {
    frame.rtr = true;
    frame.length = 0;
    if (data.size() > 1) {
      const int length = hex_digit(data[1]);
      if (data.size() != 2 || length < 0 || length > 8) {
        error = "remote request length '" + data.substr(1) + "'";
        return false;
      }
      frame.length = static_cast<std::uint8_t>(length);
    }
    return true;
  }
  std::size_t bytes = 0;
  for (std::size_t i = 0; i < data.size();) {
    if (data[i] == '.') {
      ++i;
      continue;
    }
    if (i + 1 >= data.size()) {
      error = "odd number of hex digits in the data";
      return false;
    }
    const int hi = hex_digit(data[i]), lo = hex_digit(data[i + 1]);
    if (hi < 0 || lo < 0) {
      error = "data '" + data + "' is not hexadecimal";
      return false;
    }
    if (bytes >= (frame.fd ? 64u : 8u)) {
      error = std::string("more than ") + (frame.fd ? "64" : "8") + " data bytes";
      return false;
    }
    frame.data[bytes++] = static_cast<std::uint8_t>(hi * 16 + lo);
    i += 2;
  }
  frame.length = static_cast<std::uint8_t>(bytes);
  // CAN FD carries 0 to 8, 12, 16, 20, 24, 32, 48 or 64 bytes, nothing in between.
  if (frame.fd && bytes > 8 && bytes != 12 && bytes != 16 && bytes != 20 && bytes != 24 &&
      bytes != 32 && bytes != 48 && bytes != 64) {
    error = std::to_string(bytes) + " data bytes: not a CAN FD length";
    return false;
  }
  return true;
}

std::string format_candump_line(const CanFrame& frame) {
  char head[64];
  std::snprintf(head, sizeof head, "(%.6f) %s ", frame.timestamp,
                frame.channel.empty() ? "can0" : frame.channel.c_str());
  std::string out = head;
  char id[16];
  if (frame.extended || frame.error) {
    std::snprintf(id, sizeof id, "%08X", frame.id | (frame.error ? kErrorFlag : 0u));
  } else {
    std::snprintf(id, sizeof id, "%03X", frame.id);
  }
  out += id;
  out += '#';
  if (frame.rtr) {
    out += 'R';
    if (frame.length > 0) out += static_cast<char>('0' + frame.length);
    return out;
  }
  if (frame.fd) {
    out += '#';
    out += static_cast<char>('0' + (frame.brs ? 1 : 0) + (frame.esi ? 2 : 0));
  }
  char byte[4];
  for (std::size_t i = 0; i < frame.length; ++i) {
    std::snprintf(byte, sizeof byte, "%02X", frame.data[i]);
    out += byte;
  }
  return out;
}

}  // namespace aras::gateway
