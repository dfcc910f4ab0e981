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

}  // namespace skillscope
