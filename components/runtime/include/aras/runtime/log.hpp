// One leveled log format for every ARAS process, on stderr, one line per event:
//   aras-cw: warning: lockstep step 120 waits for aras/road/ahead #12 from road
// Under systemd (JOURNAL_STREAM set: stderr goes to the journal) each line starts with the
// kernel-style priority prefix ("<4>"), so journald files it at its level and `journalctl -p`
// filters it. ARAS_LOG_LEVEL (error, warning, info, debug; default info) sets what is written.
// Fast DDS's own log goes through the same format (create_participant installs it).
#pragma once

#include <string>

namespace aras::runtime {

enum class LogLevel { kError, kWarning, kInfo, kDebug };

// The name every line starts with (the program's, e.g. "aras-cw"); set once in main().
void set_log_program(const std::string& program);
// False when ARAS_LOG_LEVEL filters `level` out.
bool log_enabled(LogLevel level);
// One line; newlines in `message` are written as spaces so that an entry stays one line.
void log(LogLevel level, const std::string& message);

}  // namespace aras::runtime
