#include "bench/render/colors.hpp"

#include <algorithm>
#include <cmath>

namespace sidestep::render {

Rgba lerp(const Rgba& a, const Rgba& b, double s) {
  const double t = std::clamp(s, 0.0, 1.0);
  auto mix = [t](std::uint8_t x, std::uint8_t y) {
    return static_cast<std::uint8_t>(std::lround(x + (static_cast<double>(y) - x) * t));
  };
  return Rgba{mix(a.r, b.r), mix(a.g, b.g), mix(a.b, b.b), mix(a.a, b.a)};
}

}  // namespace sidestep::render
