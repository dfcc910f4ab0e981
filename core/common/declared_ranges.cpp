#include "core/common/declared_ranges.h"

#include <google/protobuf/descriptor.h>
#include <google/protobuf/message.h>

#include <cmath>
#include <optional>

#include "core/common/range_check.h"
#include "skillscope_range.pb.h"

namespace skillscope {
namespace {

namespace pb = google::protobuf;

std::optional<double> numeric_value(const pb::Message& m, const pb::FieldDescriptor* f) {
  const pb::Reflection* r = m.GetReflection();
  switch (f->cpp_type()) {
    case pb::FieldDescriptor::CPPTYPE_DOUBLE: return r->GetDouble(m, f);
    case pb::FieldDescriptor::CPPTYPE_FLOAT: return r->GetFloat(m, f);
    case pb::FieldDescriptor::CPPTYPE_INT32: return r->GetInt32(m, f);
    case pb::FieldDescriptor::CPPTYPE_INT64: return static_cast<double>(r->GetInt64(m, f));
    case pb::FieldDescriptor::CPPTYPE_UINT32: return r->GetUInt32(m, f);
    case pb::FieldDescriptor::CPPTYPE_UINT64: return static_cast<double>(r->GetUInt64(m, f));
    default: return std::nullopt;
  }
}

std::optional<std::string> first_violation(const pb::Message& m, const std::string& prefix) {
  const pb::Descriptor* d = m.GetDescriptor();
  const pb::Reflection* r = m.GetReflection();
  for (int i = 0; i < d->field_count(); ++i) {
    const pb::FieldDescriptor* f = d->field(i);
    const std::string path = prefix + f->name();
    if (f->cpp_type() == pb::FieldDescriptor::CPPTYPE_MESSAGE) {
      if (f->is_repeated()) {
        for (int k = 0; k < r->FieldSize(m, f); ++k) {
          const std::string item = path + "[" + std::to_string(k) + "].";
          if (auto e = first_violation(r->GetRepeatedMessage(m, f, k), item)) return e;
        }
      } else if (auto e = first_violation(r->GetMessage(m, f), path + ".")) {
        return e;
      }
      continue;
    }
    if (f->is_repeated() || !f->options().HasExtension(config::range)) continue;
    // A field without a default means "unset: fall back elsewhere"; only a set one is checked.
    if (!f->has_default_value() && !r->HasField(m, f)) continue;
    const config::Range& range = f->options().GetExtension(config::range);
    const std::optional<double> value = numeric_value(m, f);
    if (!value) continue;
    const RangeCheck check{path, *value, range.has_min() ? range.min() : -HUGE_VAL,
                           range.has_max() ? range.max() : HUGE_VAL, range.min_open()};
    if (auto message = range_error(check)) return message;
  }
  return std::nullopt;
}

}  // namespace

Status check_declared_ranges(const pb::Message& message, const std::string& prefix,
                             const std::string& source) {
  if (auto e = first_violation(message, prefix)) return Error{source, std::nullopt, *e};
  return Status::Ok();
}

}  // namespace skillscope
