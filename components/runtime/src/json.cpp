#include "aras/runtime/json.hpp"

namespace aras::runtime {

std::string dump_json(const Json& value, int indent) {
  return value.dump(indent, ' ', false, Json::error_handler_t::replace);
}

}  // namespace aras::runtime
