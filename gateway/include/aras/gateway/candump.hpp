// can-utils candump log lines, e.g. "(1436509052.249713) can0 123#DEADBEEF": 3 hex digits for a
// standard id, 8 for an extended one (CAN_ERR_FLAG 0x20000000 marks an error frame), "#R[len]"
// for a remote request, "##<flags><data>" for CAN FD (flags: 1 = BRS, 2 = ESI). Trailing tokens
// (candump's direction flags) are ignored.
#pragma once

#include <string>

#include "aras/gateway/can_frame.hpp"

namespace aras::gateway {

// False with `error` set on a malformed line.
bool parse_candump_line(const std::string& line, CanFrame& frame, std::string& error);

std::string format_candump_line(const CanFrame& frame);

}  // namespace aras::gateway
