#include "aras/runtime/cli.hpp"

#include <cctype>
#include <cerrno>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <iostream>
#include <new>
#include <sstream>
#include <system_error>
#include <vector>

#include "aras/runtime/log.hpp"
#include "aras/runtime/numbers.hpp"
#include "aras/runtime/paths.hpp"

namespace aras::runtime {
namespace {

// %g-style: "1e-06", "10", "1e+12", not std::to_string's "1000000000000.000000".
std::string format_number(double value) {
  std::ostringstream out;
  out << value;
  return out.str();
}

std::string format_range(const std::string& min, const std::string& max) {
  return "[" + min + ", " + max + "]";
}

// Finite numbers that `accept` takes; any other text is refused with "'TEXT' is not a number",
// and a number `accept` refuses with "TEXT <complaint>".
CLI::Validator number_validator(std::function<bool(double)> accept, const std::string& complaint,
                                const std::string& description) {
  return CLI::Validator(
      [accept = std::move(accept), complaint](const std::string& text) -> std::string {
        bool infinite = false;
        const std::optional<double> value = parse_finite_number(text, &infinite);
        if (!value)
          return "'" + text + (infinite ? "' is not a finite number" : "' is not a number");
        return accept(*value) ? "" : text + " " + complaint;
      },
      description);
}

// Every subcommand, parsed or not (get_subcommands() alone gives the parsed ones).
std::vector<const CLI::App*> all_commands(const CLI::App& app) {
  return app.get_subcommands([](const CLI::App*) { return true; });
}

// The app (this one or a selected subcommand, depth first) holding the first unparsed word.
const CLI::App* app_with_extras(const CLI::App& app) {
  if (!app.remaining().empty()) return &app;
  for (const CLI::App* sub : app.get_subcommands()) {
    if (const CLI::App* found = app_with_extras(*sub)) return found;
  }
  return nullptr;
}

std::string command_list(const CLI::App& app) {
  const auto commands = all_commands(app);
  std::string list;
  for (std::size_t i = 0; i < commands.size(); ++i) {
    if (i > 0) list += i + 1 == commands.size() ? " or " : ", ";
    list += commands[i]->get_name();
  }
  return list;
}

// An unknown word is the likeliest cause of whatever else went wrong, so it is reported first.
std::string describe_extra(const CLI::App& app) {
  const std::string word = app.remaining().front();
  if (!word.empty() && word[0] == '-') return "unknown option " + word.substr(0, word.find('='));
  if (!all_commands(app).empty() && app.get_subcommands().empty())
    return "unknown command '" + word + "' (" + command_list(app) + ")";
  return "unexpected argument '" + word + "'";
}

// CLI11's wording for the errors a user meets most, in the project's: "--step: missing value"
// rather than "--step: 1 required FLOAT missing". Anything else keeps CLI11's one-line message.
std::string describe(const CLI::ParseError& error) {
  const std::string message = error.what();
  if (dynamic_cast<const CLI::ArgumentMismatch*>(&error) != nullptr && message.size() > 8 &&
      message.compare(message.size() - 8, 8, " missing") == 0) {
    return message.substr(0, message.find(": ")) + ": missing value";
  }
  return message;
}

// The synopsis given to make_cli() is the program's usage; CLI11's generic "Usage: PROGRAM
// [OPTIONS]" line is kept for subcommands only, whose descriptions are one line.
class SynopsisFormatter : public CLI::Formatter {
 public:
  std::string make_usage(const CLI::App* app, std::string name) const override {
    return app->get_parent() == nullptr ? "" : CLI::Formatter::make_usage(app, std::move(name));
  }
};

}  // namespace

std::unique_ptr<CLI::App> make_cli(const std::string& program, const std::string& synopsis) {
  auto app = std::make_unique<CLI::App>(synopsis, program);
  app->formatter(std::make_shared<SynopsisFormatter>());
  app->set_help_flag("-h,--help", "print this help and exit");
  // As the hand-written parsers did: a flag given twice takes its last value.
  app->option_defaults()->multi_option_policy(CLI::MultiOptionPolicy::TakeLast);
  // A second command word is an unexpected argument, not a second command.
  app->require_subcommand(0, 1);
  // The program's own options may follow its command word (subcommands inherit this).
  app->fallthrough();
  return app;
}

void parse_cli(CLI::App& app, int argc, const char* const* argv) {
  try {
    app.parse(argc, argv);
  } catch (const CLI::CallForHelp&) {
    throw;
  } catch (const CLI::ParseError& error) {
    if (const CLI::App* extra = app_with_extras(app)) throw UserError(describe_extra(*extra));
    throw UserError(describe(error));
  }
  if (const CLI::App* extra = app_with_extras(app)) throw UserError(describe_extra(*extra));
  if (!all_commands(app).empty() && app.get_subcommands().empty()) {
    throw UserError("missing command (" + command_list(app) + ")");
  }
}

int run_cli(CLI::App& app, int argc, const char* const* argv, const std::function<int()>& body) {
  const std::string program = app.get_name();
  set_log_program(program);
  try {
    parse_cli(app, argc, argv);
    return body();
  } catch (const CLI::CallForHelp&) {
    std::cout << app.help() << std::flush;
    return 0;
  } catch (const UserError& e) {
    std::fprintf(stderr, "%s: %s\n", program.c_str(), e.what());
    return 2;
  } catch (const std::bad_alloc&) {
    std::fprintf(stderr, "%s: out of memory\n", program.c_str());
    return 1;
  } catch (const std::system_error& e) {
    // Thread creation refused: what a small address-space or process limit looks like.
    std::fprintf(stderr, "%s: %s (out of memory or a process limit)\n", program.c_str(), e.what());
    return 1;
  } catch (const std::exception& e) {
    std::fprintf(stderr, "%s: %s\n", program.c_str(), e.what());
    return 1;
  }
}

CLI::Option* add_config_option(CLI::App& app, std::string& file, const std::string& default_file) {
  file = config_dir() + "/" + default_file;
  return app.add_option("--config", file, "configuration file")
      ->type_name("FILE")
      ->default_str(file);
}

CLI::Validator number_in(double min, double max) {
  const std::string range = format_range(format_number(min), format_number(max));
  return number_validator([min, max](double value) { return value >= min && value <= max; },
                          "is out of range " + range, "in " + range);
}

CLI::Validator positive() {
  return number_validator([](double value) { return value > 0.0; }, "is not positive", "positive");
}

CLI::Validator any_number() {
  return number_validator([](double) { return true; }, "", "");
}

CLI::Validator integer_in(std::int64_t min, std::int64_t max) {
  const std::string range = format_range(std::to_string(min), std::to_string(max));
  return CLI::Validator(
      [min, max, range](const std::string& text) -> std::string {
        // Decimal only: CLI11 converts integers with base 0, which would read "010" as 8.
        bool overflow = false;
        const std::optional<std::int64_t> value = parse_decimal_integer(text, &overflow);
        if (!value && !overflow) return "'" + text + "' is not an integer";
        if (overflow || *value < min || *value > max) return text + " is out of range " + range;
        return "";
      },
      "in " + range);
}

}  // namespace aras::runtime
