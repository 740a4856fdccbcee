// One interface for every CAN backend, chosen by a URL:
//   socketcan:IFNAME                 Linux SocketCAN (CAN_RAW, kernel filters, SO_TIMESTAMP)
//   udp-multicast://GROUP:PORT       python-can's udp_multicast wire format (msgpack per frame);
//                                    udp-multicast:// alone is 239.74.163.2:43113
//   candump:FILE                     replay of a can-utils candump log (read only)
#pragma once

#include <cstdint>
#include <memory>
#include <string>
#include <vector>

#include "aras/gateway/can_frame.hpp"
#include "aras/runtime/user_error.hpp"

namespace aras::gateway {

// A backend that cannot be opened or used: one line naming the URL and the cause.
class CanBusError : public aras::runtime::UserError {
 public:
  using UserError::UserError;
};

// A frame identifier as the DBC names it: 11 bits, or 29 with `extended`.
struct CanIdentifier {
  std::uint32_t id = 0;  // [-]
  bool extended = false;
  bool operator==(const CanIdentifier& other) const {
    return id == other.id && extended == other.extended;
  }
};

struct CanBusOptions {
  // socketcan: the kernel passes only data frames of these identifiers (and error frames); empty
  // = every frame. Other backends receive everything.
  std::vector<CanIdentifier> receive_ids;
  bool replay_realtime = true;                    // candump: keep the recorded pace, else flat out
  std::string multicast_interface = "127.0.0.1";  // udp-multicast: interface to send on
};

class CanBus {
 public:
  virtual ~CanBus() = default;
  // Waits up to timeout_ms for a frame; false on timeout. `end_of_input()` tells a finished
  // replay from a quiet bus.
  virtual bool receive(CanFrame& frame, int timeout_ms) = 0;
  // False if the frame could not be sent (with the reason in last_error()).
  virtual bool send(const CanFrame& frame) = 0;
  virtual bool end_of_input() const { return false; }
  // Drops, without a look, the frames the kernel queued for this reader so far, and returns how
  // many: those that arrived while the node started would otherwise go out as current samples.
  // A replay has no queue and keeps every frame.
  virtual std::uint64_t discard_queued() { return 0; }
  // Frames the backend itself rejected as malformed (bad datagrams, bad log lines).
  virtual std::uint64_t malformed() const { return 0; }
  // Frames the kernel dropped because this reader's receive queue was full (socketcan: the
  // socket's SO_RXQ_OVFL count), since the bus was opened; only receive() updates it.
  virtual std::uint64_t overflowed() const { return 0; }
  // The name under which lockstep runs count this bus's frames, the same in every process on
  // it ("can:udp-multicast://239.74.163.2:43113"); empty for a replay, which cannot take part.
  virtual std::string lockstep_channel() const { return ""; }
  // Why the last send failed. Written by send() only, so a sending thread may read it while
  // another receives.
  const std::string& last_error() const { return last_error_; }
  // Why the last malformed input was rejected; written by receive() only.
  const std::string& last_receive_error() const { return last_receive_error_; }

 protected:
  std::string last_error_;
  std::string last_receive_error_;
};

std::unique_ptr<CanBus> open_can_bus(const std::string& url, const CanBusOptions& options);

// One python-can udp_multicast datagram (a msgpack map) as a frame: "" when it is exactly one
// frame, else what is wrong with it ("3 bytes after the frame", "not a msgpack map", ...).
std::string decode_udp_multicast_datagram(const char* data, std::size_t size, CanFrame& frame);

}  // namespace aras::gateway
