// The one base of every error the user causes and can fix. Apart from cli.hpp so that component
// headers (config.hpp, map.hpp, dbc.hpp) can derive from it without pulling in CLI11.
#pragma once

#include <stdexcept>

namespace aras::runtime {

// A bad flag, a bad config value, a bad input file. Its message is one line naming what is wrong
// and where ("--step: 'x' is not a number", "road.yaml: rate: 0 is out of range [1, 100]");
// run_cli() prints it after the program's name and exits 2. Components derive their own
// (ConfigError, MapError, DbcError, CanBusError) where callers tell them apart.
class UserError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

}  // namespace aras::runtime
