// aras-gateway --decode: CAN frames decoded by the DBC, one JSON object per frame, without DDS
// (for bench work). Entered from node/main.cpp when --decode is given.
//   aras-gateway --decode --dbc FILE --can URL [--count N] [--timeout S] [--fast]
// Every frame gets a line: its signals when it decodes, E2E-checks and lies inside the DBC
// ranges, else "valid": false with the reason. Bad arguments: one line, exit 2.
#include "decode.hpp"

#include <chrono>
#include <cmath>
#include <csignal>
#include <cstdio>
#include <cstdlib>
#include <optional>
#include <string>

#include "aras/gateway/can_bus.hpp"
#include "aras/gateway/dbc.hpp"
#include "aras/gateway/e2e.hpp"
#include "aras/gateway/frame_check.hpp"
#include "aras/gateway/signal_codec.hpp"
#include "aras/runtime/json_writer.hpp"

namespace {

using namespace aras::gateway;

volatile std::sig_atomic_t g_stop = 0;
void on_signal(int) { g_stop = 1; }

struct UsageError : std::runtime_error {
  using std::runtime_error::runtime_error;
};

constexpr const char* kUsage =
    "usage: aras-gateway --decode --dbc FILE --can URL [--count N] [--timeout S] [--fast]\n"
    "       URL: socketcan:IFNAME | udp-multicast://GROUP:PORT | candump:FILE\n";

int run(int argc, char** argv) {
  bool decode = false, fast = false;
  std::string dbc_file, url;
  std::optional<long> count;
  std::optional<double> timeout;
  for (int i = 1; i < argc; ++i) {
    const std::string arg = argv[i];
    auto value = [&]() -> std::string {
      if (i + 1 >= argc) throw UsageError(arg + ": missing value");
      return argv[++i];
    };
    if (arg == "--decode") {
      decode = true;
    } else if (arg == "--fast") {
      fast = true;
    } else if (arg == "--dbc") {
      dbc_file = value();
    } else if (arg == "--can") {
      url = value();
    } else if (arg == "--count") {
      const std::string text = value();
      char* end = nullptr;
      count = std::strtol(text.c_str(), &end, 10);
      if (*end != '\0' || *count <= 0)
        throw UsageError("--count: '" + text + "' is not a positive integer");
    } else if (arg == "--timeout") {
      const std::string text = value();
      char* end = nullptr;
      timeout = std::strtod(text.c_str(), &end);
      if (*end != '\0' || !(*timeout > 0))
        throw UsageError("--timeout: '" + text + "' is not a positive number");
    } else {
      throw UsageError("unknown option " + arg);
    }
  }
  if (!decode) throw UsageError("--decode expected");
  if (dbc_file.empty() || url.empty()) throw UsageError("--decode needs --dbc FILE and --can URL");

  const Dbc dbc = load_dbc(dbc_file);
  CanBusOptions options;
  options.replay_realtime = !fast;
  const auto bus = open_can_bus(url, options);
  E2eChecker checker;
  std::vector<DecodedSignal> decoded;
  long printed = 0;
  const auto start = std::chrono::steady_clock::now();
  while (!g_stop && (!count || printed < *count)) {
    if (timeout && std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count() >
                       *timeout) {
      std::fprintf(stderr, "aras-gateway: %ld of %ld frames within %.1f s\n", printed,
                   count.value_or(0), *timeout);
      return 1;
    }
    CanFrame frame;
    if (!bus->receive(frame, 100)) {
      if (bus->end_of_input()) break;
      continue;
    }
    aras::runtime::JsonWriter out;
    out.begin_object();
    out.field("timestamp", frame.timestamp);
    out.field("channel", frame.channel);
    out.field("id", static_cast<std::uint64_t>(frame.id));
    out.field("extended", frame.extended);
    const FrameCheck check = check_frame(dbc, frame, checker, decoded);
    const DbcMessage* message = check.message;
    const std::string& error = check.error;
    if (message != nullptr) {
      out.field("message", message->name);
    } else {
      out.key("message");
      out.null();
    }
    out.field("valid", error.empty());
    if (!error.empty()) out.field("error", error);
    if (message != nullptr && error.empty()) {
      out.key("signals");
      out.begin_object();
      for (const DecodedSignal& d : decoded) out.field(d.signal->name, d.value);
      out.end_object();
    }
    out.end_object();
    std::printf("%s\n", out.str().c_str());
    std::fflush(stdout);
    ++printed;
  }
  if (bus->malformed() > 0) {
    std::fprintf(stderr, "aras-gateway: %llu malformed input(s) skipped; last: %s\n",
                 static_cast<unsigned long long>(bus->malformed()), bus->last_error().c_str());
  }
  return 0;
}

}  // namespace

int decode_main(int argc, char** argv) {
  std::signal(SIGINT, on_signal);
  std::signal(SIGTERM, on_signal);
  try {
    return run(argc, argv);
  } catch (const UsageError& e) {
    std::fprintf(stderr, "aras-gateway: %s\n%s", e.what(), kUsage);
    return 2;
  } catch (const DbcError& e) {
    std::fprintf(stderr, "aras-gateway: %s\n", e.what());
    return 2;
  } catch (const CanBusError& e) {
    std::fprintf(stderr, "aras-gateway: %s\n", e.what());
    return 2;
  }
}
