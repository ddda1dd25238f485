#pragma once
/// A built-in 3x5 bitmap font for track ids and the clock: digits, '.', '-', ':' and ' '.
/// Each glyph is five rows of three bits, top row first, bit 2 = leftmost column.
#include <array>
#include <cstdint>
#include <optional>
#include <string_view>

namespace sidestep::render {

inline constexpr int kGlyphColumns = 3;  ///< cells per glyph, horizontally
inline constexpr int kGlyphRows = 5;     ///< cells per glyph, vertically
inline constexpr int kGlyphAdvance = 4;  ///< cells from one glyph's left edge to the next

using Glyph = std::array<std::uint8_t, kGlyphRows>;

/// The glyph for `c`, or nullopt for a character the font does not have.
std::optional<Glyph> glyph_for(char c);

/// Whether the cell (column, row) of `g` is lit; row 0 is the top row.
inline bool glyph_cell(const Glyph& g, int column, int row) {
  return ((g[static_cast<std::size_t>(row)] >> (kGlyphColumns - 1 - column)) & 1u) != 0;
}

/// Width of `text` in cells (the last glyph has no trailing gap).
inline int text_width_cells(std::string_view text) {
  return text.empty() ? 0 : static_cast<int>(text.size()) * kGlyphAdvance - 1;
}

}  // namespace sidestep::render
