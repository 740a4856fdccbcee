// Command lines of every ARAS program (CLI11), with one error style: a mistake the user can fix
// is one line on stderr, "PROGRAM: what and where", and exit code 2, never a usage dump; --help
// prints the usage to stdout and exits 0; any other failure is one line and exit code 1. Every
// such mistake, on the command line or in a file, is a UserError (user_error.hpp).
//
// A tool's main():
//   int main(int argc, char** argv) {
//     auto app = aras::runtime::make_cli("aras-road", "usage: aras-road info --xodr FILE");
//     double step = 1.0;  // [m]
//     app->add_option("--step", step, "sampling step [m]")->check(aras::runtime::positive());
//     return aras::runtime::run_cli(*app, argc, argv, [&] { return run(step); });
//   }
// A node's main() uses run_node() (run_node.hpp), which adds --config FILE to this.
#pragma once

#include <CLI/CLI.hpp>
#include <cstdint>
#include <functional>
#include <memory>
#include <string>

#include "aras/runtime/user_error.hpp"

namespace aras::runtime {

// An application named `program` whose --help (and -h) prints `synopsis` (the tool's usage lines,
// as in the README) followed by CLI11's list of options. A program with subcommands takes exactly
// one of them, and its own options may come before or after it. A flag given twice keeps its last
// value.
std::unique_ptr<CLI::App> make_cli(const std::string& program, const std::string& synopsis);

// Parses the command line into the options' variables. A bad command line throws UserError with
// one line naming the flag or word: "unknown option --bogus", "--step: missing value",
// "unexpected argument 'foo'", "unknown command 'frob'", "missing command (list, echo or hz)",
// validator messages. --help throws CLI::CallForHelp (run_cli() prints the usage).
void parse_cli(CLI::App& app, int argc, const char* const* argv);

// The main() of every program: parses, runs `body` and returns its exit code, or catches what it
// throws: --help: usage on stdout, 0; UserError: "PROGRAM: message" on stderr, 2; any other
// std::exception: "PROGRAM: message", 1.
int run_cli(CLI::App& app, int argc, const char* const* argv, const std::function<int()>& body);

// Adds `--config FILE` and sets `file` to config_dir()/default_file unless the flag is given.
CLI::Option* add_config_option(CLI::App& app, std::string& file, const std::string& default_file);

// Validators for ->check(). Each accepts the whole argument or says why not in the flag's
// words: "'1e-6x' is not a number", "20 is out of range [1e-06, 10]"; the help shows the range.
CLI::Validator number_in(double min, double max);  // a finite number in [min, max]
CLI::Validator positive();                         // a finite number > 0
CLI::Validator any_number();                       // a finite number
// An integer in [min, max], written in decimal (no octal or hex surprises).
CLI::Validator integer_in(std::int64_t min, std::int64_t max);

}  // namespace aras::runtime
