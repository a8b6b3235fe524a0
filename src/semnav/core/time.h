#pragma once

// A point in time as integer nanoseconds since an epoch (the log's, or Unix), like ROS
// builtin_interfaces/Time. Integer storage keeps timestamps exact when they are compared or used as
// keys; seconds are for I/O only.

#include <cmath>
#include <compare>
#include <cstdint>

namespace semnav {

class Time {
 public:
  constexpr Time() = default;
  static constexpr Time FromNanoseconds(std::int64_t ns) { return Time(ns); }
  static Time FromSeconds(double seconds) { return Time(static_cast<std::int64_t>(std::llround(seconds * 1e9))); }

  constexpr std::int64_t nanoseconds() const { return ns_; }
  double seconds() const { return static_cast<double>(ns_) * 1e-9; }
  // ROS header.stamp fields.
  std::int32_t sec() const { return static_cast<std::int32_t>(FloorDiv(ns_, 1'000'000'000)); }
  std::uint32_t nanosec() const {
    return static_cast<std::uint32_t>(ns_ - FloorDiv(ns_, 1'000'000'000) * 1'000'000'000);
  }

  constexpr auto operator<=>(const Time&) const = default;
  // Difference in seconds.
  friend double operator-(const Time& a, const Time& b) { return static_cast<double>(a.ns_ - b.ns_) * 1e-9; }

 private:
  constexpr explicit Time(std::int64_t ns) : ns_(ns) {}
  static constexpr std::int64_t FloorDiv(std::int64_t a, std::int64_t b) { return a / b - ((a % b) < 0 ? 1 : 0); }
  std::int64_t ns_ = 0;
};

}  // namespace semnav
