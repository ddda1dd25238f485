#pragma once
/// The renderer's palette as named constants, so tests can check pixels by name.
/// Every colour is opaque and drawn without blending or antialiasing: a pixel is exactly
/// one of these values.
#include <cstdint>

namespace sidestep::render {

/// An 8-bit RGBA colour, as stored in the frame buffer.
struct Rgba {
  std::uint8_t r = 0;
  std::uint8_t g = 0;
  std::uint8_t b = 0;
  std::uint8_t a = 255;
  friend constexpr bool operator==(const Rgba&, const Rgba&) = default;
};

namespace colors {
inline constexpr Rgba background{255, 255, 255, 255};
inline constexpr Rgba scan_area{255, 248, 200, 255};       ///< pale yellow, as Fig. 5
inline constexpr Rgba scan_hit{230, 160, 0, 255};          ///< lidar hit points
inline constexpr Rgba scan_beam{245, 225, 150, 255};       ///< optional beam lines
inline constexpr Rgba wall{40, 40, 40, 255};               ///< map walls
inline constexpr Rgba static_box{110, 110, 110, 255};      ///< map boxes and static circles
inline constexpr Rgba person_body{190, 120, 200, 255};     ///< a person's bounding circle
inline constexpr Rgba person_leg{120, 40, 140, 255};       ///< a person's legs
inline constexpr Rgba moving_obstacle{150, 90, 40, 255};   ///< cylinders and boxes that move
inline constexpr Rgba perceived_segment{0, 150, 70, 255};  ///< tracker lines
inline constexpr Rgba perceived_polygon{0, 120, 120, 255}; ///< costmap_converter polygons
inline constexpr Rgba track_static{40, 90, 220, 255};      ///< CircleObstacle::dynamic == false
inline constexpr Rgba track_dynamic{230, 30, 30, 255};     ///< CircleObstacle::dynamic == true
inline constexpr Rgba track_label{0, 0, 0, 255};           ///< track ids and the clock
inline constexpr Rgba global_path{120, 200, 255, 255};
inline constexpr Rgba band_early{0, 200, 0, 255};          ///< band pose at t = 0
inline constexpr Rgba band_late{0, 0, 200, 255};           ///< band pose at the band's end
inline constexpr Rgba robot_trail{255, 140, 140, 255};
inline constexpr Rgba robot{255, 90, 0, 255};              ///< footprint fill
inline constexpr Rgba robot_heading{90, 30, 0, 255};        ///< heading tick, off the centre
inline constexpr Rgba goal{0, 170, 0, 255};
}  // namespace colors

/// Linear blend a -> b at s in [0, 1] (clamped), channel by channel, rounded.
Rgba lerp(const Rgba& a, const Rgba& b, double s);

}  // namespace sidestep::render
