#include "aras/runtime/instance_owners.hpp"

#include <gtest/gtest.h>

#include <string>

namespace {

using aras::runtime::InstanceOwners;

const std::string kCurve = "ARAS_FUNCTION_CURVE_WARNING";
const std::string kSpeed = "ARAS_FUNCTION_SPEED_ALERT";

TEST(InstanceOwners, AWriterMayWriteTheInstanceItsPartitionNames) {
  for (const bool secured : {false, true}) {
    InstanceOwners owners(secured);
    owners.announced("owner", {"", kCurve});
    std::string why;
    EXPECT_TRUE(owners.may_write("owner", kCurve, why));
    EXPECT_FALSE(owners.may_write("owner", kSpeed, why));
    EXPECT_EQ(why, "its writer owns " + kCurve);
  }
}

TEST(InstanceOwners, TheDefaultPartitionAloneWritesAnyInstanceOffASecuredBusOnly) {
  InstanceOwners open(false), secured(true);
  std::string why;
  for (InstanceOwners* owners : {&open, &secured}) owners->announced("tool", {""});
  EXPECT_TRUE(open.may_write("tool", kCurve, why));
  EXPECT_FALSE(secured.may_write("tool", kCurve, why));
  EXPECT_EQ(why, "its writer owns no instance (default partition only, on a secured bus)");
  open.announced("bare", {});  // no partition at all is the default one
  EXPECT_TRUE(open.may_write("bare", kSpeed, why));
}

TEST(InstanceOwners, AnUnknownWriterIsRefusedAndOneGoneIsKeptAWhile) {
  InstanceOwners owners(true);
  std::string why;
  EXPECT_FALSE(owners.may_write("stranger", kCurve, why));
  EXPECT_EQ(why, "its writer was never announced");
  owners.announced("owner", {"", kCurve});
  owners.gone("owner", 1'000'000'000);
  EXPECT_TRUE(owners.may_write("owner", kCurve, why)) << "its last samples are still its";
  owners.gone("another", 12'000'000'000);  // any later event forgets writers long gone
  EXPECT_FALSE(owners.may_write("owner", kCurve, why));
  owners.announced("owner", {"", kCurve});  // the same writer back: its own again
  EXPECT_TRUE(owners.may_write("owner", kCurve, why));
}

}  // namespace
