#include "analyzers/live/live_session.h"

#include "analyzers/live/record_writer.h"

#include "core/log/log_format.h"
#include "core/log/segment_detector.h"
#include "core/skills/alignment.h"
#include "core/skills/ball_carrier.h"
#include "core/skills/target.h"
#include "core/world/world_builder.h"

namespace skillscope::live {
namespace {

bool is_half_time(world::Stage s) {
  return s == world::Stage::kNormalHalfTime || s == world::Stage::kExtraHalfTime;
}

}  // namespace

struct LiveSession::State {
  explicit State(LiveOptions o)
      : options(std::move(o)),
        builder(options.analysis.world, options.record_path.empty() ? "live" : options.record_path),
        analyzer(options.analysis) {
    if (options.analysis.skills) carriers.emplace(*options.analysis.skills);
    status.teams[0].color = "yellow";
    status.teams[1].color = "blue";
  }

  void on_frame(const world::WorldFrame& f);
  void decide_for_carriers(const world::WorldFrame& f);

  LiveOptions options;
  std::unique_ptr<RecordWriter> writer;  // its own thread: compression off the decision path
  // Offsets and segments as a reader of the recorded log will find them.
  std::uint64_t offset = log::kFileHeaderSize;
  log::SegmentDetector segments;
  std::uint32_t segment = 0;
  world::WorldBuilder builder;
  analyzers::FrameAnalyzer analyzer;
  std::optional<skills::CarrierTracker> carriers;
  world::WorldFrame frame;  // reused
  LiveStatus status;
  std::optional<Timestamp> first, last, last_flush;
  bool unflushed = false;  // records written since the last flush
  std::optional<world::Stage> stage;
  bool half_time = false;
  bool finished = false;
};

void LiveSession::State::on_frame(const world::WorldFrame& f) {
  analyzer.on_frame(f);
  if (options.analysis.on_frame) options.analysis.on_frame(f);
  ++status.frames;
  if (f.referee.known) {
    if (is_half_time(f.referee.stage) && !(stage && is_half_time(*stage))) half_time = true;
    stage = f.referee.stage;
    status.stage = world::stage_name(f.referee.stage);
    status.teams[0].name = f.referee.yellow.name;
    status.teams[1].name = f.referee.blue.name;
  }
  decide_for_carriers(f);
}

// The SDA for each team's carrier on this frame (planner target), as the per-frame
// decisions of `analyze --frames` and `decisions` make it.
void LiveSession::State::decide_for_carriers(const world::WorldFrame& f) {
  if (!carriers) return;
  const auto& cfg = *options.analysis.skills;
  const auto found = carriers->update(f);
  for (std::size_t i = 0; i < 2; ++i) {
    auto& t = status.teams[i];
    const auto& c = found[i];
    t.carrier.reset();
    t.choice.reset();
    t.threat = false;
    t.d_t.reset();
    if (!c || !f.ball) continue;
    t.carrier = c->robot->id;
    t.holds = c->claim == skills::CarrierClaim::kHolds;
    std::optional<skills::Decision> d;
    if (auto target = skills::PlannerTargets().target(f, *c->robot, cfg))
      d = skills::decide(f, *c->robot, *target, cfg);
    const auto threat = d ? d->threat : skills::possession_threat(f, *c->robot, f.ball->pos, cfg);
    t.threat = threat.threat;
    t.d_t = threat.d_t;
    if (d) t.choice = d->skill;
  }
}

LiveSession::LiveSession(std::unique_ptr<State> s) : s_(std::move(s)) {}
LiveSession::LiveSession(LiveSession&&) noexcept = default;
LiveSession& LiveSession::operator=(LiveSession&&) noexcept = default;
LiveSession::~LiveSession() = default;

Result<LiveSession> LiveSession::start(LiveOptions options) {
  auto s = std::make_unique<State>(std::move(options));
  if (!s->options.record_path.empty()) {
    auto w = RecordWriter::create(s->options.record_path);
    if (!w) return w.error();
    s->writer = std::move(w).value();
  }
  return LiveSession(std::move(s));
}

Status LiveSession::add(Stream stream, Timestamp received, std::span<const std::uint8_t> payload) {
  auto& s = *s_;
  if (s.finished) return Error{s.options.record_path, s.offset, "packet after the run ended"};
  log::RecordView rec;
  rec.timestamp = received;
  rec.type = record_type(stream);
  rec.payload = payload;
  rec.offset = s.offset;
  if (s.segments.observe(received, rec.type)) ++s.segment;
  rec.segment = s.segment;
  if (s.writer) {
    if (auto w = s.writer->write(rec.timestamp, rec.type, rec.payload); !w) return w;
    if (!s.last_flush) s.last_flush = received;
    s.unflushed = true;
    if (received - *s.last_flush >= s.options.flush_every || received < *s.last_flush) {
      if (auto f = s.writer->request_flush(); !f) return f;
      s.last_flush = received;
      s.unflushed = false;
    }
  }
  s.offset += log::kRecordHeaderSize + payload.size();
  ++s.status.packets;
  if (!s.first) s.first = received;
  if (!s.last || received > *s.last) s.last = received;
  s.status.seconds = (*s.last - *s.first).to_seconds();
  s.builder.add(rec);
  while (s.builder.pop(s.frame)) s.on_frame(s.frame);
  return Status::Ok();
}

Status LiveSession::flush() {
  if (!s_->writer || s_->finished || !s_->unflushed) return Status::Ok();
  s_->unflushed = false;
  return s_->writer->request_flush();
}

LiveStatus LiveSession::status() const {
  LiveStatus out = s_->status;
  out.undecodable = s_->builder.stats().decode_errors;
  const auto& result = s_->analyzer.partial();
  for (std::size_t i = 0; i < 2; ++i) {
    const auto team = i == 0 ? world::TeamColor::kYellow : world::TeamColor::kBlue;
    out.teams[i].stats = analyzers::team_stats(result, team);
  }
  return out;
}

bool LiveSession::take_half_time() {
  const bool h = s_->half_time;
  s_->half_time = false;
  return h;
}

namespace {

Status name_log(const std::string& path, analyzers::LogAnalysis& out) {
  out.log.path = path;
  if (path.empty()) return Status::Ok();
  auto hash = analyzers::log_content_hash(path);
  if (!hash) return hash.error();
  out.log.content_hash = hash.value();
  return Status::Ok();
}

}  // namespace

Result<analyzers::LogAnalysis> LiveSession::snapshot() {
  if (s_->writer && !s_->finished) {
    if (auto f = s_->writer->flush(); !f) return f.error();
  }
  analyzers::LogAnalysis out;
  s_->analyzer.snapshot(out);
  if (auto n = name_log(s_->options.record_path, out); !n) return n.error();
  return out;
}

Result<analyzers::LogAnalysis> LiveSession::finish() {
  auto& s = *s_;
  if (s.finished) return Error{s.options.record_path, std::nullopt, "the run has already ended"};
  s.finished = true;
  s.builder.finish();
  while (s.builder.pop(s.frame)) s.on_frame(s.frame);
  analyzers::LogAnalysis out;
  s.analyzer.finish(out);
  if (s.writer) {
    auto c = s.writer->close();
    s.writer.reset();
    if (!c) return c.error();
  }
  if (auto n = name_log(s.options.record_path, out); !n) return n.error();
  return out;
}

const std::string& LiveSession::record_path() const { return s_->options.record_path; }

std::optional<Timestamp> LiveSession::first_record_time() const { return s_->first; }

}  // namespace skillscope::live
