#include "aras/gateway/frame_check.hpp"

namespace aras::gateway {

FrameCheck check_frame(const Dbc& dbc, const CanFrame& frame, E2eChecker& checker,
                       std::vector<DecodedSignal>& decoded) {
  FrameCheck check;
  if (frame.error) {
    check.error = "error frame";
    return check;
  }
  if (frame.rtr) {
    check.error = "remote request";
    return check;
  }
  check.message = dbc.message(frame.id, frame.extended);
  const DbcMessage* message = check.message;
  if (message == nullptr) {
    check.error = "unknown identifier";
  } else if (frame.length != message->dlc) {
    check.error =
        "DLC " + std::to_string(frame.length) + ", DBC says " + std::to_string(message->dlc);
  } else if (!decode_message(*message, frame, decoded)) {
    check.error = "a signal lies past the frame";
  } else if (const auto e2e = e2e_signals(*message)) {
    const E2eResult result = checker.check(*message, *e2e, frame);
    if (result != E2eResult::kOk) check.error = to_string(result);
    check.lost = checker.last_lost();
  }
  if (check.error.empty()) {
    for (const DecodedSignal& d : decoded) {
      if (!d.in_range) {
        check.error = d.signal->name + " out of its DBC range";
        break;
      }
    }
  }
  return check;
}

}  // namespace aras::gateway
