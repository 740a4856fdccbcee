#pragma once

#include <CLI/CLI.hpp>
#include <cstdint>
#include <optional>
#include <string>

// aras-gateway --decode: decoded frames as JSON lines, no DDS. --dbc and --can also serve the
// node, which falls back on its configuration for them.
struct DecodeArguments {
  std::string dbc_file;
  std::string can_url;
  std::optional<std::int64_t> count;  // frames to print before exiting 0 [-]
  std::optional<double> timeout;      // exit 1 if fewer than `count` frames arrive within it [s]
  bool fast = false;                  // candump replay flat out, not at the recorded pace
};

// Adds --count, --timeout and --fast, each valid with `decode` (the --decode flag) only.
void add_decode_options(CLI::App& app, CLI::Option* decode, DecodeArguments& args);

int decode_main(const DecodeArguments& args);
