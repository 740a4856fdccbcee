#include "aras/runtime/files.hpp"

#include <sys/stat.h>

#include <cerrno>
#include <cstring>
#include <fstream>
#include <sstream>

namespace aras::runtime {

std::string beside(const std::string& file, const std::string& path) {
  if (path.empty() || path[0] == '/') return path;
  return file.substr(0, file.find_last_of('/') + 1) + path;
}

std::string why_unreadable(const std::string& path) {
  struct stat info {};
  if (stat(path.c_str(), &info) != 0) return std::string("cannot open: ") + std::strerror(errno);
  if (S_ISDIR(info.st_mode)) return "is a directory, not a file";
  if (!S_ISREG(info.st_mode)) return "is not a regular file";
  std::ifstream in(path, std::ios::binary);
  if (!in) return std::string("cannot open: ") + std::strerror(errno);
  return "";
}

bool read_user_file(const std::string& path, std::string& text, std::string& error, bool empty_ok) {
  error = why_unreadable(path);
  if (!error.empty()) return false;
  std::ifstream in(path, std::ios::binary);
  std::stringstream content;
  content << in.rdbuf();
  if (in.bad()) {
    error = std::string("cannot read: ") + std::strerror(errno);
    return false;
  }
  text = content.str();
  if (text.empty() && !empty_ok) {
    error = "is empty";
    return false;
  }
  return true;
}

}  // namespace aras::runtime
