#include "core/common/result.h"

namespace skillscope {

std::string Error::to_string() const {
  std::string out = source.empty() ? std::string("<input>") : source;
  if (offset) out += ": at byte " + std::to_string(*offset);
  out += ": ";
  if (severity == Severity::kWarning) out += "warning: ";
  out += message;
  return out;
}

const char* error_code_name(ErrorCode code) {
  switch (code) {
    case ErrorCode::kFailed: return "failed";
    case ErrorCode::kInvalidArgument: return "invalid_argument";
    case ErrorCode::kNotFound: return "not_found";
    case ErrorCode::kDamaged: return "damaged";
    case ErrorCode::kOutOfRange: return "out_of_range";
    case ErrorCode::kInvalidConfig: return "invalid_config";
    case ErrorCode::kUnsupported: return "unsupported";
    case ErrorCode::kForeign: return "foreign";
    case ErrorCode::kIo: return "io";
    case ErrorCode::kBusy: return "busy";
  }
  return "failed";
}

}  // namespace skillscope
