#include "core/log/log_cut.h"

#include <cmath>
#include <vector>

#include "core/common/time.h"
#include "core/log/log_format.h"
#include "core/log/log_reader.h"
#include "core/log/log_writer.h"
#include "core/log/message_decoder.h"
#include "ssl_vision_legacy_wrapper.pb.h"
#include "ssl_vision_wrapper.pb.h"

namespace skillscope::log {
namespace {

struct Saved {
  std::int32_t type = 0;
  std::vector<std::uint8_t> payload;
};

bool carries_geometry(const RecordView& r, MessageDecoder& dec) {
  if (r.type != static_cast<std::int32_t>(MessageType::kVision2014) &&
      r.type != static_cast<std::int32_t>(MessageType::kVision2010)) {
    return false;
  }
  auto m = dec.decode(r, "");
  if (!m) return false;
  if (auto* v = std::get_if<const SSL_WrapperPacket*>(&m.value())) return (*v)->has_geometry();
  if (auto* v = std::get_if<const RoboCup2014Legacy::Wrapper::SSL_WrapperPacket*>(&m.value()))
    return (*v)->has_geometry();
  return false;
}

}  // namespace

Result<CutReport> cut_log(const std::string& in, const std::string& out, const CutOptions& opt) {
  if (!std::isfinite(opt.from_s) || (opt.to_s && !std::isfinite(*opt.to_s))) {
    return Error::of(ErrorCode::kInvalidArgument, "window", std::nullopt,
                     "the window's bounds must be finite numbers");
  }
  if (opt.to_s && *opt.to_s < opt.from_s) {
    return Error::of(ErrorCode::kInvalidArgument, "window", std::nullopt,
                     "the window ends before it starts");
  }
  auto reader = LogReader::open(in);
  if (!reader) return reader.error();
  auto writer = LogWriter::create(out, opt.compression.value_or(reader->header().compression));
  if (!writer) return writer.error();

  CutReport report;
  MessageDecoder dec;
  std::optional<Timestamp> first;
  std::optional<Saved> geometry, referee;
  bool in_window = false;
  while (auto rec = reader->next()) {
    if (rec->type == static_cast<std::int32_t>(MessageType::kIndex2021)) continue;
    if (!first) first = rec->timestamp;
    const double t = (rec->timestamp - *first).to_seconds();
    if (t < opt.from_s) {
      if (!opt.carry_context) continue;
      if (rec->type == static_cast<std::int32_t>(MessageType::kRefbox2013)) {
        referee = Saved{rec->type, {rec->payload.begin(), rec->payload.end()}};
      } else if (carries_geometry(*rec, dec)) {
        geometry = Saved{rec->type, {rec->payload.begin(), rec->payload.end()}};
      }
      continue;
    }
    if (opt.to_s && t > *opt.to_s) continue;  // receive times may step back: keep scanning
    if (!in_window) {
      in_window = true;
      for (const auto* ctx : {&geometry, &referee}) {
        if (!*ctx) continue;
        if (auto s = writer->write(rec->timestamp, (*ctx)->type, (*ctx)->payload); !s)
          return s.error();
        ++report.context_records;
      }
    }
    if (auto s = writer->write(*rec); !s) return s.error();
    ++report.records_written;
  }
  report.input_problem = reader->problem();
  if (auto s = writer->close(); !s) return s.error();
  return report;
}

}  // namespace skillscope::log
