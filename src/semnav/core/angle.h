#pragma once

#include <cmath>
#include <numbers>

namespace semnav {

inline constexpr double kPi = std::numbers::pi;

// Wraps an angle to [-pi, pi).
inline double WrapAngle(double angle) {
  double wrapped = std::fmod(angle + kPi, 2.0 * kPi);
  if (wrapped < 0.0) wrapped += 2.0 * kPi;
  return wrapped - kPi;
}

inline constexpr double DegToRad(double degrees) { return degrees * kPi / 180.0; }
inline constexpr double RadToDeg(double radians) { return radians * 180.0 / kPi; }

}  // namespace semnav
