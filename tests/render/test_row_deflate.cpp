// Stage: row_deflate (the run / row-copy zlib stream of an indexed PNG's rows).
#include <catch2/catch.hpp>

#include <zlib.h>

#include <cstdint>
#include <random>
#include <vector>

#include "bench/render/row_deflate.hpp"

namespace sidestep::render {
namespace {

using Bytes = std::vector<std::uint8_t>;

/// Inflates `stream` with zlib (which also checks the Adler-32 trailer); `expected_size`
/// bounds the output. Fails the test on any zlib error.
Bytes inflate_all(const Bytes& stream, std::size_t expected_size) {
  Bytes out(expected_size + 16);
  uLongf out_size = out.size();
  const int rc = uncompress(out.data(), &out_size, stream.data(), stream.size());
  INFO("zlib uncompress returned " << rc);
  REQUIRE(rc == Z_OK);
  out.resize(out_size);
  return out;
}

Bytes deflated(const Bytes& data, std::size_t row_bytes) {
  Bytes out;
  deflate_rows(data.data(), data.size(), row_bytes, out);
  return out;
}

}  // namespace

TEST_CASE("row_deflate writes the hand-worked stream of four equal bytes") {
  // data = 07 07 07 07, row length 4 (no row above to copy from):
  //   header 78 01; block: BFINAL 1, BTYPE 01 -> bits 1,1,0
  //   literal 7: fixed code 0x30 + 7 = 00110111 (8 bits, sent MSB first)
  //   repeat of the previous byte, length 3: symbol 257 = 0000001 (7 bits), distance 1:
  //   code 0 = 00000 (5 bits); end of block: symbol 256 = 0000000 (7 bits)
  //   30 bits LSB-first -> bytes 0x63 0x07 0x02 0x00
  //   Adler-32: a = 1 + 4*7 = 29, b = 8 + 15 + 22 + 29 = 74 -> 00 4A 00 1D
  const Bytes data = {7, 7, 7, 7};
  const Bytes expected = {0x78, 0x01, 0x63, 0x07, 0x02, 0x00, 0x00, 0x4A, 0x00, 0x1D};
  CHECK(deflated(data, 4) == expected);
  CHECK(inflate_all(expected, 4) == data);
}

TEST_CASE("row_deflate round-trips through zlib for every length and distance code") {
  std::mt19937_64 rng(6);  // fixed seed: the same data every run
  std::uniform_int_distribution<int> byte(0, 255);
  SECTION("literals of every value, 8- and 9-bit codes, no repeats to find") {
    Bytes data;
    for (int v = 0; v < 256; ++v) data.push_back(static_cast<std::uint8_t>(v));
    for (int k = 0; k < 3000; ++k) data.push_back(static_cast<std::uint8_t>(byte(rng)));
    for (std::size_t row : {1u, 7u, 256u, 3256u}) {
      INFO("row bytes " << row);
      CHECK(inflate_all(deflated(data, row), data.size()) == data);
    }
  }
  SECTION("runs of every length 1..600 (lengths 3..258 and longer runs split)") {
    Bytes data;
    for (int n = 1; n <= 600; ++n) data.insert(data.end(), static_cast<std::size_t>(n), static_cast<std::uint8_t>(n % 251));
    CHECK(inflate_all(deflated(data, 801), data.size()) == data);
  }
  SECTION("rows that repeat the row above, for row lengths across the distance codes") {
    // One random row, then copies with a few changed bytes: every distance code from
    // 1 (row of 1 byte) to the 32 KB window's last (row of 32768 bytes) is exercised.
    for (std::size_t row : {1u, 2u, 3u, 5u, 9u, 33u, 801u, 4097u, 24577u, 32768u}) {
      Bytes data;
      Bytes line(row);
      for (auto& b : line) b = static_cast<std::uint8_t>(byte(rng) % 4);
      for (int y = 0; y < 4; ++y) {
        line[static_cast<std::size_t>(y) % row] ^= 1;
        data.insert(data.end(), line.begin(), line.end());
      }
      INFO("row bytes " << row);
      const Bytes stream = deflated(data, row);
      CHECK(inflate_all(stream, data.size()) == data);
      if (row >= 801) CHECK(stream.size() < row + row / 2);  // rows 2..4 cost a few bytes each
    }
  }
  SECTION("an empty stream") {
    const Bytes none;
    CHECK(inflate_all(deflated(none, 10), 0).empty());
  }
}

TEST_CASE("row_deflate with a given Adler-32 writes it as the trailer") {
  const Bytes data = {0, 3, 3, 3, 3, 0, 3, 3, 3, 9};
  Bytes computed, given;
  deflate_rows(data.data(), data.size(), 5, computed);
  const auto adler = static_cast<std::uint32_t>(adler32(adler32(0L, Z_NULL, 0), data.data(),
                                                        static_cast<uInt>(data.size())));
  deflate_rows(data.data(), data.size(), 5, adler, given);
  CHECK(given == computed);
  // A wrong checksum is written as given, and zlib rejects the stream.
  deflate_rows(data.data(), data.size(), 5, adler + 1, given);
  Bytes out(32);
  uLongf out_size = out.size();
  CHECK(uncompress(out.data(), &out_size, given.data(), given.size()) == Z_DATA_ERROR);
}

TEST_CASE("row_deflate rejects a row longer than the deflate window") {
  const Bytes data(10, 1);
  Bytes out;
  CHECK_THROWS_AS(deflate_rows(data.data(), data.size(), 32769, out), std::invalid_argument);
  CHECK_THROWS_AS(deflate_rows(data.data(), data.size(), 0, out), std::invalid_argument);
}

}  // namespace sidestep::render
