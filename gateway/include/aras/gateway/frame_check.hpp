// What every received frame must pass before its values count as data: a DBC message for its
// identifier, the DBC's DLC, signals inside the frame, its E2E counter and CRC, and every signal
// inside its DBC range. Shared by the gateway node and its --decode bench mode.
#pragma once

#include <string>
#include <vector>

#include "aras/gateway/can_frame.hpp"
#include "aras/gateway/dbc.hpp"
#include "aras/gateway/e2e.hpp"
#include "aras/gateway/signal_codec.hpp"

namespace aras::gateway {

struct FrameCheck {
  const DbcMessage* message = nullptr;  // the frame's DBC message, if its identifier has one
  std::string error;                    // empty: good data, `decoded` holds its signals
  int lost = 0;  // good data: frames its E2E counter says were lost just before it [-]
};

FrameCheck check_frame(const Dbc& dbc, const CanFrame& frame, E2eChecker& checker,
                       std::vector<DecodedSignal>& decoded);

}  // namespace aras::gateway
