// Checks the ranges a configuration message declares beside its fields in the proto
// ((range) = {min: .. max: .. min_open: ..}, proto/skillscope_range.proto), so that each
// bound is written once. Fields are checked in declaration order, depth first, and named
// by their text-format path ("skills.sda.delta"); an unset field is checked at its default,
// and one without a declared default (unset: fall back elsewhere) only when set.
// The message format is range_check.h's. Bounds that depend on another field stay in code.
#pragma once

#include <string>

#include "core/common/result.h"

namespace google::protobuf {
class Message;
}

namespace skillscope {

// The first declared range that `message` violates, as an error of `source` (the file);
// `prefix` is the message's path with its trailing dot ("skills.").
Status check_declared_ranges(const google::protobuf::Message& message, const std::string& prefix,
                             const std::string& source);

}  // namespace skillscope
