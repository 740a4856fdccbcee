#include "aras/runtime/sample_json.hpp"

#include <fastrtps/types/DynamicData.h>
#include <fastrtps/types/DynamicDataFactory.h>
#include <fastrtps/types/DynamicPubSubType.h>
#include <fastrtps/types/DynamicType.h>
#include <fastrtps/types/DynamicTypeMember.h>
#include <fastrtps/types/MemberDescriptor.h>
#include <fastrtps/types/TypeDescriptor.h>
#include <fastrtps/types/TypeObjectFactory.h>

#include <cstring>
#include <exception>
#include <map>
#include <string>

#include "aras/msg/register_all_types.hpp"
#include "aras/runtime/bus.hpp"
#include "aras/runtime/user_error.hpp"

namespace aras::runtime {

namespace types = eprosima::fastrtps::types;

namespace {

types::DynamicType_ptr resolve_alias(types::DynamicType_ptr type) {
  while (type && type->get_kind() == types::TK_ALIAS) {
    type = type->get_descriptor()->get_base_type();
  }
  return type;
}

Json struct_json(types::DynamicData& data, const types::DynamicType_ptr& type);
Json collection_json(types::DynamicData& data, const types::DynamicType_ptr& type);

// The value with id `id` inside `owner` (a struct member or a collection element).
Json value_json(types::DynamicData& owner, types::MemberId id, types::DynamicType_ptr type) {
  type = resolve_alias(type);
  switch (type->get_kind()) {
    case types::TK_BOOLEAN:
      return owner.get_bool_value(id);
    case types::TK_BYTE:
      return owner.get_byte_value(id);
    case types::TK_CHAR8:
      return std::string(1, owner.get_char8_value(id));
    case types::TK_INT16:
      return owner.get_int16_value(id);
    case types::TK_INT32:
      return owner.get_int32_value(id);
    case types::TK_INT64:
      return owner.get_int64_value(id);
    case types::TK_UINT16:
      return owner.get_uint16_value(id);
    case types::TK_UINT32:
      return owner.get_uint32_value(id);
    case types::TK_UINT64:
      return owner.get_uint64_value(id);
    case types::TK_FLOAT32:
      return owner.get_float32_value(id);
    case types::TK_FLOAT64:
      return owner.get_float64_value(id);
    case types::TK_STRING8:
      return owner.get_string_value(id);
    case types::TK_ENUM: {
      // A value no enumerator names (a foreign writer's bytes) has no name: its number.
      std::string name;
      if (owner.get_enum_value(name, id) == types::ReturnCode_t::RETCODE_OK) return name;
      std::uint32_t number = 0;
      if (owner.get_enum_value(number, id) == types::ReturnCode_t::RETCODE_OK) return number;
      return nullptr;
    }
    case types::TK_STRUCTURE:
    case types::TK_SEQUENCE:
    case types::TK_ARRAY: {
      types::DynamicData* nested = owner.loan_value(id);
      if (nested == nullptr) return nullptr;
      Json out = type->get_kind() == types::TK_STRUCTURE ? struct_json(*nested, type)
                                                         : collection_json(*nested, type);
      owner.return_loaned_value(nested);
      return out;
    }
    default:
      return nullptr;  // unions, maps, bitsets: not used on the ARAS bus
  }
}

Json struct_json(types::DynamicData& data, const types::DynamicType_ptr& type) {
  std::map<types::MemberId, types::DynamicTypeMember*> members;
  type->get_all_members(members);
  Json out = Json::object();
  for (const auto& [id, member] : members) {
    out[member->get_name()] = value_json(data, id, member->get_descriptor()->get_type());
  }
  return out;
}

Json collection_json(types::DynamicData& data, const types::DynamicType_ptr& type) {
  const types::DynamicType_ptr element = type->get_descriptor()->get_element_type();
  Json out = Json::array();
  const std::uint32_t count = data.get_item_count();
  for (std::uint32_t i = 0; i < count; ++i) out.push_back(value_json(data, i, element));
  return out;
}

}  // namespace

struct SampleJson::Decoder {
  types::DynamicType_ptr type;
  std::unique_ptr<types::DynamicPubSubType> pubsub;
};

namespace {

// A DynamicData decoded into keeps the elements of longer sequences it held before, so every
// sample gets a new one: the sample exactly as published.
struct FreshData {
  explicit FreshData(const types::DynamicType_ptr& type)
      : data(types::DynamicDataFactory::get_instance()->create_data(type)) {}
  ~FreshData() { types::DynamicDataFactory::get_instance()->delete_data(data); }
  FreshData(const FreshData&) = delete;
  FreshData& operator=(const FreshData&) = delete;
  types::DynamicData* data;
};

}  // namespace

SampleJson::SampleJson(std::string_view topic) : decoder_(std::make_unique<Decoder>()) {
  const TopicInfo* info = find_bus_topic(topic);
  if (info == nullptr)
    throw UserError("'" + std::string(topic) + "' is not a topic of the ARAS bus");
  aras::msg::register_all_types();
  const std::string type_name(info->type_name);
  auto* factory = types::TypeObjectFactory::get_instance();
  const types::TypeIdentifier* identifier = factory->get_type_identifier(type_name, true);
  const types::TypeObject* object = factory->get_type_object(type_name, true);
  if (identifier == nullptr || object == nullptr) {
    throw std::runtime_error("no type information for " + type_name);
  }
  decoder_->type = factory->build_dynamic_type(type_name, identifier, object);
  decoder_->pubsub = std::make_unique<types::DynamicPubSubType>(decoder_->type);
}

SampleJson::~SampleJson() = default;

bool SampleJson::decode(const std::vector<std::uint8_t>& payload, Json& out) {
  eprosima::fastrtps::rtps::SerializedPayload_t serialized(
      static_cast<std::uint32_t>(payload.size()));
  std::memcpy(serialized.data, payload.data(), payload.size());
  serialized.length = static_cast<std::uint32_t>(payload.size());
  const FreshData sample(decoder_->type);
  try {
    if (!decoder_->pubsub->deserialize(&serialized, sample.data)) return false;
  } catch (const std::exception&) {  // fastcdr: a length or value the type cannot hold
    return false;
  }
  out = struct_json(*sample.data, decoder_->type);
  return true;
}

}  // namespace aras::runtime
