// The scalar members of a bus type by their IDL names, so that code driven by configuration (the
// gateway's DBC mapping) reads and writes samples without a line of per-topic C++. The tables
// themselves are generated from idl/ (aras/bus/fields.hpp); this header holds no DDS type.
#pragma once

#include <cstddef>
#include <string_view>

namespace aras::runtime {

enum class FieldKind {
  kReal,         // double, float
  kInteger,      // octet, short, long, long long, signed or unsigned
  kBoolean,      // boolean: 0 or 1
  kEnumeration,  // an IDL enum: the value is the enumerator's index
};

// What the IDL declares of one scalar member.
struct FieldInfo {
  std::string_view name;  // the IDL member name
  std::string_view type;  // the IDL type: "double", "octet", "GnssFixType"
  FieldKind kind;
  double minimum;  // the smallest value the type holds (-inf for reals) [unit of the field]
  double maximum;  // the largest [unit of the field]
  const std::string_view* enumerators;  // kEnumeration: the names, index = value; else nullptr
  std::size_t enumerator_count;         // [-]
};

// A member of sample type T, read and written as a double: booleans as 0/1, enumerations as the
// index of the enumerator. `set` takes a value the caller has checked against `info`.
template <class T>
struct FieldAccess {
  const FieldInfo* info;
  void (*set)(T& sample, double value);
  double (*get)(const T& sample);
};

// The enumerator at `value` of an enumeration field; empty when the value names none (a foreign
// writer's bytes decode to any 32-bit number).
inline std::string_view enumerator_name(const FieldInfo& field, double value) {
  if (field.kind != FieldKind::kEnumeration || !(value >= 0.0) ||
      value >= static_cast<double>(field.enumerator_count))
    return {};
  return field.enumerators[static_cast<std::size_t>(value)];
}

}  // namespace aras::runtime
