#pragma once
/// A fast zlib stream (RFC 1950/1951) for the filtered rows of an indexed PNG frame.
///
/// zlib's deflate looks at every byte and, with its default Huffman trees, spends most of
/// a frame's PNG time on data that is long runs of one palette index and rows that repeat
/// the row above. This encoder only knows those two shapes: at each byte it takes the
/// longer of a copy of the row above (distance = one row) and a repeat of the previous
/// byte (distance 1), else a literal, and codes everything in one block with deflate's
/// fixed Huffman codes (no trees to build). The output inflates with any zlib; it is a
/// few times larger than zlib -1 on a busy frame (still a few KB for 800x600), and a
/// fraction of its time.
#include <cstddef>
#include <cstdint>
#include <vector>

namespace sidestep::render {

/// Replaces `out` with a complete zlib stream (2-byte header, one final fixed-Huffman
/// deflate block, Adler-32) of `data[0, size)`. Back references use distance 1 and
/// `row_bytes`, the length of one stored row (for a PNG, 1 filter byte + the row);
/// `row_bytes` must be 1..32768.
void deflate_rows(const std::uint8_t* data, std::size_t size, std::size_t row_bytes,
                  std::vector<std::uint8_t>& out);

/// As above with the stream's trailer given: `data_adler32` must be the Adler-32 of
/// `data[0, size)` (a caller that built the data from runs has it for free).
void deflate_rows(const std::uint8_t* data, std::size_t size, std::size_t row_bytes,
                  std::uint32_t data_adler32, std::vector<std::uint8_t>& out);

}  // namespace sidestep::render
