// dump_json(): the one way ARAS tools write JSON.
#include "aras/runtime/json.hpp"

#include <gtest/gtest.h>

#include <cmath>

namespace aras::runtime {
namespace {

TEST(Json, MembersInTheOrderSetOnOneLine) {
  Json out;
  out["z"] = 1.5;
  out["a"] = {-2, 3};
  out["ok"] = true;
  out["empty"] = Json::object();
  EXPECT_EQ(dump_json(out), R"({"z":1.5,"a":[-2,3],"ok":true,"empty":{}})");
  EXPECT_EQ(dump_json(Json{{"x", 1}}, 2), "{\n  \"x\": 1\n}");
}

TEST(Json, NonFiniteIsNullAndDoublesRoundTrip) {
  EXPECT_EQ(dump_json(Json{std::nan(""), INFINITY, 0.1, 1e-7}), "[null,null,0.1,1e-07]");
}

TEST(Json, StringsAreEscapedAndBytesThatAreNotUtf8Replaced) {
  EXPECT_EQ(dump_json(Json("a\"b\\c\n\x01")), R"("a\"b\\c\n\u0001")");
  EXPECT_EQ(dump_json(Json(std::string("ok\xff"))), "\"ok\xEF\xBF\xBD\"");
}

}  // namespace
}  // namespace aras::runtime
