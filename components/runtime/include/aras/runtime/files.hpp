// Files a user names (a configuration, a DBC, a map, a CAN log): one way to open them, so that a
// directory, a device or a missing file is refused with the same words everywhere instead of
// reading as an empty file.
#pragma once

#include <string>

namespace aras::runtime {

// The whole content of the regular file at `path`; false with `error` ("is a directory, not a
// file", "cannot open: No such file or directory", "is empty") otherwise. An empty file is
// refused unless `empty_ok`.
bool read_user_file(const std::string& path, std::string& text, std::string& error,
                    bool empty_ok = false);

// "" when `path` names a regular file that can be opened for reading, else why not, in the
// words of read_user_file().
std::string why_unreadable(const std::string& path);

// `path` as a configuration file names it: absolute, or relative to the directory of `file`
// (the file that names it). An empty path stays empty.
std::string beside(const std::string& file, const std::string& path);

}  // namespace aras::runtime
