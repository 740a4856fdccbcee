#include "aras/runtime/log.hpp"

#include <cstdio>
#include <cstdlib>
#include <mutex>

namespace aras::runtime {

namespace {

struct LogState {
  std::mutex mutex;
  std::string program = "aras";
  LogLevel threshold = LogLevel::kInfo;
  bool journal = false;
};

LogState& state() {
  static LogState* shared = [] {
    auto* created = new LogState();  // never destroyed: logging must work during exit
    created->journal = std::getenv("JOURNAL_STREAM") != nullptr;
    if (const char* level = std::getenv("ARAS_LOG_LEVEL"); level != nullptr) {
      const std::string text = level;
      if (text == "error") created->threshold = LogLevel::kError;
      if (text == "warning") created->threshold = LogLevel::kWarning;
      if (text == "debug") created->threshold = LogLevel::kDebug;
    }
    return created;
  }();
  return *shared;
}

const char* name(LogLevel level) {
  switch (level) {
    case LogLevel::kError:
      return "error";
    case LogLevel::kWarning:
      return "warning";
    case LogLevel::kInfo:
      return "info";
    case LogLevel::kDebug:
      return "debug";
  }
  return "info";
}

// syslog priorities, as sd-daemon's SD_ERR ... SD_DEBUG.
int priority(LogLevel level) {
  switch (level) {
    case LogLevel::kError:
      return 3;
    case LogLevel::kWarning:
      return 4;
    case LogLevel::kInfo:
      return 6;
    case LogLevel::kDebug:
      return 7;
  }
  return 6;
}

}  // namespace

void set_log_program(const std::string& program) {
  LogState& s = state();
  std::lock_guard<std::mutex> lock(s.mutex);
  s.program = program;
}

bool log_enabled(LogLevel level) {
  return static_cast<int>(level) <= static_cast<int>(state().threshold);
}

void log(LogLevel level, const std::string& message) {
  if (!log_enabled(level)) return;
  std::string line = message;
  for (char& c : line) {
    if (c == '\n' || c == '\r') c = ' ';
  }
  LogState& s = state();
  std::lock_guard<std::mutex> lock(s.mutex);
  if (s.journal) {
    std::fprintf(stderr, "<%d>%s: %s: %s\n", priority(level), s.program.c_str(), name(level),
                 line.c_str());
  } else {
    std::fprintf(stderr, "%s: %s: %s\n", s.program.c_str(), name(level), line.c_str());
  }
  std::fflush(stderr);
}

}  // namespace aras::runtime
