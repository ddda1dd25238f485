#include "bench/render/row_deflate.hpp"

#include <zlib.h>

#include <algorithm>
#include <array>
#include <cstring>
#include <stdexcept>
#include <string>

namespace sidestep::render {

namespace {

/// One Huffman code with its extra bits, ready to append LSB-first: `bits` holds the code
/// reversed (deflate sends Huffman codes most significant bit first) followed by the extra
/// bits as a plain integer, `count` bits in all.
struct Code {
  std::uint32_t bits = 0;
  std::uint32_t count = 0;
};

constexpr std::uint32_t reversed(std::uint32_t code, std::uint32_t length) {
  std::uint32_t r = 0;
  for (std::uint32_t k = 0; k < length; ++k) r |= ((code >> k) & 1u) << (length - 1 - k);
  return r;
}

/// RFC 1951 3.2.6, the fixed literal/length code of symbol 0..287.
constexpr Code fixed_symbol(std::uint32_t s) {
  if (s < 144) return {reversed(0x30 + s, 8), 8};
  if (s < 256) return {reversed(0x190 + (s - 144), 9), 9};
  if (s < 280) return {reversed(s - 256, 7), 7};
  return {reversed(0xC0 + (s - 280), 8), 8};
}

struct Tables {
  std::array<Code, 256> literal{};
  std::array<Code, 259> length{};  ///< index 3..258: length symbol + extra bits
  Code end_of_block{};
};

/// RFC 1951 3.2.5: length symbols 257..284 carry 0,0,0,0,0,0,0,0,1,1,1,1,2,... extra bits
/// (four symbols per count from 265 on); 285 is exactly 258.
constexpr Tables make_tables() {
  Tables t;
  for (std::uint32_t v = 0; v < 256; ++v) t.literal[v] = fixed_symbol(v);
  t.end_of_block = fixed_symbol(256);
  std::uint32_t base = 3;
  for (std::uint32_t c = 0; c < 28; ++c) {
    const std::uint32_t extra = c < 8 ? 0 : (c - 4) / 4;
    const Code sym = fixed_symbol(257 + c);
    for (std::uint32_t e = 0; e < (1u << extra) && base + e < 258; ++e) {
      t.length[base + e] = {sym.bits | (e << sym.count), sym.count + extra};
    }
    base += 1u << extra;
  }
  t.length[258] = fixed_symbol(285);
  return t;
}

constexpr Tables kTables = make_tables();

/// RFC 1951 3.2.5: distance code d (5 fixed bits) covers base(d) .. base(d) + 2^extra(d) - 1,
/// extra(d) = 0 for d < 4, else (d - 2) / 2.
Code distance_code(std::size_t distance) {
  std::uint32_t base = 1;
  for (std::uint32_t d = 0; d < 30; ++d) {
    const std::uint32_t extra = d < 4 ? 0 : (d - 2) / 2;
    if (distance < base + (1u << extra)) {
      const auto e = static_cast<std::uint32_t>(distance - base);
      return {reversed(d, 5) | (e << 5), 5 + extra};
    }
    base += 1u << extra;
  }
  throw std::invalid_argument("deflate_rows: distance " + std::to_string(distance) +
                              " beyond the 32 KB window");
}

/// Appends bit strings LSB-first, four bytes at a time.
class BitWriter {
 public:
  explicit BitWriter(std::vector<std::uint8_t>& out) : out_(out) {}
  void put(const Code& c) {
    acc_ |= static_cast<std::uint64_t>(c.bits) << used_;
    used_ += c.count;
    if (used_ >= 32) {
      for (int k = 0; k < 4; ++k) out_.push_back(static_cast<std::uint8_t>(acc_ >> (8 * k)));
      acc_ >>= 32;
      used_ -= 32;
    }
  }
  /// Pads the last byte with zero bits and writes what is left.
  void flush() {
    while (used_ > 0) {
      out_.push_back(static_cast<std::uint8_t>(acc_));
      acc_ >>= 8;
      used_ = used_ > 8 ? used_ - 8 : 0;
    }
  }

 private:
  std::vector<std::uint8_t>& out_;
  std::uint64_t acc_ = 0;
  std::uint32_t used_ = 0;
};

/// How many bytes from `p` on equal those `distance` bytes earlier, at most `limit`
/// (overlapping, as a deflate copy reads them).
std::size_t match_length(const std::uint8_t* p, std::size_t distance, std::size_t limit) {
  const std::uint8_t* q = p - distance;
  std::size_t n = 0;
  while (n + 8 <= limit) {
    std::uint64_t a, b;
    std::memcpy(&a, p + n, 8);
    std::memcpy(&b, q + n, 8);
    if (a != b) break;
    n += 8;
  }
  while (n < limit && p[n] == q[n]) ++n;
  return n;
}

}  // namespace

void deflate_rows(const std::uint8_t* data, std::size_t size, std::size_t row_bytes,
                  std::vector<std::uint8_t>& out) {
  const uLong adler = adler32_z(adler32_z(0L, Z_NULL, 0), data, size);
  deflate_rows(data, size, row_bytes, static_cast<std::uint32_t>(adler), out);
}

void deflate_rows(const std::uint8_t* data, std::size_t size, std::size_t row_bytes,
                  std::uint32_t data_adler32, std::vector<std::uint8_t>& out) {
  if (row_bytes < 1 || row_bytes > 32768) {
    throw std::invalid_argument("deflate_rows: row length " + std::to_string(row_bytes) +
                                " outside 1..32768");
  }
  constexpr std::size_t kMaxMatch = 258;
  out.clear();
  out.push_back(0x78);  // CMF: deflate, 32 KB window
  out.push_back(0x01);  // FLG: fastest level; (0x78 * 256 + 0x01) % 31 == 0
  BitWriter bits(out);
  bits.put({0b011, 3});  // BFINAL = 1, BTYPE = 01 (fixed Huffman codes)
  const Code row_distance = distance_code(row_bytes);
  const Code previous_byte = distance_code(1);
  std::size_t i = 0;
  while (i < size) {
    const std::size_t limit = std::min(kMaxMatch, size - i);
    std::size_t best = 0;
    const Code* distance = nullptr;
    if (i >= row_bytes) {
      best = match_length(data + i, row_bytes, limit);
      distance = &row_distance;
    }
    if (i >= 1 && best < limit) {
      const std::size_t repeat = match_length(data + i, 1, limit);
      if (repeat > best) {
        best = repeat;
        distance = &previous_byte;
      }
    }
    if (best >= 3) {
      bits.put(kTables.length[best]);
      bits.put(*distance);
      i += best;
    } else {
      bits.put(kTables.literal[data[i]]);
      ++i;
    }
  }
  bits.put(kTables.end_of_block);
  bits.flush();
  for (int shift = 24; shift >= 0; shift -= 8) {
    out.push_back(static_cast<std::uint8_t>(data_adler32 >> shift));
  }
}

}  // namespace sidestep::render
