#include "bench/render/digit_font.hpp"

namespace sidestep::render {

std::optional<Glyph> glyph_for(char c) {
  switch (c) {
    case '0': return Glyph{0b111, 0b101, 0b101, 0b101, 0b111};
    case '1': return Glyph{0b010, 0b110, 0b010, 0b010, 0b111};
    case '2': return Glyph{0b111, 0b001, 0b111, 0b100, 0b111};
    case '3': return Glyph{0b111, 0b001, 0b111, 0b001, 0b111};
    case '4': return Glyph{0b101, 0b101, 0b111, 0b001, 0b001};
    case '5': return Glyph{0b111, 0b100, 0b111, 0b001, 0b111};
    case '6': return Glyph{0b111, 0b100, 0b111, 0b101, 0b111};
    case '7': return Glyph{0b111, 0b001, 0b010, 0b010, 0b010};
    case '8': return Glyph{0b111, 0b101, 0b111, 0b101, 0b111};
    case '9': return Glyph{0b111, 0b101, 0b111, 0b001, 0b111};
    case '.': return Glyph{0b000, 0b000, 0b000, 0b000, 0b010};
    case '-': return Glyph{0b000, 0b000, 0b111, 0b000, 0b000};
    case ':': return Glyph{0b000, 0b010, 0b000, 0b010, 0b000};
    case ' ': return Glyph{0b000, 0b000, 0b000, 0b000, 0b000};
    default: return std::nullopt;
  }
}

}  // namespace sidestep::render
