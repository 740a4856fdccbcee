#include "aras/gateway/can_bus.hpp"

#include <arpa/inet.h>
#include <linux/can.h>
#include <linux/can/raw.h>
#include <net/if.h>
#include <netinet/in.h>
#include <poll.h>
#include <sys/ioctl.h>
#include <sys/socket.h>
#include <unistd.h>

#include <atomic>
#include <cerrno>
#include <chrono>
#include <cstring>
#include <fstream>
#include <msgpack.hpp>
#include <thread>

#include "aras/gateway/candump.hpp"
#include "aras/runtime/files.hpp"
#include "aras/runtime/log.hpp"

namespace aras::gateway {

namespace {

bool wait_readable(int fd, int timeout_ms) {
  pollfd p{fd, POLLIN, 0};
  return poll(&p, 1, timeout_ms) > 0 && (p.revents & POLLIN);
}

double now_seconds() {
  return std::chrono::duration<double>(std::chrono::system_clock::now().time_since_epoch()).count();
}

// ---------------------------------------------------------------------------------------------
class CandumpBus final : public CanBus {
 public:
  CandumpBus(const std::string& path, bool realtime) : path_(path), realtime_(realtime) {
    // Read as it replays (logs can be large), so only the file itself is checked here.
    std::string why = runtime::why_unreadable(path);
    if (why.empty()) {
      in_.open(path);
      if (in_.peek() == std::char_traits<char>::eof()) why = "is empty";
    }
    if (!why.empty()) throw CanBusError("candump:" + path + ": " + why + " (a candump log)");
  }
  // At the recorded pace, a frame not yet due waits at most `timeout_ms` here (and is handed
  // out by a later call), so that a reader stops within its timeout even in a long gap.
  bool receive(CanFrame& frame, int timeout_ms) override {
    if (!pending_ && !read_next()) return false;
    if (realtime_) {
      const auto now = std::chrono::steady_clock::now();
      const auto limit = now + std::chrono::milliseconds(std::max(timeout_ms, 0));
      if (due_ > limit) {
        std::this_thread::sleep_until(limit);
        return false;
      }
      if (due_ > now) std::this_thread::sleep_until(due_);
    }
    frame = next_;
    pending_ = false;
    return true;
  }
  bool send(const CanFrame&) override {
    last_error_ = "candump:" + path_ + " is a replay: it cannot send";
    return false;
  }
  bool end_of_input() const override { return done_; }
  std::uint64_t malformed() const override { return malformed_; }

 private:
  // The next good line into next_, with the wall time it is due at; false at the end.
  bool read_next() {
    std::string line, error;
    while (std::getline(in_, line)) {
      ++line_number_;
      if (line.find_first_not_of(" \t\r") == std::string::npos) continue;
      if (!parse_candump_line(line, next_, error)) {
        ++malformed_;
        last_receive_error_ = path_ + ":" + std::to_string(line_number_) + ": " + error;
        continue;
      }
      schedule(next_.timestamp);
      pending_ = true;
      return true;
    }
    done_ = true;
    return false;
  }

  // Frames come out at the pace they were recorded, except that a gap longer than kMaxGap (a
  // log of two drives, a clock step) is replayed as kMaxGap and reported, not slept through.
  void schedule(double stamp) {
    const auto now = std::chrono::steady_clock::now();
    if (first_) {
      first_ = false;
      due_ = now;
    } else {
      double gap = stamp - last_stamp_;
      if (gap < 0.0 || gap > kMaxGap) {
        runtime::log(runtime::LogLevel::kWarning,
                     "candump:" + path_ + ":" + std::to_string(line_number_) + ": a gap of " +
                         std::to_string(gap) + " s in the timestamps, replayed as " +
                         (gap < 0.0 ? std::string("none") : std::to_string(kMaxGap) + " s"));
        gap = gap < 0.0 ? 0.0 : kMaxGap;
      }
      due_ += std::chrono::duration_cast<std::chrono::steady_clock::duration>(
          std::chrono::duration<double>(gap));
    }
    last_stamp_ = stamp;
  }

  static constexpr double kMaxGap = 1.0;  // [s]

  std::ifstream in_;
  std::string path_;
  bool realtime_;
  bool done_ = false;
  bool first_ = true;
  bool pending_ = false;  // next_ read, not yet handed out
  CanFrame next_;
  std::uint64_t malformed_ = 0;
  std::uint64_t line_number_ = 0;
  std::chrono::steady_clock::time_point due_;  // when next_ is due
  double last_stamp_ = 0.0;                    // of the frame before next_ [s]
};

// ---------------------------------------------------------------------------------------------
// python-can udp_multicast: one msgpack map per datagram with the keys timestamp,
// arbitration_id, is_extended_id, is_remote_frame, is_error_frame, channel, dlc, data, is_fd,
// bitrate_switch, error_state_indicator.
class UdpMulticastBus final : public CanBus {
 public:
  UdpMulticastBus(const std::string& url, const std::string& group, int port,
                  const std::string& interface)
      : url_(url), sender_(sender_tag()) {
    fd_ = socket(AF_INET, SOCK_DGRAM, 0);
    if (fd_ < 0) throw CanBusError(url + ": socket: " + std::strerror(errno));
    const int yes = 1;
    const unsigned char ttl = 1, loop = 1;
    in_addr group_address{}, interface_address{};
    if (inet_pton(AF_INET, group.c_str(), &group_address) != 1 ||
        (ntohl(group_address.s_addr) >> 28) != 0xE) {
      fail("'" + group + "' is not an IPv4 multicast group");
    }
    if (inet_pton(AF_INET, interface.c_str(), &interface_address) != 1) {
      fail("'" + interface + "' is not an IPv4 interface address");
    }
    sockaddr_in bind_address{};
    bind_address.sin_family = AF_INET;
    bind_address.sin_port = htons(static_cast<std::uint16_t>(port));
    bind_address.sin_addr.s_addr = htonl(INADDR_ANY);
    ip_mreq membership{};
    membership.imr_multiaddr = group_address;
    membership.imr_interface = interface_address;
    if (setsockopt(fd_, SOL_SOCKET, SO_REUSEADDR, &yes, sizeof yes) < 0 ||
        setsockopt(fd_, IPPROTO_IP, IP_MULTICAST_TTL, &ttl, sizeof ttl) < 0 ||
        setsockopt(fd_, IPPROTO_IP, IP_MULTICAST_LOOP, &loop, sizeof loop) < 0 ||
        setsockopt(fd_, IPPROTO_IP, IP_MULTICAST_IF, &interface_address, sizeof interface_address) <
            0 ||
        bind(fd_, reinterpret_cast<sockaddr*>(&bind_address), sizeof bind_address) < 0 ||
        setsockopt(fd_, IPPROTO_IP, IP_ADD_MEMBERSHIP, &membership, sizeof membership) < 0) {
      fail(std::strerror(errno));
    }
    destination_.sin_family = AF_INET;
    destination_.sin_port = htons(static_cast<std::uint16_t>(port));
    destination_.sin_addr = group_address;
  }
  ~UdpMulticastBus() override {
    if (fd_ >= 0) close(fd_);
  }

  bool receive(CanFrame& frame, int timeout_ms) override {
    const auto deadline = std::chrono::steady_clock::now() + std::chrono::milliseconds(timeout_ms);
    while (true) {
      const auto left = std::chrono::duration_cast<std::chrono::milliseconds>(
                            deadline - std::chrono::steady_clock::now())
                            .count();
      if (!wait_readable(fd_, static_cast<int>(std::max<long long>(left, 0)))) return false;
      char buffer[4096];
      // MSG_TRUNC: the datagram's real size, so that a longer one is not read as its first part.
      const ssize_t size = recv(fd_, buffer, sizeof buffer, MSG_TRUNC);
      if (size <= 0) return false;
      const std::string problem =
          static_cast<std::size_t>(size) > sizeof buffer
              ? "datagram of " + std::to_string(size) + " bytes, larger than any frame"
              : decode_udp_multicast_datagram(buffer, static_cast<std::size_t>(size), frame);
      // The group loops our own frames back; a CAN controller does not receive its own. Another
      // ARAS sender's tag is no interface name: the frame is on this bus.
      if (problem.empty() && frame.channel == sender_) continue;
      if (problem.empty() && frame.channel.rfind(kSenderPrefix, 0) == 0) frame.channel.clear();
      if (problem.empty()) return true;
      ++malformed_;
      last_receive_error_ = url_ + ": malformed datagram: " + problem;
    }
  }

  bool send(const CanFrame& frame) override {
    msgpack::sbuffer buffer;
    msgpack::packer<msgpack::sbuffer> p(buffer);
    p.pack_map(11);
    p.pack(std::string("timestamp"));
    p.pack(frame.timestamp > 0.0 ? frame.timestamp : now_seconds());
    p.pack(std::string("arbitration_id"));
    p.pack(frame.id);
    p.pack(std::string("is_extended_id"));
    p.pack(frame.extended);
    p.pack(std::string("is_remote_frame"));
    p.pack(frame.rtr);
    p.pack(std::string("is_error_frame"));
    p.pack(frame.error);
    // The channel names the sender, so that it can skip its own frames (looped back).
    p.pack(std::string("channel"));
    p.pack(frame.channel.empty() ? sender_ : frame.channel);
    p.pack(std::string("dlc"));
    p.pack(static_cast<unsigned>(frame.length));
    p.pack(std::string("data"));
    p.pack_bin(frame.rtr ? 0 : frame.length);
    p.pack_bin_body(reinterpret_cast<const char*>(frame.data.data()), frame.rtr ? 0 : frame.length);
    p.pack(std::string("is_fd"));
    p.pack(frame.fd);
    p.pack(std::string("bitrate_switch"));
    p.pack(frame.brs);
    p.pack(std::string("error_state_indicator"));
    p.pack(frame.esi);
    const ssize_t sent =
        sendto(fd_, buffer.data(), buffer.size(), 0,
               reinterpret_cast<const sockaddr*>(&destination_), sizeof destination_);
    if (sent != static_cast<ssize_t>(buffer.size())) {
      last_error_ = url_ + ": send: " + std::strerror(errno);
      return false;
    }
    return true;
  }
  std::uint64_t malformed() const override { return malformed_; }
  std::uint64_t discard_queued() override {
    std::uint64_t discarded = 0;
    char byte;
    while (wait_readable(fd_, 0) && recv(fd_, &byte, 1, MSG_TRUNC) >= 0) ++discarded;
    return discarded;
  }
  std::string lockstep_channel() const override { return "can:" + url_; }

 private:
  [[noreturn]] void fail(const std::string& why) {
    close(fd_);
    fd_ = -1;
    throw CanBusError(url_ + ": " + why);
  }

  // Unique among the buses of the machine: the process and this bus's number in it.
  static constexpr const char* kSenderPrefix = "aras-sender-";
  static std::string sender_tag() {
    static std::atomic<unsigned> buses{0};
    return kSenderPrefix + std::to_string(getpid()) + "-" + std::to_string(buses.fetch_add(1));
  }

  // Any malformed datagram is rejected, never trusted.
  std::string url_;
  std::string sender_;
  int fd_ = -1;
  sockaddr_in destination_{};
  std::uint64_t malformed_ = 0;
};

// ---------------------------------------------------------------------------------------------
class SocketCanBus final : public CanBus {
 public:
  SocketCanBus(const std::string& interface, const CanBusOptions& options)
      : url_("socketcan:" + interface) {
    fd_ = socket(PF_CAN, SOCK_RAW, CAN_RAW);
    if (fd_ < 0) {
      if (errno == EAFNOSUPPORT) {
        throw CanBusError(url_ +
                          ": this kernel has no SocketCAN support (socket(PF_CAN) failed "
                          "with EAFNOSUPPORT; CONFIG_CAN is not enabled)");
      }
      throw CanBusError(url_ + ": socket: " + std::strerror(errno));
    }
    ifreq request{};
    std::strncpy(request.ifr_name, interface.c_str(), IFNAMSIZ - 1);
    if (ioctl(fd_, SIOCGIFINDEX, &request) < 0) fail("no such CAN interface");
    if (!options.receive_ids.empty()) {
      // Exact matches on the identifier, its format and "not a remote request": the kernel
      // keeps such filters in per-identifier tables (/proc/net/can/rcvlist_sff, _eff) instead
      // of a list it walks for every frame.
      std::vector<can_filter> filters;
      for (const CanIdentifier& i : options.receive_ids) {
        filters.push_back(
            {i.id | (i.extended ? CAN_EFF_FLAG : 0u),
             (i.extended ? CAN_EFF_MASK : CAN_SFF_MASK) | CAN_EFF_FLAG | CAN_RTR_FLAG});
      }
      if (setsockopt(fd_, SOL_CAN_RAW, CAN_RAW_FILTER, filters.data(),
                     static_cast<socklen_t>(filters.size() * sizeof(can_filter))) < 0) {
        fail(std::string("CAN_RAW_FILTER: ") + std::strerror(errno));
      }
    }
    const can_err_mask_t errors = CAN_ERR_MASK;
    const int yes = 1;
    setsockopt(fd_, SOL_CAN_RAW, CAN_RAW_ERR_FILTER, &errors, sizeof errors);
    setsockopt(fd_, SOL_SOCKET, SO_TIMESTAMP, &yes, sizeof yes);
    setsockopt(fd_, SOL_SOCKET, SO_RXQ_OVFL, &yes, sizeof yes);
    sockaddr_can address{};
    address.can_family = AF_CAN;
    address.can_ifindex = request.ifr_ifindex;
    if (bind(fd_, reinterpret_cast<sockaddr*>(&address), sizeof address) < 0) {
      fail(std::string("bind: ") + std::strerror(errno));
    }
  }
  ~SocketCanBus() override {
    if (fd_ >= 0) close(fd_);
  }

  bool receive(CanFrame& frame, int timeout_ms) override {
    if (!wait_readable(fd_, timeout_ms)) return false;
    can_frame raw{};
    iovec io{&raw, sizeof raw};
    char control[CMSG_SPACE(sizeof(timeval)) + CMSG_SPACE(sizeof(std::uint32_t))];
    msghdr message{};
    message.msg_iov = &io;
    message.msg_iovlen = 1;
    message.msg_control = control;
    message.msg_controllen = sizeof control;
    if (recvmsg(fd_, &message, 0) < static_cast<ssize_t>(sizeof raw)) return false;
    frame = CanFrame{};
    frame.timestamp = now_seconds();
    for (cmsghdr* c = CMSG_FIRSTHDR(&message); c != nullptr; c = CMSG_NXTHDR(&message, c)) {
      if (c->cmsg_level == SOL_SOCKET && c->cmsg_type == SO_TIMESTAMP) {
        timeval stamp{};
        std::memcpy(&stamp, CMSG_DATA(c), sizeof stamp);
        frame.timestamp = static_cast<double>(stamp.tv_sec) + stamp.tv_usec * 1e-6;
      } else if (c->cmsg_level == SOL_SOCKET && c->cmsg_type == SO_RXQ_OVFL) {
        std::uint32_t dropped = 0;  // the socket's total, wrapping at 2^32
        std::memcpy(&dropped, CMSG_DATA(c), sizeof dropped);
        overflowed_ += static_cast<std::uint32_t>(dropped - last_dropped_);
        last_dropped_ = dropped;
      }
    }
    frame.extended = raw.can_id & CAN_EFF_FLAG;
    frame.rtr = raw.can_id & CAN_RTR_FLAG;
    frame.error = raw.can_id & CAN_ERR_FLAG;
    frame.id = raw.can_id & (frame.extended ? CAN_EFF_MASK : CAN_SFF_MASK);
    frame.length = std::min<std::uint8_t>(raw.can_dlc, 8);
    std::memcpy(frame.data.data(), raw.data, frame.length);
    return true;
  }

  bool send(const CanFrame& frame) override {
    can_frame raw{};
    raw.can_id = frame.id | (frame.extended ? CAN_EFF_FLAG : 0u) | (frame.rtr ? CAN_RTR_FLAG : 0u);
    raw.can_dlc = std::min<std::uint8_t>(frame.length, 8);
    std::memcpy(raw.data, frame.data.data(), raw.can_dlc);
    if (write(fd_, &raw, sizeof raw) != static_cast<ssize_t>(sizeof raw)) {
      last_error_ = url_ + ": write: " + std::strerror(errno);
      return false;
    }
    return true;
  }
  std::uint64_t overflowed() const override { return overflowed_; }
  std::uint64_t discard_queued() override {
    std::uint64_t discarded = 0;
    CanFrame frame;
    while (receive(frame, 0)) ++discarded;
    overflowed_ = 0;  // what overflowed before now was part of that backlog
    return discarded;
  }

 private:
  [[noreturn]] void fail(const std::string& why) {
    close(fd_);
    fd_ = -1;
    throw CanBusError(url_ + ": " + why);
  }
  std::string url_;
  int fd_ = -1;
  std::uint64_t overflowed_ = 0;
  std::uint32_t last_dropped_ = 0;  // SO_RXQ_OVFL's count at the last frame
};

}  // namespace

std::string decode_udp_multicast_datagram(const char* data, std::size_t size, CanFrame& frame) {
  try {
    std::size_t used = 0;
    // Bounded like a frame, so that a datagram announcing a 2^32-element array is refused
    // instead of allocated (the fuzzer found one asking for 128 GiB).
    const msgpack::unpack_limit limit(/*array=*/16, /*map=*/32, /*str=*/256, /*bin=*/64,
                                      /*ext=*/0, /*depth=*/2);
    const msgpack::object_handle handle =
        msgpack::unpack(data, size, used, nullptr, nullptr, limit);
    if (used != size) return std::to_string(size - used) + " bytes after the frame";
    const msgpack::object& root = handle.get();
    if (root.type != msgpack::type::MAP) return "not a msgpack map";
    frame = CanFrame{};
    bool has_id = false, has_data = false;
    for (std::uint32_t i = 0; i < root.via.map.size; ++i) {
      const msgpack::object_kv& kv = root.via.map.ptr[i];
      if (kv.key.type != msgpack::type::STR) return "a key that is not a string";
      const std::string key = kv.key.as<std::string>();
      const msgpack::object& v = kv.val;
      if (key == "timestamp") {
        frame.timestamp = v.as<double>();
      } else if (key == "arbitration_id") {
        frame.id = v.as<std::uint32_t>();
        has_id = true;
      } else if (key == "is_extended_id") {
        frame.extended = v.as<bool>();
      } else if (key == "is_remote_frame") {
        frame.rtr = v.as<bool>();
      } else if (key == "is_error_frame") {
        frame.error = v.as<bool>();
      } else if (key == "channel") {
        if (v.type == msgpack::type::STR)
          frame.channel = v.as<std::string>();
        else if (v.type == msgpack::type::POSITIVE_INTEGER)
          frame.channel = std::to_string(v.as<std::uint64_t>());
      } else if (key == "dlc") {
        const auto dlc = v.as<unsigned>();
        if (dlc > 64) return "dlc " + std::to_string(dlc);
        frame.length = static_cast<std::uint8_t>(dlc);
      } else if (key == "data") {
        if (v.type != msgpack::type::BIN || v.via.bin.size > 64) return "data not 0..64 bytes";
        std::memcpy(frame.data.data(), v.via.bin.ptr, v.via.bin.size);
        frame.length = static_cast<std::uint8_t>(v.via.bin.size);
        has_data = true;
      } else if (key == "is_fd") {
        frame.fd = v.as<bool>();
      } else if (key == "bitrate_switch") {
        frame.brs = v.as<bool>();
      } else if (key == "error_state_indicator") {
        frame.esi = v.as<bool>();
      }
    }
    if (!has_id || (!has_data && !frame.rtr)) return "no arbitration_id or data";
    if (frame.id > (frame.extended ? 0x1FFFFFFFu : 0x7FFu)) return "identifier out of range";
    if (!frame.fd && frame.length > 8) return "more than 8 bytes in a classic frame";
    return "";
  } catch (const std::exception& e) {
    return std::string("not a frame (") + e.what() + ")";
  }
}

std::unique_ptr<CanBus> open_can_bus(const std::string& url, const CanBusOptions& options) {
  if (url.rfind("socketcan:", 0) == 0) {
    const std::string interface = url.substr(10);
    if (interface.empty() || interface.size() >= IFNAMSIZ)
      throw CanBusError(url + ": bad interface name");
    return std::make_unique<SocketCanBus>(interface, options);
  }
  if (url.rfind("candump:", 0) == 0) {
    return std::make_unique<CandumpBus>(url.substr(8), options.replay_realtime);
  }
  const std::string udp = "udp-multicast://";
  if (url.rfind(udp, 0) == 0) {
    std::string rest = url.substr(udp.size());
    std::string group = "239.74.163.2";
    int port = 43113;
    if (!rest.empty()) {
      const std::size_t colon = rest.rfind(':');
      group = rest.substr(0, colon);
      if (colon != std::string::npos) {
        char* end = nullptr;
        const long value = std::strtol(rest.c_str() + colon + 1, &end, 10);
        if (*end != '\0' || value <= 0 || value > 65535) throw CanBusError(url + ": bad port");
        port = static_cast<int>(value);
      }
    }
    return std::make_unique<UdpMulticastBus>(
        "udp-multicast://" + group + ":" + std::to_string(port), group, port,
        options.multicast_interface);
  }
  throw CanBusError("'" + url +
                    "' is not a CAN URL (socketcan:IFNAME, udp-multicast://GROUP:PORT, "
                    "candump:FILE)");
}

}  // namespace aras::gateway
