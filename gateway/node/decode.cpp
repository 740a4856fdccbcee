// aras-gateway --decode: CAN frames decoded by the DBC, one JSON object per frame, without DDS
// (for bench work). Entered from node/main.cpp when --decode is given.
//   aras-gateway --decode --dbc FILE --can URL [--count N] [--timeout S] [--fast]
// Every frame gets a line: its signals when it decodes, E2E-checks and lies inside the DBC
// ranges, else "valid": false with the reason. Bad arguments, DBC or URL: one line, exit 2.
#include "decode.hpp"

#include <chrono>
#include <cmath>
#include <csignal>
#include <cstdio>
#include <optional>
#include <string>

#include "aras/gateway/can_bus.hpp"
#include "aras/gateway/dbc.hpp"
#include "aras/gateway/e2e.hpp"
#include "aras/gateway/frame_check.hpp"
#include "aras/gateway/signal_codec.hpp"
#include "aras/runtime/cli.hpp"
#include "aras/runtime/json.hpp"

namespace {

using namespace aras::gateway;

volatile std::sig_atomic_t g_stop = 0;
void on_signal(int) { g_stop = 1; }

}  // namespace

int decode_main(const DecodeArguments& args) {
  std::signal(SIGINT, on_signal);
  std::signal(SIGTERM, on_signal);
  if (args.dbc_file.empty() || args.can_url.empty()) {
    throw aras::runtime::UserError("--decode needs --dbc FILE and --can URL");
  }
  const Dbc dbc = load_dbc(args.dbc_file);
  CanBusOptions options;
  options.replay_realtime = !args.fast;
  const auto bus = open_can_bus(args.can_url, options);
  E2eChecker checker;
  std::vector<DecodedSignal> decoded;
  std::int64_t printed = 0;
  const auto start = std::chrono::steady_clock::now();
  while (!g_stop && (!args.count || printed < *args.count)) {
    if (args.timeout &&
        std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count() >
            *args.timeout) {
      std::fprintf(stderr, "aras-gateway: %lld of %lld frames within %.1f s\n",
                   static_cast<long long>(printed), static_cast<long long>(args.count.value_or(0)),
                   *args.timeout);
      return 1;
    }
    CanFrame frame;
    if (!bus->receive(frame, 100)) {
      if (bus->end_of_input()) break;
      continue;
    }
    aras::runtime::Json out = {{"timestamp", frame.timestamp},
                               {"channel", frame.channel},
                               {"id", frame.id},
                               {"extended", frame.extended}};
    const FrameCheck check = check_frame(dbc, frame, checker, decoded);
    const DbcMessage* message = check.message;
    const std::string& error = check.error;
    out["message"] =
        message != nullptr ? aras::runtime::Json(message->name) : aras::runtime::Json(nullptr);
    out["valid"] = error.empty();
    if (!error.empty()) out["error"] = error;
    if (message != nullptr && error.empty()) {
      aras::runtime::Json& signals = out["signals"] = aras::runtime::Json::object();
      for (const DecodedSignal& d : decoded) signals[d.signal->name] = d.value;
    }
    std::printf("%s\n", aras::runtime::dump_json(out).c_str());
    std::fflush(stdout);
    ++printed;
  }
  if (bus->malformed() > 0) {
    std::fprintf(stderr, "aras-gateway: %llu malformed input(s) skipped; last: %s\n",
                 static_cast<unsigned long long>(bus->malformed()),
                 bus->last_receive_error().c_str());
  }
  if (bus->overflowed() > 0) {
    std::fprintf(stderr, "aras-gateway: %llu frame(s) lost: the receive queue was full\n",
                 static_cast<unsigned long long>(bus->overflowed()));
  }
  return 0;
}

void add_decode_options(CLI::App& app, CLI::Option* decode, DecodeArguments& args) {
  app.add_option("--count", args.count, "exit 0 after N frames")
      ->type_name("N")
      ->check(aras::runtime::integer_in(1, 1'000'000'000'000))
      ->needs(decode);
  app.add_option("--timeout", args.timeout, "exit 1 unless N frames arrive within S [s]")
      ->type_name("S")
      ->check(aras::runtime::positive())
      ->needs(decode);
  app.add_flag("--fast", args.fast, "replay a candump log flat out")->needs(decode);
}
