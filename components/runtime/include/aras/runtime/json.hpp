// JSON for every ARAS tool's output (nlohmann-json): members in the order they are set, as the
// READMEs document them, and one way to write it.
#pragma once

#include <nlohmann/json.hpp>
#include <string>

namespace aras::runtime {

using Json = nlohmann::ordered_json;

// One line (indent < 0) or indented by `indent` spaces. Non-finite numbers, which JSON cannot
// carry, are written as null; bytes that are not UTF-8 (a foreign writer's string) as U+FFFD,
// never an exception.
std::string dump_json(const Json& value, int indent = -1);

}  // namespace aras::runtime
