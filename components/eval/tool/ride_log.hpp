// A recording (aras-record's MCAP) into the evaluation's core types: the one place of aras-eval
// that knows the IDL types. Payloads are decoded with the generated types (CDR).
#pragma once

#include <string>

#include "aras/eval/ride.hpp"
#include "aras/mcap/io.hpp"

namespace aras::eval {

// Reads `in`, named `file` in what it reports. A file that is not MCAP at all throws
// runtime::UserError; one cut short (a killed recorder) gives what it holds, with read_error
// saying where it stopped. A payload that does not decode as its topic's type is counted in
// Ride::topics and skipped.
Ride read_ride(mcap::Readable& in, const std::string& file);

}  // namespace aras::eval
