// The one log format: program, level, message, on one line.
#include "aras/runtime/log.hpp"

#include <gtest/gtest.h>

namespace aras::runtime {
namespace {

TEST(Log, OneLinePerEntryNamingProgramAndLevel) {
  ASSERT_EQ(std::getenv("JOURNAL_STREAM"), nullptr) << "run outside systemd";
  set_log_program("aras-test");
  testing::internal::CaptureStderr();
  log(LogLevel::kWarning, "lockstep step 3 waits\nfor aras/road/ahead");
  log(LogLevel::kError, "cannot plan");
  log(LogLevel::kDebug, "not shown at the default level");
  EXPECT_EQ(testing::internal::GetCapturedStderr(),
            "aras-test: warning: lockstep step 3 waits for aras/road/ahead\n"
            "aras-test: error: cannot plan\n");
  EXPECT_TRUE(log_enabled(LogLevel::kInfo));
  EXPECT_FALSE(log_enabled(LogLevel::kDebug));
}

}  // namespace
}  // namespace aras::runtime
