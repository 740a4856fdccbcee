#include "aras/runtime/participant_ids.hpp"

#include <gtest/gtest.h>
#include <netinet/in.h>
#include <sys/socket.h>
#include <unistd.h>

#include <cstdio>
#include <set>
#include <string>

namespace aras::runtime {
namespace {

class ParticipantIds : public ::testing::Test {
 protected:
  void TearDown() override { std::remove(file_.c_str()); }
  std::optional<std::uint32_t> take(std::uint32_t ids, const std::set<std::uint32_t>& used = {}) {
    return take_participant_id(
        file_, ids, [&](std::uint32_t id) { return used.count(id) > 0; }, why_);
  }
  std::string file_ = ::testing::TempDir() + "participant_turn_" + std::to_string(getpid());
  std::string why_;
};

TEST_F(ParticipantIds, AreHandedOutInTurnSoAFreedIdWaitsForAllOthers) {
  EXPECT_EQ(take(4), 0u);
  EXPECT_EQ(take(4), 1u);
  // 0's owner died: its id is free, but the turn goes on.
  EXPECT_EQ(take(4), 2u);
  EXPECT_EQ(take(4), 3u);
  EXPECT_EQ(take(4), 0u);
}

TEST_F(ParticipantIds, SkipIdsInUseAndSayWhenNoneIsLeft) {
  EXPECT_EQ(take(4, {0, 1}), 2u);
  EXPECT_EQ(take(4, {3, 0}), 1u);
  EXPECT_EQ(take(3, {0, 1, 2}), std::nullopt);
  EXPECT_NE(why_.find("all 3 participant ids are in use"), std::string::npos) << why_;
}

TEST_F(ParticipantIds, ACounterOutOfRangeStartsAgainAtZero) {
  EXPECT_EQ(take(8), 0u);
  EXPECT_EQ(take(8), 1u);
  EXPECT_EQ(take(8), 2u);
  EXPECT_EQ(take(2), 0u);  // a profile with fewer ids than the counter's last
}

TEST_F(ParticipantIds, AnUnusableFileIsNamed) {
  file_ = "/nonexistent/dir/turn";
  EXPECT_EQ(take(4), std::nullopt);
  EXPECT_NE(why_.find("/nonexistent/dir/turn"), std::string::npos) << why_;
}

TEST(UdpPortInUse, IsTrueWhileAnAddressHoldsThePortAndFalseOnceItIsClosed) {
  const int fd = socket(AF_INET, SOCK_DGRAM, 0);
  ASSERT_GE(fd, 0);
  sockaddr_in address{};
  address.sin_family = AF_INET;
  address.sin_addr.s_addr = htonl(INADDR_LOOPBACK);  // as Fast DDS binds the loopback profile
  ASSERT_EQ(bind(fd, reinterpret_cast<const sockaddr*>(&address), sizeof address), 0);
  socklen_t size = sizeof address;
  ASSERT_EQ(getsockname(fd, reinterpret_cast<sockaddr*>(&address), &size), 0);
  const std::uint32_t port = ntohs(address.sin_port);
  EXPECT_TRUE(udp_port_in_use(port));
  close(fd);
  EXPECT_FALSE(udp_port_in_use(port));
}

}  // namespace
}  // namespace aras::runtime
