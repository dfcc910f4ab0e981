#include "core/sim/sim_recorder.h"

#include <algorithm>
#include <cstdio>
#include <fstream>
#include <optional>

#include "core/log/log_format.h"
#include "core/log/log_writer.h"
#include "core/sim/ground_truth.h"
#include "core/sim/referee_message.h"
#include "ssl_gc_referee_message.pb.h"

namespace skillscope::sim {
namespace {

struct Pending {
  Timestamp at;
  std::int32_t type;
  std::uint64_t seq;
  std::string bytes;
};

}  // namespace

struct SimRecorder::State {
  std::optional<log::LogWriter> writer;
  std::optional<CameraRig> cameras;
  std::vector<Pending> pending;
  std::uint64_t seq = 0;
  double next_geometry = 0, next_referee = 0;
  std::optional<world::RefereeState> last_referee;
  Timestamp command_time;
  GameEventLog game_events;
  std::vector<BallEvent> events;
  std::vector<ActionRecord> actions;
  std::uint64_t seed = 0, episode = 0;
  double epoch = 0;
};

SimRecorder::SimRecorder(std::string log_path, const RecorderParams& p)
    : log_path_(std::move(log_path)), p_(p), s_(std::make_unique<State>()) {}
SimRecorder::~SimRecorder() = default;

Status SimRecorder::begin(const SimWorld& world, std::uint64_t seed, std::uint64_t episode) {
  auto w = log::LogWriter::create(log_path_,
                                  p_.gzip ? log::Compression::kGzip : log::Compression::kNone);
  if (!w.ok()) return w.error();
  s_ = std::make_unique<State>();
  s_->writer.emplace(std::move(w).value());
  s_->cameras.emplace(world.field(), p_.cameras, seed, episode);
  s_->seed = seed;
  s_->episode = episode;
  s_->epoch = p_.start.to_seconds();
  return step(world, {});
}

Status SimRecorder::step(const SimWorld& world, const std::vector<BallEvent>& events) {
  if (!s_->writer) return Error{log_path_, std::nullopt, "recorder not started"};
  State& s = *s_;
  const double now = world.time();
  const Timestamp at = p_.start + Duration::seconds(now);
  s.events.insert(s.events.end(), events.begin(), events.end());
  auto queue = [&](Timestamp t, log::MessageType type, const google::protobuf::Message& m) {
    s.pending.push_back({t, static_cast<std::int32_t>(type), s.seq++, m.SerializeAsString()});
  };

  if (now >= s.next_geometry - 1e-9) {
    SSL_WrapperPacket g;
    const BallParams& b = world.params().ball;
    *g.mutable_geometry() = s.cameras->geometry(b.acc_slide * 1000, b.acc_roll * 1000, b.k_switch);
    queue(at, log::MessageType::kVision2014, g);
    s.next_geometry = now + p_.geometry_period;
  }

  const world::WorldFrame truth = world.frame();
  for (const CameraFrame& cf : s.cameras->capture(truth, s.epoch)) {
    SSL_WrapperPacket w;
    *w.mutable_detection() = cf.frame;
    w.set_source(SSL_SOURCE_OTHER);
    const double received = cf.t_capture + p_.cameras.latency + p_.cameras.network_delay;
    queue(p_.start + Duration::seconds(received), log::MessageType::kVision2014, w);
  }

  // Referee messages only for runs that have a referee state (episodes set one).
  const world::RefereeState& ref = truth.referee;
  const bool changed = ref.known && (!s.last_referee || s.last_referee->command != ref.command ||
                                     s.last_referee->stage != ref.stage ||
                                     s.last_referee->command_counter != ref.command_counter);
  if (changed) s.command_time = at;
  if (ref.known) s.game_events.update(ref);
  if (ref.known && (changed || now >= s.next_referee - 1e-9)) {
    const Referee r = referee_message(ref, at, s.command_time, s.game_events.events());
    queue(at, log::MessageType::kRefbox2013, r);
    s.next_referee = now + p_.referee_period;
    s.last_referee = ref;
  }

  // Write what can no longer be overtaken: records later than now - 20 ms are held back,
  // since camera frames arrive a few milliseconds after their capture.
  std::stable_sort(s.pending.begin(), s.pending.end(), [](const Pending& a, const Pending& b) {
    return a.at != b.at ? a.at < b.at : a.seq < b.seq;
  });
  const Timestamp horizon = at - Duration::milliseconds(20);
  std::size_t n = 0;
  for (; n < s.pending.size() && s.pending[n].at <= horizon; ++n) {
    const auto& rec = s.pending[n];
    const auto* data = reinterpret_cast<const std::uint8_t*>(rec.bytes.data());
    Status st = s.writer->write(rec.at, rec.type, {data, rec.bytes.size()});
    if (!st.ok()) return st;
  }
  s.pending.erase(s.pending.begin(), s.pending.begin() + static_cast<std::ptrdiff_t>(n));
  return Status::Ok();
}

void SimRecorder::commands(const SimWorld& world,
                           const std::vector<std::pair<RobotId, RobotCommand>>& c) {
  for (const auto& [ref, cmd] : c) {
    s_->actions.push_back({world.time(), ref, cmd.label, cmd.dribbler, cmd.kick_speed.has_value()});
  }
}

Status SimRecorder::finish(const SimWorld& world, const EpisodeResult* result) {
  if (!s_->writer) return Error{log_path_, std::nullopt, "recorder not started"};
  State& s = *s_;
  const Timestamp at = p_.start + Duration::seconds(world.time());
  // The run is over: the referee stops the game (sent at once, as on any change).
  if (s.last_referee) {
    world::RefereeState last = *s.last_referee;
    last.command = world::Command::kStop;
    ++last.command_counter;
    last.next_command.reset();
    last.designated_position.reset();  // a STOP names no placement spot, even mid-placement
    last.new_events.clear();
    const Referee r = referee_message(last, at, at, s.game_events.events());
    s.pending.push_back({at + Duration::microseconds(1),
                         static_cast<std::int32_t>(log::MessageType::kRefbox2013), s.seq++,
                         r.SerializeAsString()});
  }
  std::stable_sort(s.pending.begin(), s.pending.end(), [](const Pending& a, const Pending& b) {
    return a.at != b.at ? a.at < b.at : a.seq < b.seq;
  });
  for (const auto& rec : s.pending) {
    const auto* data = reinterpret_cast<const std::uint8_t*>(rec.bytes.data());
    Status st = s.writer->write(rec.at, rec.type, {data, rec.bytes.size()});
    if (!st.ok()) return st;
  }
  s.pending.clear();
  if (Status st = s.writer->close(); !st.ok()) return st;
  s.writer.reset();
  if (!p_.write_ground_truth) return Status::Ok();

  const auto truth =
      ground_truth_json(s.events, s.actions, result, p_.start, world.time(), s.seed, s.episode);
  std::ofstream out(truth_path());
  out << truth.dump(2) << "\n";
  if (!out) return Error{truth_path(), std::nullopt, "cannot write the ground truth"};
  return Status::Ok();
}

void SimRecorder::on_start(const SimWorld& w, const EpisodeSpec& spec) {
  if (Status st = begin(w, spec.seed, spec.episode); !st.ok() && status_.ok()) status_ = st;
}

void SimRecorder::on_step(const SimWorld& w, const std::vector<BallEvent>& events) {
  if (!status_.ok()) return;
  if (Status st = step(w, events); !st.ok()) status_ = st;
}

void SimRecorder::on_end(const SimWorld& w, const EpisodeResult& r) {
  if (!status_.ok()) return;
  if (Status st = finish(w, &r); !st.ok()) status_ = st;
}

std::string episode_log_name(const EpisodeSpec& spec, std::string_view policy) {
  char buf[160];
  std::snprintf(buf, sizeof buf, "%s_%s_dT%03d_%.*s_ep%03llu.log", experiment_name(spec.experiment),
                taker_mode_name(spec.opponent), static_cast<int>(std::lround(spec.d_T * 1000)),
                static_cast<int>(policy.size()), policy.data(),
                static_cast<unsigned long long>(spec.episode));
  return buf;
}

}  // namespace skillscope::sim
