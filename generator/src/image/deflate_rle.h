// A zlib stream (RFC 1950/1951) whose only matches are runs: a byte repeated
// is a copy at distance 1, everything else a literal, each block with its
// own Huffman codes. That is zlib's Z_RLE parse, the best of zlib's and
// libdeflate's settings on the filtered image layers for file size
// (image/png_file.h has the measurements); on the colour layer zlib spends
// ~6 ns a byte on it, libdeflate's level 1 (full match search) ~4 ns, this
// ~2 ns: no hash chains, a four-byte compare for a run, one table entry per
// token.
// Checksum through libdeflate (SIMD Adler-32).
#pragma once
#include <cstddef>
#include <cstdint>
#include <functional>
#include <vector>

namespace glassgen {

class RleDeflater {
 public:
  // `sink` receives the compressed bytes, in order, in pieces.
  using Sink = std::function<void(const uint8_t* data, size_t n)>;
  explicit RleDeflater(Sink sink);

  // Appends uncompressed bytes. Runs across calls are cut at the call
  // boundary (a run starting with the next call still refers back).
  void Add(const uint8_t* data, size_t n);
  // Ends the stream (final block, Adler-32); no Add after it.
  void Finish();

 private:
  void Block(bool final);
  void Drain();

  Sink sink_;
  std::vector<uint16_t> tokens_;  // < 256: literal; 256 + L: L copies (3..258) of the previous byte
  size_t ntokens_ = 0;
  std::vector<uint32_t> freq_;    // literal/length symbol counts of the tokens

  int last_ = -1;                 // the byte before the next Add's first (-1: none yet)
  uint32_t adler_ = 1;
  uint64_t acc_ = 0;              // bits not yet written, LSB first
  int nacc_ = 0;
  std::vector<uint8_t> out_;      // the current block's bytes (nout_ of them)
  size_t nout_ = 0;
};

}  // namespace glassgen
