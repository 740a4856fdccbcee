#include "aras/runtime/json_writer.hpp"

#include <gtest/gtest.h>

#include <cmath>

namespace aras::runtime {
namespace {

TEST(JsonWriter, CompactObjectWithNestedArray) {
  JsonWriter out;
  out.begin_object();
  out.key("a");
  out.value(1.5);
  out.key("list");
  out.begin_array();
  out.value(std::int64_t{-2});
  out.value(std::uint64_t{3});
  out.end_array();
  out.key("ok");
  out.value(true);
  out.key("empty");
  out.begin_object();
  out.end_object();
  out.end_object();
  EXPECT_EQ(out.str(), R"({"a":1.5,"list":[-2,3],"ok":true,"empty":{}})");
}

TEST(JsonWriter, NonFiniteIsNullAndDoublesRoundTrip) {
  JsonWriter out;
  out.begin_array();
  out.value(std::nan(""));
  out.value(INFINITY);
  out.value(0.1);
  out.value(1e-7);
  out.end_array();
  EXPECT_EQ(out.str(), "[null,null,0.1,1e-07]");
}

TEST(JsonWriter, EscapesStrings) { EXPECT_EQ(json_quote("a\"b\\c\n\x01"), R"("a\"b\\c\n\u0001")"); }

TEST(JsonWriter, FieldWithStringLiteralIsAString) {
  JsonWriter out;
  out.begin_object();
  out.field("level", "none");
  out.field("count", std::uint64_t{2});
  out.end_object();
  EXPECT_EQ(out.str(), R"({"level":"none","count":2})");
}

TEST(JsonWriter, Indented) {
  JsonWriter out(true);
  out.begin_object();
  out.key("x");
  out.value(1.0);
  out.end_object();
  EXPECT_EQ(out.str(), "{\n  \"x\": 1\n}");
}

}  // namespace
}  // namespace aras::runtime
