// The node side of every warning function and of the HMI: the core's levels and warnings to and
// from aras/warning's IDL types, in one place, so that the enums' orders never have to agree.
#pragma once

#include "aras/msg/warning.h"
#include "aras/warning/function_warning.hpp"

namespace aras::warning {

msg::WarningLevel to_idl(WarningLevel level);
// An out-of-range IDL value (a newer writer's) reads as UNAVAILABLE: it cannot be judged.
WarningLevel from_idl(msg::WarningLevel level);

// The key of `function`'s instance of aras/warning, the one its writer owns (Node::advertise).
msg::Warning instance_key(msg::ArasFunction function);

// `warning` as `function`'s aras/warning sample (the header is the publisher's).
void to_idl(const FunctionWarning& warning, msg::ArasFunction function, msg::Warning& out);

}  // namespace aras::warning
