#include "core/angle.hpp"

#include <cmath>
#include <numbers>

namespace sidestep {

double wrap_angle(double a) {
  constexpr double kPi = std::numbers::pi;
  if (a > kPi || a <= -kPi) a = std::remainder(a, 2.0 * kPi);
  if (a <= -kPi) a += 2.0 * kPi;
  return a;
}

}  // namespace sidestep
