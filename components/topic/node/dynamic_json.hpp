// Writes a DDS sample as JSON through the type's TypeObject (generated from the IDL by
// fastddsgen -typeobject), so that field names are exactly the IDL's and no topic needs code here.
#pragma once

#include <fastrtps/types/DynamicData.h>
#include <fastrtps/types/DynamicTypePtr.h>

#include <string>

#include "aras/runtime/json_writer.hpp"

namespace aras::topic {

// The dynamic type of a registered IDL type, e.g. "aras::msg::Imu"; nullptr if unknown.
eprosima::fastrtps::types::DynamicType_ptr dynamic_type_of(const std::string& type_name);

void write_json(runtime::JsonWriter& out, eprosima::fastrtps::types::DynamicData& sample,
                const eprosima::fastrtps::types::DynamicType_ptr& type);

}  // namespace aras::topic
