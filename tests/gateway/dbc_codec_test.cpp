// DBC parsing, bit-exact decoding and encoding, E2E protection against the independent vectors,
// and the candump format.
#include <gtest/gtest.h>

#include <chrono>
#include <fstream>
#include <random>
#include <sstream>

#include "aras/gateway/can_bus.hpp"
#include "aras/gateway/candump.hpp"
#include "aras/gateway/dbc.hpp"
#include "aras/gateway/e2e.hpp"
#include "aras/gateway/signal_codec.hpp"

namespace aras::gateway {
namespace {

const Dbc& vehicle_dbc() {
  static const Dbc dbc = load_dbc(ARAS_CAN_CONFIG_DIR "/motorcycle.dbc");
  return dbc;
}

std::string dbc_error(const std::string& text) {
  try {
    parse_dbc(text, "bad.dbc");
  } catch (const DbcError& e) {
    return e.what();
  }
  return "";
}

TEST(Dbc, ParsesTheVehicleDatabase) {
  const Dbc& dbc = vehicle_dbc();
  EXPECT_EQ(dbc.version, "1.0");
  EXPECT_EQ(dbc.nodes, (std::vector<std::string>{"IMU", "GNSS", "VIF", "RADAR", "ACM", "HMI"}));
  ASSERT_EQ(dbc.messages.size(), 9u);
  const DbcMessage* rates = dbc.message(0x100, false);
  ASSERT_NE(rates, nullptr);
  EXPECT_EQ(rates->name, "IMU_Rates");
  EXPECT_EQ(rates->cycle_time_ms, 10);
  const DbcSignal* roll = rates->signal("IMU_RollRate");
  ASSERT_NE(roll, nullptr);
  EXPECT_TRUE(roll->little_endian);
  EXPECT_TRUE(roll->is_signed);
  EXPECT_DOUBLE_EQ(roll->factor, 0.0001);
  EXPECT_DOUBLE_EQ(roll->minimum, -3.2768);
  EXPECT_EQ(roll->unit, "rad/s");
  EXPECT_EQ(roll->receivers, std::vector<std::string>{"ACM"});
  const DbcSignal* latitude = dbc.message("GNSS_Position")->signal("GNSS_Latitude");
  EXPECT_FALSE(latitude->little_endian);
  EXPECT_DOUBLE_EQ(latitude->factor, 1e-7) << "1E-007";
  EXPECT_EQ(dbc.message("GNSS_Velocity")->signal("GNSS_FixType")->values.at(3), "Fix3D");
  EXPECT_EQ(dbc.message("GNSS_Velocity")->signal("GNSS_Course")->comment,
            "Course over ground, clockwise from true north.");
  EXPECT_NE(dbc.comment.find("CRC-8/SAE-J1850"), std::string::npos);
  EXPECT_EQ(dbc.message("HMI_Command")->cycle_time_ms, 100);
}

TEST(Dbc, SyntaxErrorsNameTheLine) {
  EXPECT_EQ(dbc_error("VERSION \"1\"\n\nBO_ 256 M: 8 X\n SG_ S : 0|8@2+ (1,0) [0|1] \"\" Y\n"),
            "bad.dbc:4: byte order must be 0 or 1");
  EXPECT_EQ(dbc_error("BO_ 256 M: 8 X\n SG_ S : 0|8@1+ (1,0 [0|1] \"\" Y\n"),
            "bad.dbc:2: expected ')', found '['");
  EXPECT_EQ(dbc_error("BO_ 3000 M: 8 X\n"),
            "bad.dbc:1: standard id above 0x7FF without the extended bit");
  EXPECT_EQ(dbc_error("CM_ SG_ 999 S \"x\";\n"), "bad.dbc:1: no message with id 999");
  EXPECT_EQ(dbc_error("VERSION \"1\n"), "bad.dbc:1: unterminated string");
  EXPECT_THROW(load_dbc("/nonexistent.dbc"), DbcError);
}

// What would decode garbage or drop signals at run time is refused when the DBC loads.
TEST(Dbc, InconsistentDatabasesAreRefusedAtLoadWithTheLine) {
  const std::string head = "VERSION \"1\"\n\nBO_ 256 M: 8 X\n";
  EXPECT_EQ(dbc_error("VERSION \"1\"\n"), "bad.dbc:1: no message (BO_) in the DBC");
  EXPECT_EQ(
      dbc_error(head + " SG_ A : 0|8@1+ (1,0) [0|1] \"\" Y\n SG_ B : 4|8@1+ (1,0) [0|1] \"\" Y\n"),
      "bad.dbc:5: signal M.B shares bit 4 with A");
  EXPECT_EQ(
      dbc_error(head + " SG_ A : 7|8@0+ (1,0) [0|1] \"\" Y\n SG_ B : 0|1@1+ (1,0) [0|1] \"\" Y\n"),
      "bad.dbc:5: signal M.B shares bit 0 with A")
      << "Motorola: bit 7 down to bit 0 of byte 0";
  EXPECT_EQ(dbc_error(head + "BO_ 256 N: 8 X\n"),
            "bad.dbc:4: message N: id 256 is also message M's");
  EXPECT_EQ(dbc_error(head + "BO_ 257 M: 8 X\n"), "bad.dbc:4: message name M used twice");
  EXPECT_EQ(
      dbc_error(head + " SG_ A : 0|8@1+ (1,0) [0|1] \"\" Y\n SG_ A : 8|8@1+ (1,0) [0|1] \"\" Y\n"),
      "bad.dbc:5: signal M.A twice");
  EXPECT_EQ(dbc_error(head + " SG_ A : 60|8@1+ (1,0) [0|1] \"\" Y\n"),
            "bad.dbc:4: signal M.A reaches past the message's 8 bytes");
  EXPECT_EQ(dbc_error("BO_ 256 M: 2 X\n SG_ A : 16|8@1+ (1,0) [0|1] \"\" Y\n"),
            "bad.dbc:2: signal M.A reaches past the message's 2 bytes");
  for (const char* dlc : {"0", "9", "64"}) {
    EXPECT_EQ(dbc_error(std::string("BO_ 256 M: ") + dlc + " X\n"),
              std::string("bad.dbc:1: message M: DLC ") + dlc +
                  ", the gateway carries classic CAN frames of 1 to 8 bytes");
  }
  EXPECT_EQ(dbc_error(head + " SG_ A : 0|8@1+ (1,0) [5|1] \"\" Y\n"),
            "bad.dbc:4: signal M.A: minimum above maximum");
  EXPECT_EQ(dbc_error(head + " SG_ A m0 : 0|8@1+ (1,0) [0|1] \"\" Y\n"),
            "bad.dbc:4: signal M.A: multiplexed, but the message has no multiplexor (M)");
  EXPECT_EQ(dbc_error(head + "BA_ \"GenMsgCycleTime\" BO_ 256 -10;\n"),
            "bad.dbc:4: message M: negative GenMsgCycleTime");
  // Multiplexed under different values, signals may share bits; under the same value not.
  const std::string mux = head +
                          " SG_ S M : 0|8@1+ (1,0) [0|3] \"\" Y\n"
                          " SG_ A m0 : 8|8@1+ (1,0) [0|1] \"\" Y\n"
                          " SG_ B m1 : 8|8@1+ (1,0) [0|1] \"\" Y\n";
  EXPECT_EQ(dbc_error(mux), "");
  EXPECT_EQ(dbc_error(mux + " SG_ C m0 : 12|8@1+ (1,0) [0|1] \"\" Y\n"),
            "bad.dbc:7: signal M.C shares bit 12 with A");
}

TEST(Dbc, DirectoriesAndEmptyFilesAreNotDatabases) {
  const auto error_of = [](const std::string& path) {
    try {
      load_dbc(path);
    } catch (const DbcError& e) {
      return std::string(e.what());
    }
    return std::string();
  };
  EXPECT_EQ(error_of("/tmp"), "/tmp: is a directory, not a file (a DBC file)");
  EXPECT_EQ(error_of("/dev/null"), "/dev/null: is not a regular file (a DBC file)");
  EXPECT_EQ(error_of("/nonexistent.dbc"),
            "/nonexistent.dbc: cannot open: No such file or directory (a DBC file)");
}

DbcSignal signal(int start, int length, bool intel, bool is_signed) {
  DbcSignal s;
  s.start_bit = start, s.length = length, s.little_endian = intel, s.is_signed = is_signed;
  return s;
}

TEST(SignalCodec, IntelAndMotorolaBitPositions) {
  CanFrame frame;
  frame.length = 8;
  // Intel 12 bits from bit 4: value 0xABC -> byte0 high nibble C, byte1 AB.
  ASSERT_TRUE(encode_raw(signal(4, 12, true, false), 0xABC, frame));
  EXPECT_EQ(frame.data[0], 0xC0);
  EXPECT_EQ(frame.data[1], 0xAB);
  // Motorola 12 bits with MSB at bit 7 of byte 2: 0xABC -> byte2 AB, byte3 high nibble C.
  ASSERT_TRUE(encode_raw(signal(23, 12, false, false), 0xABC, frame));
  EXPECT_EQ(frame.data[2], 0xAB);
  EXPECT_EQ(frame.data[3], 0xC0);
  std::int64_t raw = 0;
  ASSERT_TRUE(decode_raw(signal(23, 12, false, false), frame, raw));
  EXPECT_EQ(raw, 0xABC);
  // Signed: 0xFFF in 12 bits is -1.
  ASSERT_TRUE(decode_raw(signal(4, 12, true, true), frame, raw));
  EXPECT_EQ(raw, static_cast<std::int64_t>(0xABC) - 4096);
  // Past the frame's end.
  CanFrame short_frame;
  short_frame.length = 2;
  EXPECT_FALSE(decode_raw(signal(23, 12, false, false), short_frame, raw));
  EXPECT_FALSE(encode_raw(signal(12, 8, true, false), 1, short_frame));
}

TEST(SignalCodec, EverySignalOfTheDatabaseRoundTripsBitForBit) {
  std::mt19937 rng(1);
  for (const DbcMessage& message : vehicle_dbc().messages) {
    for (int trial = 0; trial < 50; ++trial) {
      CanFrame frame;
      frame.length = static_cast<std::uint8_t>(message.dlc);
      std::vector<std::int64_t> written;
      for (const DbcSignal& s : message.signals) {
        const std::uint64_t bits = rng() | (static_cast<std::uint64_t>(rng()) << 32);
        std::uint64_t value = s.length == 64 ? bits : bits & ((std::uint64_t{1} << s.length) - 1);
        std::int64_t raw = static_cast<std::int64_t>(value);
        if (s.is_signed && s.length < 64 && ((value >> (s.length - 1)) & 1u)) {
          raw = static_cast<std::int64_t>(value | (~std::uint64_t{0} << s.length));
        }
        ASSERT_TRUE(encode_raw(s, raw, frame)) << s.name;
        written.push_back(raw);
      }
      std::vector<DecodedSignal> decoded;
      ASSERT_TRUE(decode_message(message, frame, decoded));
      ASSERT_EQ(decoded.size(), written.size());
      for (std::size_t i = 0; i < decoded.size(); ++i) {
        EXPECT_EQ(decoded[i].raw, written[i]) << message.name << "." << decoded[i].signal->name;
      }
    }
  }
}

TEST(SignalCodec, PhysicalScalingAndRange) {
  const DbcSignal& lat = *vehicle_dbc().message("GNSS_Position")->signal("GNSS_Latitude");
  std::int64_t raw = 0;
  ASSERT_TRUE(to_raw(lat, 45.4064, raw));
  EXPECT_EQ(raw, 454064000);
  EXPECT_NEAR(to_physical(lat, raw), 45.4064, 1e-9);
  const DbcSignal& throttle = *vehicle_dbc().message("VIF_RiderInput")->signal("VIF_Throttle");
  EXPECT_FALSE(to_raw(throttle, 200.0, raw)) << "8 bits of 0.4 %: at most 102 %";
  EXPECT_FALSE(to_raw(throttle, -1.0, raw));
}

TEST(SignalCodec, MultiplexedSignalsFollowTheirMultiplexor) {
  const Dbc dbc = parse_dbc(
      "BO_ 2566848741 Mux: 8 X\n"
      " SG_ Selector M : 0|8@1+ (1,0) [0|255] \"\" Y\n"
      " SG_ A m0 : 8|16@1- (0.5,0) [-100|100] \"m\" Y\n"
      " SG_ B m1 : 8|12@0+ (1,10) [0|0] \"\" Y\n"
      " SG_ Always : 56|8@1+ (1,0) [0|0] \"\" Y\n",
      "mux.dbc");
  const DbcMessage& m = dbc.messages[0];
  EXPECT_TRUE(m.extended);
  EXPECT_EQ(m.id, 0x18FF00E5u);
  CanFrame frame;
  frame.length = 8;
  encode_raw(*m.signal("Selector"), 1, frame);
  encode_raw(*m.signal("B"), 0x123, frame);
  encode_raw(*m.signal("Always"), 7, frame);
  std::vector<DecodedSignal> decoded;
  ASSERT_TRUE(decode_message(m, frame, decoded));
  ASSERT_EQ(decoded.size(), 3u);
  EXPECT_EQ(decoded[1].signal->name, "B");
  EXPECT_DOUBLE_EQ(decoded[1].value, 0x123 + 10);
  encode_raw(*m.signal("Selector"), 0, frame);
  encode_raw(*m.signal("A"), -3, frame);
  ASSERT_TRUE(decode_message(m, frame, decoded));
  EXPECT_EQ(decoded[1].signal->name, "A");
  EXPECT_DOUBLE_EQ(decoded[1].value, -1.5);
  EXPECT_TRUE(decoded[1].in_range);
}

TEST(E2e, CheckValueAndTheIndependentVectors) {
  const std::uint8_t check[] = {'1', '2', '3', '4', '5', '6', '7', '8', '9'};
  EXPECT_EQ(crc8_sae_j1850(check, sizeof check), 0x4B);
  std::ifstream in(ARAS_TEST_GATEWAY_DIR "/e2e_vectors.txt");
  std::string line;
  int vectors = 0;
  while (std::getline(in, line)) {
    if (line.empty() || line[0] == '#') continue;
    std::istringstream fields(line);
    std::string name, id_text, payload, counter_text;
    fields >> name >> id_text >> payload >> counter_text;
    const DbcMessage* message = vehicle_dbc().message(name);
    ASSERT_NE(message, nullptr) << name;
    EXPECT_EQ(message->id, std::stoul(id_text, nullptr, 16));
    CanFrame frame;
    frame.id = message->id;
    frame.length = 8;
    for (int i = 0; i < 8; ++i) {
      frame.data[static_cast<std::size_t>(i)] =
          static_cast<std::uint8_t>(std::stoul(payload.substr(2 * i, 2), nullptr, 16));
    }
    EXPECT_EQ(e2e_crc(message->id, frame.data.data()), frame.data[7]) << line;
    const auto signals = e2e_signals(*message);
    ASSERT_TRUE(signals.has_value()) << name;
    std::int64_t counter = 0;
    ASSERT_TRUE(decode_raw(*signals->counter, frame, counter));
    EXPECT_EQ(counter, std::stoi(counter_text.substr(8))) << line;
    ++vectors;
  }
  EXPECT_EQ(vectors, 21);
  EXPECT_FALSE(e2e_signals(*vehicle_dbc().message("GNSS_Position")).has_value());
}

TEST(E2e, CounterAndCrcErrorsAreCaught) {
  const DbcMessage& message = *vehicle_dbc().message("IMU_Rates");
  const E2eSignals signals = *e2e_signals(message);
  E2eProtector sender;
  E2eChecker receiver;
  CanFrame frame;
  frame.id = message.id;
  frame.length = 8;
  for (int i = 0; i < 20; ++i) {
    sender.protect(message, signals, frame);
    EXPECT_EQ(receiver.check(message, signals, frame), E2eResult::kOk) << i;
  }
  EXPECT_EQ(receiver.check(message, signals, frame), E2eResult::kRepeatedCounter);
  sender.protect(message, signals, frame);
  sender.protect(message, signals, frame);
  EXPECT_EQ(receiver.check(message, signals, frame), E2eResult::kSkippedCounter);
  sender.protect(message, signals, frame);
  frame.data[2] ^= 0x01;
  EXPECT_EQ(receiver.check(message, signals, frame), E2eResult::kBadCrc);
  frame.length = 6;
  EXPECT_EQ(receiver.check(message, signals, frame), E2eResult::kTooShort);
}

// One corrupted or lost frame costs that frame only, not the good one after it (10 % corrupted
// IMU frames gave 77 Hz on the topic, not 90, when any jump was refused).
TEST(E2e, ACounterJumpUpToTheMaximumIsAcceptedAndTheLostFramesCounted) {
  const DbcMessage& message = *vehicle_dbc().message("IMU_Rates");
  const E2eSignals signals = *e2e_signals(message);
  E2eProtector sender;
  E2eChecker receiver(3);
  CanFrame frame;
  frame.id = message.id;
  frame.length = 8;
  int accepted = 0, lost = 0;
  for (int i = 0; i < 100; ++i) {
    sender.protect(message, signals, frame);
    CanFrame received = frame;
    if (i % 10 == 5) received.data[1] ^= 0x40;  // corrupted on the wire
    if (receiver.check(message, signals, received) == E2eResult::kOk) {
      ++accepted;
      lost += receiver.last_lost();
    }
  }
  EXPECT_EQ(accepted, 90);
  EXPECT_EQ(lost, 10) << "the corrupted frames, counted as lost by the next good one";
  for (int i = 0; i < 3; ++i) sender.protect(message, signals, frame);  // 2 frames never sent
  EXPECT_EQ(receiver.check(message, signals, frame), E2eResult::kOk) << "a delta of 3";
  EXPECT_EQ(receiver.last_lost(), 2);
  for (int i = 0; i < 4; ++i) sender.protect(message, signals, frame);  // a delta of 4: too many
  EXPECT_EQ(receiver.check(message, signals, frame), E2eResult::kSkippedCounter);
  sender.protect(message, signals, frame);
  EXPECT_EQ(receiver.check(message, signals, frame), E2eResult::kOk) << "in sequence again";
}

TEST(Candump, ParsesAndFormatsEveryFrameKind) {
  CanFrame frame;
  std::string error;
  ASSERT_TRUE(parse_candump_line("(1436509052.249713) can0 123#DEADBEEF", frame, error)) << error;
  EXPECT_DOUBLE_EQ(frame.timestamp, 1436509052.249713);
  EXPECT_EQ(frame.channel, "can0");
  EXPECT_EQ(frame.id, 0x123u);
  EXPECT_EQ(frame.length, 4);
  EXPECT_EQ(frame.data[3], 0xEF);
  EXPECT_EQ(format_candump_line(frame), "(1436509052.249713) can0 123#DEADBEEF");
  ASSERT_TRUE(parse_candump_line("(1.5) vcan1 18FF00E5#0102 T", frame, error)) << error;
  EXPECT_TRUE(frame.extended);
  EXPECT_EQ(frame.id, 0x18FF00E5u);
  EXPECT_EQ(format_candump_line(frame), "(1.500000) vcan1 18FF00E5#0102");
  ASSERT_TRUE(parse_candump_line("(2.0) can0 321#R4", frame, error)) << error;
  EXPECT_TRUE(frame.rtr);
  EXPECT_EQ(frame.length, 4);
  EXPECT_EQ(format_candump_line(frame), "(2.000000) can0 321#R4");
  ASSERT_TRUE(parse_candump_line("(3.0) can0 123##311223344556677889900AABB", frame, error))
      << error;
  EXPECT_TRUE(frame.fd && frame.brs && frame.esi);
  EXPECT_EQ(frame.length, 12);
  EXPECT_EQ(format_candump_line(frame), "(3.000000) can0 123##311223344556677889900AABB");
  for (const char* bad :
       {"", "can0 123#00", "(x) can0 123#00", "(1) can0 12#00", "(1) can0 800#00", "(1) can0 123#0",
        "(1) can0 123#GG", "(1) can0 123#000102030405060708", "(1) can0 123",
        // Not times, and a CAN FD length that does not exist (15 bytes).
        "(-1.0) can0 123#00", "(nan) can0 123#00", "(1e300) can0 123#00", "(inf) can0 123#00",
        "(1.0) can0 123##0112233445566778899AABBCCDDEEFF"}) {
    EXPECT_FALSE(parse_candump_line(bad, frame, error)) << bad;
    EXPECT_FALSE(error.empty()) << bad;
  }
}

// A replay at the recorded pace neither sleeps through a gap of years in the timestamps nor
// keeps its reader from stopping: each receive returns within its timeout.
TEST(Candump, AReplayCapsGapsAndReturnsWithinItsTimeout) {
  const std::string path = testing::TempDir() + "/gap.log";
  {
    std::ofstream log(path);
    log << "(1700000000.000000) can0 100#00\n(1800000000.000000) can0 101#00\n";
  }
  const auto bus = open_can_bus("candump:" + path, {});
  CanFrame frame;
  ASSERT_TRUE(bus->receive(frame, 100));
  EXPECT_EQ(frame.id, 0x100u);
  const auto start = std::chrono::steady_clock::now();
  int calls = 0;
  while (!bus->receive(frame, 100)) {
    ++calls;
    ASSERT_LT(std::chrono::steady_clock::now() - start, std::chrono::seconds(30))
        << "the gap was slept through";
  }
  EXPECT_EQ(frame.id, 0x101u);
  EXPECT_GE(calls, 5) << "the 1 s the gap is replayed as passes in 100 ms receives";
  EXPECT_FALSE(bus->receive(frame, 100));
  EXPECT_TRUE(bus->end_of_input());
}

TEST(Candump, DirectoriesAndEmptyLogsAreRefused) {
  const auto error_of = [](const std::string& url) {
    try {
      open_can_bus(url, {});
    } catch (const CanBusError& e) {
      return std::string(e.what());
    }
    return std::string();
  };
  EXPECT_EQ(error_of("candump:/tmp"), "candump:/tmp: is a directory, not a file (a candump log)");
  const std::string empty = testing::TempDir() + "/empty.log";
  std::ofstream{empty};
  EXPECT_EQ(error_of("candump:" + empty), "candump:" + empty + ": is empty (a candump log)");
}

}  // namespace
}  // namespace aras::gateway
