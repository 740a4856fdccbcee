// Compiled twice by the suite: as is it must build, and with ARAS_WRONG_PAIRING (a GNSS writer
// asked for on the IMU topic) it must not: the bus's typed topics make the mistake a compile error.
#include "aras/msg/sensorPubSubTypes.h"
#include "aras/runtime/node.hpp"

void advertise_imu(aras::runtime::Node& node) {
#ifdef ARAS_WRONG_PAIRING
  aras::runtime::Publisher<aras::msg::GnssPubSubType>& writer = node.advertise(aras::bus::kImu);
#else
  aras::runtime::Publisher<aras::msg::ImuPubSubType>& writer = node.advertise(aras::bus::kImu);
#endif
  (void)writer;
}

int main() { return 0; }
