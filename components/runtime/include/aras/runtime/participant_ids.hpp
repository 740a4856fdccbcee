// Which DDS participant id a starting node takes. Fast DDS gives a new participant the lowest id
// whose ports are free, and after a crash that is the dead participant's own. Its writers still
// send to the dead one's shared-memory port until each finds out, by a health check that waits
// up to 1 s, that nobody reads it: a reader SIGKILLed and restarted 0.5 s later, as systemd
// restarts it, got its first sample 1.5-3.5 s after its start; on an id of its own 0.04-0.2 s.
// So the ids are handed out in turn, one counter per domain shared by every node of the host:
// an id freed by a crash is taken again only once the turn has gone round all the others.
// (A shorter health check, healthy_check_timeout_ms, would shorten the wait too, but it also
// declares a reader that a loaded machine leaves unscheduled that long dead, and loses what its
// port held.)
#pragma once

#include <cstdint>
#include <functional>
#include <optional>
#include <string>

namespace aras::runtime {

// The next id in [0, ids) after the one the counter `turn_file` holds, skipping those for which
// `in_use` is true, and moves the counter to it (under an exclusive lock: nodes starting together
// take different ids). nullopt when every id is in use or the file cannot be used (`why` says
// which); the caller then lets Fast DDS choose.
std::optional<std::uint32_t> take_participant_id(const std::string& turn_file, std::uint32_t ids,
                                                 const std::function<bool(std::uint32_t)>& in_use,
                                                 std::string& why);

// Whether a UDP port is bound on any local address (a participant's unicast port: its owner
// alive) [-].
bool udp_port_in_use(std::uint32_t port);

}  // namespace aras::runtime
