#include "aras/runtime/participant_ids.hpp"

#include <fcntl.h>
#include <netinet/in.h>
#include <sys/file.h>
#include <sys/socket.h>
#include <sys/stat.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>

namespace aras::runtime {

namespace {

// A descriptor closed with its scope (a lock on it goes with it).
struct Descriptor {
  int fd = -1;
  ~Descriptor() {
    if (fd >= 0) close(fd);
  }
};

}  // namespace

std::optional<std::uint32_t> take_participant_id(const std::string& turn_file, std::uint32_t ids,
                                                 const std::function<bool(std::uint32_t)>& in_use,
                                                 std::string& why) {
  if (ids == 0) {
    why = "no participant id to take";
    return std::nullopt;
  }
  Descriptor file;
  file.fd = open(turn_file.c_str(), O_RDWR | O_CREAT | O_CLOEXEC, 0666);
  if (file.fd < 0) {
    why = turn_file + ": " + std::strerror(errno);
    return std::nullopt;
  }
  // Every user's nodes share it (the services' user, a root shell's tools): the umask must not
  // lock the others out. Fails harmlessly on a file another user made.
  fchmod(file.fd, 0666);
  if (flock(file.fd, LOCK_EX) != 0) {
    why = turn_file + ": " + std::strerror(errno);
    return std::nullopt;
  }
  std::uint32_t last = ids - 1;  // none handed out yet: start at 0
  if (pread(file.fd, &last, sizeof last, 0) != static_cast<ssize_t>(sizeof last) || last >= ids) {
    last = ids - 1;
  }
  for (std::uint32_t k = 1; k <= ids; ++k) {
    const std::uint32_t id = (last + k) % ids;
    if (in_use(id)) continue;
    if (pwrite(file.fd, &id, sizeof id, 0) != static_cast<ssize_t>(sizeof id)) {
      why = turn_file + ": " + std::strerror(errno);
      return std::nullopt;
    }
    return id;
  }
  why = "all " + std::to_string(ids) + " participant ids are in use";
  return std::nullopt;
}

bool udp_port_in_use(std::uint32_t port) {
  Descriptor socket_fd;
  socket_fd.fd = socket(AF_INET, SOCK_DGRAM | SOCK_CLOEXEC, 0);
  if (socket_fd.fd < 0) return false;  // cannot tell: Fast DDS will find out
  sockaddr_in address{};
  address.sin_family = AF_INET;
  address.sin_port = htons(static_cast<std::uint16_t>(port));
  address.sin_addr.s_addr = htonl(INADDR_ANY);
  // Without SO_REUSEADDR a wildcard bind fails while any address holds the port.
  return bind(socket_fd.fd, reinterpret_cast<const sockaddr*>(&address), sizeof address) != 0 &&
         errno == EADDRINUSE;
}

}  // namespace aras::runtime
