// Any bus sample as JSON, decoded from its serialized payload through its type's TypeObject
// (fastddsgen -typeobject, registered from the IDL, never received from the bus): member names
// exactly the IDL's, enumerators by name, nested structs and sequences as objects and arrays, no
// code per topic. For aras-topic echo, and for tools that hold recorded payloads.
#pragma once

#include <cstdint>
#include <memory>
#include <string_view>
#include <vector>

#include "aras/runtime/json.hpp"

namespace aras::runtime {

class SampleJson {
 public:
  // Throws UserError when `topic` is no bus topic.
  explicit SampleJson(std::string_view topic);
  ~SampleJson();
  SampleJson(const SampleJson&) = delete;
  SampleJson& operator=(const SampleJson&) = delete;

  // The sample in `payload` (encapsulation + CDR, as on the wire); false when it does not
  // decode as the topic's type.
  bool decode(const std::vector<std::uint8_t>& payload, Json& out);

 private:
  struct Decoder;  // Fast DDS's dynamic types stay out of this header
  std::unique_ptr<Decoder> decoder_;
};

}  // namespace aras::runtime
