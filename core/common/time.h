// Strong time types: int64 nanoseconds, as in log record timestamps.
#pragma once

#include <cstdint>
#include <compare>
#include <limits>

namespace skillscope {

// Time arithmetic saturates at the int64 bounds instead of overflowing: a record stamped
// near INT64_MIN and one near INT64_MAX are INT64_MAX ns apart, not a wrapped negative
// span. Log timestamps are untrusted input; a saturated value is still ordered correctly.
namespace time_detail {
inline constexpr std::int64_t kMax = std::numeric_limits<std::int64_t>::max();
inline constexpr std::int64_t kMin = std::numeric_limits<std::int64_t>::min();
constexpr std::int64_t sat_add(std::int64_t a, std::int64_t b) {
  std::int64_t r = 0;
  if (__builtin_add_overflow(a, b, &r)) return b > 0 ? kMax : kMin;
  return r;
}
constexpr std::int64_t sat_sub(std::int64_t a, std::int64_t b) {
  std::int64_t r = 0;
  if (__builtin_sub_overflow(a, b, &r)) return b < 0 ? kMax : kMin;
  return r;
}
constexpr std::int64_t sat_mul(std::int64_t a, std::int64_t b) {
  std::int64_t r = 0;
  if (__builtin_mul_overflow(a, b, &r)) return (a < 0) != (b < 0) ? kMin : kMax;
  return r;
}
// NaN maps to 0; values beyond the int64 range saturate.
constexpr std::int64_t sat_from_double(double ns) {
  if (!(ns == ns)) return 0;
  if (ns >= 9.2233720368547758e18) return kMax;
  if (ns <= -9.2233720368547758e18) return kMin;
  return static_cast<std::int64_t>(ns < 0 ? ns - 0.5 : ns + 0.5);
}
}  // namespace time_detail

class Duration {
 public:
  constexpr Duration() = default;
  static constexpr Duration nanoseconds(std::int64_t ns) { return Duration(ns); }
  static constexpr Duration microseconds(std::int64_t us) {
    return Duration(time_detail::sat_mul(us, 1000));
  }
  static constexpr Duration milliseconds(std::int64_t ms) {
    return Duration(time_detail::sat_mul(ms, 1000000));
  }
  // Rounds to the nearest nanosecond; saturates beyond about +-292 years, NaN gives 0.
  static constexpr Duration seconds(double s) {
    return Duration(time_detail::sat_from_double(s * 1e9));
  }

  constexpr std::int64_t ns() const { return ns_; }
  constexpr double to_seconds() const { return static_cast<double>(ns_) * 1e-9; }

  constexpr auto operator<=>(const Duration&) const = default;
  constexpr Duration operator+(Duration o) const {
    return Duration(time_detail::sat_add(ns_, o.ns_));
  }
  constexpr Duration operator-(Duration o) const {
    return Duration(time_detail::sat_sub(ns_, o.ns_));
  }
  constexpr Duration operator-() const { return Duration(time_detail::sat_sub(0, ns_)); }
  constexpr Duration& operator+=(Duration o) { return *this = *this + o; }
  constexpr Duration& operator-=(Duration o) { return *this = *this - o; }

 private:
  constexpr explicit Duration(std::int64_t ns) : ns_(ns) {}
  std::int64_t ns_ = 0;
};

// A point in time, nanoseconds since the Unix epoch (the log's receiver clock).
class Timestamp {
 public:
  constexpr Timestamp() = default;
  static constexpr Timestamp from_ns(std::int64_t ns) { return Timestamp(ns); }
  static constexpr Timestamp from_seconds(double s) { return Timestamp(Duration::seconds(s).ns()); }

  constexpr std::int64_t ns() const { return ns_; }
  constexpr double to_seconds() const { return static_cast<double>(ns_) * 1e-9; }

  constexpr auto operator<=>(const Timestamp&) const = default;
  // All saturate at the int64 bounds (see time_detail).
  constexpr Timestamp operator+(Duration d) const {
    return Timestamp(time_detail::sat_add(ns_, d.ns()));
  }
  constexpr Timestamp operator-(Duration d) const {
    return Timestamp(time_detail::sat_sub(ns_, d.ns()));
  }
  constexpr Duration operator-(Timestamp o) const {
    return Duration::nanoseconds(time_detail::sat_sub(ns_, o.ns_));
  }
  constexpr Timestamp& operator+=(Duration d) { return *this = *this + d; }

 private:
  constexpr explicit Timestamp(std::int64_t ns) : ns_(ns) {}
  std::int64_t ns_ = 0;
};

}  // namespace skillscope
