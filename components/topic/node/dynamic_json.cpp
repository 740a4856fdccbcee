#include "dynamic_json.hpp"

#include <fastrtps/types/DynamicType.h>
#include <fastrtps/types/DynamicTypeMember.h>
#include <fastrtps/types/MemberDescriptor.h>
#include <fastrtps/types/TypeDescriptor.h>
#include <fastrtps/types/TypeObjectFactory.h>

#include <map>

#include "aras/msg/register_all_types.hpp"

namespace aras::topic {

namespace types = eprosima::fastrtps::types;
using runtime::JsonWriter;

namespace {

types::DynamicType_ptr resolve_alias(types::DynamicType_ptr type) {
  while (type && type->get_kind() == types::TK_ALIAS) {
    type = type->get_descriptor()->get_base_type();
  }
  return type;
}

void write_struct(JsonWriter& out, types::DynamicData& data, const types::DynamicType_ptr& type);
void write_collection(JsonWriter& out, types::DynamicData& data,
                      const types::DynamicType_ptr& type);

// The value with id `id` inside `owner` (a struct member or a collection element).
void write_value(JsonWriter& out, types::DynamicData& owner, types::MemberId id,
                 types::DynamicType_ptr type) {
  type = resolve_alias(type);
  switch (type->get_kind()) {
    case types::TK_BOOLEAN:
      out.value(owner.get_bool_value(id));
      return;
    case types::TK_BYTE:
      out.value(static_cast<std::uint64_t>(owner.get_byte_value(id)));
      return;
    case types::TK_CHAR8:
      out.value(std::string(1, owner.get_char8_value(id)));
      return;
    case types::TK_INT16:
      out.value(static_cast<std::int64_t>(owner.get_int16_value(id)));
      return;
    case types::TK_INT32:
      out.value(static_cast<std::int64_t>(owner.get_int32_value(id)));
      return;
    case types::TK_INT64:
      out.value(static_cast<std::int64_t>(owner.get_int64_value(id)));
      return;
    case types::TK_UINT16:
      out.value(static_cast<std::uint64_t>(owner.get_uint16_value(id)));
      return;
    case types::TK_UINT32:
      out.value(static_cast<std::uint64_t>(owner.get_uint32_value(id)));
      return;
    case types::TK_UINT64:
      out.value(static_cast<std::uint64_t>(owner.get_uint64_value(id)));
      return;
    case types::TK_FLOAT32:
      out.value(static_cast<double>(owner.get_float32_value(id)));
      return;
    case types::TK_FLOAT64:
      out.value(owner.get_float64_value(id));
      return;
    case types::TK_STRING8:
      out.value(owner.get_string_value(id));
      return;
    case types::TK_ENUM: {
      std::string name;
      if (owner.get_enum_value(name, id) == types::ReturnCode_t::RETCODE_OK) {
        out.value(name);
      } else {
        out.null();
      }
      return;
    }
    case types::TK_STRUCTURE:
    case types::TK_SEQUENCE:
    case types::TK_ARRAY: {
      types::DynamicData* nested = owner.loan_value(id);
      if (nested == nullptr) {
        out.null();
        return;
      }
      if (type->get_kind() == types::TK_STRUCTURE) {
        write_struct(out, *nested, type);
      } else {
        write_collection(out, *nested, type);
      }
      owner.return_loaned_value(nested);
      return;
    }
    default:
      out.null();  // unions, maps, bitsets: not used on the ARAS bus
  }
}

void write_struct(JsonWriter& out, types::DynamicData& data, const types::DynamicType_ptr& type) {
  std::map<types::MemberId, types::DynamicTypeMember*> members;
  type->get_all_members(members);
  out.begin_object();
  for (const auto& [id, member] : members) {
    out.key(member->get_name());
    write_value(out, data, id, member->get_descriptor()->get_type());
  }
  out.end_object();
}

void write_collection(JsonWriter& out, types::DynamicData& data,
                      const types::DynamicType_ptr& type) {
  const types::DynamicType_ptr element = type->get_descriptor()->get_element_type();
  out.begin_array();
  const std::uint32_t count = data.get_item_count();
  for (std::uint32_t i = 0; i < count; ++i) write_value(out, data, i, element);
  out.end_array();
}

}  // namespace

types::DynamicType_ptr dynamic_type_of(const std::string& type_name) {
  aras::msg::register_all_types();
  auto* factory = types::TypeObjectFactory::get_instance();
  const types::TypeIdentifier* identifier = factory->get_type_identifier(type_name, true);
  const types::TypeObject* object = factory->get_type_object(type_name, true);
  if (identifier == nullptr || object == nullptr) return types::DynamicType_ptr(nullptr);
  return factory->build_dynamic_type(type_name, identifier, object);
}

void write_json(runtime::JsonWriter& out, types::DynamicData& sample,
                const types::DynamicType_ptr& type) {
  write_struct(out, sample, type);
}

}  // namespace aras::topic
