// The field tables generated from idl/ (aras/bus/fields.hpp): every scalar member by its IDL name
// and kind, the ranges of integer types, enumerators by name in IDL order, and accessors that
// write and read exactly that member.
#include "aras/bus/fields.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <string>

namespace aras {
namespace {

const runtime::FieldInfo* field(const runtime::TopicInfo& topic, std::string_view name) {
  for (std::size_t i = 0; i < topic.field_count; ++i) {
    if (topic.fields[i].name == name) return &topic.fields[i];
  }
  return nullptr;
}

TEST(BusFields, ScalarMembersByIdlNameWithKindAndRange) {
  const runtime::TopicInfo& gnss = *bus::kGnss.info;
  ASSERT_EQ(gnss.field_count, 9u) << "the Header, a struct, is not a scalar member";
  EXPECT_EQ(gnss.fields[0].name, "latitude_deg") << "IDL order";
  const runtime::FieldInfo* fix = field(gnss, "fix_type");
  ASSERT_NE(fix, nullptr);
  EXPECT_EQ(fix->kind, runtime::FieldKind::kEnumeration);
  EXPECT_EQ(fix->type, "GnssFixType");
  ASSERT_EQ(fix->enumerator_count, 7u);
  EXPECT_EQ(runtime::enumerator_name(*fix, 3.0), "GNSS_FIX_3D");
  EXPECT_EQ(runtime::enumerator_name(*fix, 7.0), "") << "no such enumerator";
  const runtime::FieldInfo* satellites = field(gnss, "satellites");
  EXPECT_EQ(satellites->kind, runtime::FieldKind::kInteger);
  EXPECT_EQ(satellites->maximum, 65535.0);
  EXPECT_EQ(field(*bus::kVehicleSensors.info, "gear")->maximum, 255.0) << "octet";
  EXPECT_EQ(field(gnss, "valid")->kind, runtime::FieldKind::kBoolean);
  EXPECT_TRUE(std::isinf(field(gnss, "speed")->maximum));
  EXPECT_EQ(field(*bus::kWarning.info, "reason"), nullptr) << "strings are not scalars";
  EXPECT_EQ(field(*bus::kWarning.info, "function")->type, "ArasFunction") << "the @key member";
  EXPECT_EQ(field(*bus::kHmiCommand.info, "function")->enumerator_count, 5u)
      << "an enum of an included IDL file";
}

TEST(BusFields, AccessorsWriteAndReadTheirMember) {
  msg::Gnss gnss;
  const auto& fields = bus::Fields<msg::Gnss>::kAll;
  for (std::size_t i = 0; i < fields.size(); ++i) {
    EXPECT_EQ(fields[i].info, &bus::kGnss.info->fields[i]) << "aligned with TopicInfo::fields";
  }
  const auto at = [&](std::string_view name) {
    for (const auto& f : fields) {
      if (f.info->name == name) return f;
    }
    throw std::runtime_error("no field " + std::string(name));
  };
  at("fix_type").set(gnss, 6.0);
  EXPECT_EQ(gnss.fix_type(), msg::GNSS_FIX_RTK_FIXED);
  at("satellites").set(gnss, 12.0);
  EXPECT_EQ(gnss.satellites(), 12);
  at("valid").set(gnss, 1.0);
  EXPECT_TRUE(gnss.valid());
  gnss.course(1.25);
  EXPECT_EQ(at("course").get(gnss), 1.25);
  EXPECT_EQ(at("fix_type").get(gnss), 6.0);
}

TEST(BusFields, WithTopicHandsOverTheTypedConstant) {
  std::string type;
  EXPECT_TRUE(bus::with_topic("aras/sensor/radar", [&](const auto& topic) {
    type = std::string(topic.info->type_name);
    using Sample = typename std::decay_t<decltype(topic)>::DataType::type;
    static_assert(std::is_class_v<Sample>);
  }));
  EXPECT_EQ(type, "aras::msg::Radar");
  EXPECT_FALSE(bus::with_topic("aras/sensor/lidar", [](const auto&) {}));
}

}  // namespace
}  // namespace aras
