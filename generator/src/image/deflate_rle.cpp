#include "image/deflate_rle.h"

#include <libdeflate.h>

#include <algorithm>
#include <array>
#include <cstring>

namespace glassgen {
namespace {

constexpr size_t kBlockTokens = size_t{1} << 17;  // per block: Huffman codes fitted to ~128K symbols
constexpr int kLitCodes = 286, kClCodes = 19;

// Length symbol (257..285), extra bits and their value for a run of L, 3..258.
struct LengthCode { uint16_t sym; uint8_t extra_bits; uint8_t extra; };
struct LengthTable {
  std::array<LengthCode, 259> at{};
  LengthTable() {
    static constexpr uint16_t kBase[29] = {3,  4,  5,  6,  7,  8,  9,  10, 11,  13,  15,  17,  19,  23, 27,
                                           31, 35, 43, 51, 59, 67, 83, 99, 115, 131, 163, 195, 227, 258};
    static constexpr uint8_t kExtra[29] = {0, 0, 0, 0, 0, 0, 0, 0, 1, 1, 1, 1, 2, 2, 2,
                                           2, 3, 3, 3, 3, 4, 4, 4, 4, 5, 5, 5, 5, 0};
    for (int s = 0; s < 29; ++s) {
      const int end = s == 28 ? 259 : kBase[s + 1];
      for (int L = kBase[s]; L < end && L <= 258; ++L)
        at[static_cast<size_t>(L)] = {static_cast<uint16_t>(257 + s), kExtra[s], static_cast<uint8_t>(L - kBase[s])};
    }
  }
};
const LengthTable& Lengths() {
  static const LengthTable t;  // immutable after first use
  return t;
}

// Huffman code lengths (<= max_bits) for freq[0..n); at least two symbols
// get a code so that every tree is complete. Ties go by symbol, so the
// lengths depend only on the frequencies.
void CodeLengths(std::vector<uint32_t> freq, int max_bits, uint8_t* len) {
  const int n = static_cast<int>(freq.size());
  int used = static_cast<int>(std::count_if(freq.begin(), freq.end(), [](uint32_t f) { return f > 0; }));
  for (int s = 0; used < 2; ++s)
    if (freq[static_cast<size_t>(s)] == 0) freq[static_cast<size_t>(s)] = 1, ++used;
  for (int shift = 0;; ++shift) {
    std::vector<int> sym;
    for (int s = 0; s < n; ++s)
      if (freq[static_cast<size_t>(s)] > 0) sym.push_back(s);
    auto w = [&](int s) { return static_cast<uint64_t>((freq[static_cast<size_t>(s)] >> shift) | 1); };
    std::stable_sort(sym.begin(), sym.end(), [&](int a, int b) { return w(a) < w(b); });
    // Two queues: leaves in weight order, internal nodes in creation order.
    const size_t m = sym.size();
    std::vector<uint64_t> iw(m - 1);
    std::vector<int> parent(2 * m - 1, -1);  // leaves 0..m-1, internal m..2m-2
    size_t li = 0, ii = 0;
    size_t made = 0;
    auto take = [&]() -> size_t {
      if (li < m && (ii >= made || w(sym[li]) <= iw[ii])) return li++;
      return m + ii++;
    };
    for (; made < m - 1; ++made) {
      const size_t a = take(), b = take();
      iw[made] = (a < m ? w(sym[a]) : iw[a - m]) + (b < m ? w(sym[b]) : iw[b - m]);
      parent[a] = parent[b] = static_cast<int>(m + made);
    }
    std::vector<int> depth(2 * m - 1, 0);
    int deepest = 0;
    for (size_t k = 2 * m - 1; k-- > 0;) {
      if (parent[k] >= 0) depth[k] = depth[static_cast<size_t>(parent[k])] + 1;
      if (k < m) deepest = std::max(deepest, depth[k]);
    }
    if (deepest > max_bits) continue;  // flatten the weights and build again
    std::fill(len, len + n, 0);
    for (size_t k = 0; k < m; ++k) len[sym[k]] = static_cast<uint8_t>(depth[k]);
    return;
  }
}

// Canonical codes (RFC 1951 3.2.2), bit-reversed for LSB-first output.
void Codes(const uint8_t* len, int n, uint16_t* code) {
  int count[16] = {0}, next[16] = {0};
  for (int s = 0; s < n; ++s) ++count[len[s]];
  count[0] = 0;
  for (int b = 1, c = 0; b < 16; ++b) next[b] = c = (c + count[b - 1]) << 1;
  for (int s = 0; s < n; ++s) {
    if (len[s] == 0) continue;
    uint32_t c = static_cast<uint32_t>(next[len[s]]++), r = 0;
    for (int b = 0; b < len[s]; ++b) r = (r << 1) | ((c >> b) & 1);
    code[s] = static_cast<uint16_t>(r);
  }
}

// The code-length sequence as symbols 0..18 (16: repeat previous 3-6,
// 17: 3-10 zeros, 18: 11-138 zeros), each with its extra bits.
struct ClSym { uint8_t sym, extra; };
std::vector<ClSym> RunLengths(const uint8_t* len, int n) {
  std::vector<ClSym> out;
  for (int i = 0; i < n;) {
    int j = i + 1;
    while (j < n && len[j] == len[i]) ++j;
    int run = j - i;
    if (len[i] == 0) {
      for (; run >= 11; run -= std::min(run, 138)) out.push_back({18, static_cast<uint8_t>(std::min(run, 138) - 11)});
      if (run >= 3) out.push_back({17, static_cast<uint8_t>(run - 3)}), run = 0;
    } else {
      out.push_back({len[i], 0}), --run;
      for (; run >= 3; run -= std::min(run, 6)) out.push_back({16, static_cast<uint8_t>(std::min(run, 6) - 3)});
    }
    for (; run > 0; --run) out.push_back({len[i], 0});
    i = j;
  }
  return out;
}

// LSB-first bit output into a buffer with room; whole bytes are stored as
// they fill (a local copy, so the hot loop keeps it in registers).
struct Bits {
  uint8_t* out;
  uint64_t acc;
  int n;
  void Put(uint32_t bits, int k) {  // k <= 32
    acc |= static_cast<uint64_t>(bits) << n;
    n += k;
    std::memcpy(out, &acc, 8);
    out += n >> 3;
    acc >>= n & ~7;
    n &= 7;
  }
};

// The end of the run of p[i] in p[i, lim), eight bytes at a time.
inline size_t RunEnd(const uint8_t* p, size_t i, size_t lim) {
  const uint64_t splat = p[i] * 0x0101010101010101ull;
  size_t j = i + 1;
  for (; j + 8 <= lim; j += 8) {
    uint64_t w;
    std::memcpy(&w, p + j, 8);
    if (w != splat) return j + static_cast<size_t>(__builtin_ctzll(w ^ splat) >> 3);  // little-endian: first byte lowest
  }
  while (j < lim && p[j] == p[i]) ++j;
  return j;
}

// The block header after BTYPE: HLIT, HDIST, HCLEN, the code-length code,
// and the literal/length and distance code lengths through it. The
// distance tree is two 1-bit codes: every match is distance 1 (code 0),
// code 1 keeps the tree complete.
void WriteTrees(const uint8_t* lit_lens, int hlit, Bits& b) {
  uint8_t lens[kLitCodes + 2];
  std::copy(lit_lens, lit_lens + hlit, lens);
  lens[hlit] = lens[hlit + 1] = 1;
  const std::vector<ClSym> rl = RunLengths(lens, hlit + 2);
  std::vector<uint32_t> cf(kClCodes, 0);
  for (const ClSym& c : rl) ++cf[c.sym];
  uint8_t cl[kClCodes] = {0};
  uint16_t clcode[kClCodes] = {0};
  CodeLengths(cf, 7, cl);
  Codes(cl, kClCodes, clcode);
  static constexpr uint8_t kOrder[kClCodes] = {16, 17, 18, 0, 8, 7, 9, 6, 10, 5, 11, 4, 12, 3, 13, 2, 14, 1, 15};
  int hclen = kClCodes;
  while (hclen > 4 && cl[kOrder[hclen - 1]] == 0) --hclen;
  b.Put(static_cast<uint32_t>(hlit - 257), 5), b.Put(1, 5), b.Put(static_cast<uint32_t>(hclen - 4), 4);
  for (int k = 0; k < hclen; ++k) b.Put(cl[kOrder[k]], 3);
  for (const ClSym& c : rl) {
    b.Put(clcode[c.sym], cl[c.sym]);
    if (c.sym >= 16) b.Put(c.extra, c.sym == 16 ? 2 : c.sym == 17 ? 3 : 7);
  }
}

// Every token's whole code as one table entry (no branch per token): a
// literal's code, or a run's length code, extra bits and distance code 0
// (1 bit, value 0). Entry 256 is end-of-block.
struct TokenCodes {
  std::array<uint32_t, 256 + 259> bits{};
  std::array<uint8_t, 256 + 259> n{};
  explicit TokenCodes(const uint8_t* lens) {
    uint16_t lcode[kLitCodes] = {0};
    Codes(lens, kLitCodes, lcode);
    for (int t = 0; t <= 256; ++t) bits[static_cast<size_t>(t)] = lcode[t], n[static_cast<size_t>(t)] = lens[t];
    const LengthTable& lt = Lengths();
    for (size_t L = 3; L <= 258; ++L) {
      const LengthCode& c = lt.at[L];
      const int k = lens[c.sym];
      bits[256 + L] = lcode[c.sym] | (static_cast<uint32_t>(c.extra) << k);  // then distance code 0: a 0 bit
      n[256 + L] = static_cast<uint8_t>(k + c.extra_bits + 1);
    }
  }
};

}  // namespace

RleDeflater::RleDeflater(Sink sink) : sink_(std::move(sink)), tokens_(kBlockTokens), freq_(kLitCodes, 0) {
  const uint8_t header[2] = {0x78, 0x01};  // deflate, 32 KiB window, "fastest" level hint
  sink_(header, 2);
}

void RleDeflater::Add(const uint8_t* p, size_t n) {
  if (n == 0) return;
  adler_ = libdeflate_adler32(adler_, p, n);
  const LengthTable& lt = Lengths();
  uint16_t* tok = tokens_.data();
  uint32_t* freq = freq_.data();
  size_t nt = ntokens_;  // a local: the stores to tok and freq cannot move it
  for (size_t i = 0; i < n;) {
    if (nt == kBlockTokens) ntokens_ = nt, Block(false), nt = 0;
    // A match needs p[i, i + 3) equal to the byte before: one compare of
    // four bytes, so that the pairs common in noise are not a branch.
    bool run;
    if (i > 0 && i + 3 <= n) {
      uint32_t w;
      std::memcpy(&w, p + i - 1, 4);
      run = w == p[i - 1] * 0x01010101u;
    } else {
      run = i + 3 <= n && p[i] == last_ && p[i + 1] == last_ && p[i + 2] == last_;
    }
    if (run) {
      const size_t j = RunEnd(p, i, std::min(n, i + 258));
      tok[nt++] = static_cast<uint16_t>(256 + (j - i));
      ++freq[lt.at[j - i].sym];
      i = j;
      continue;
    }
    ++freq[p[i]];
    tok[nt++] = p[i++];
  }
  ntokens_ = nt;
  last_ = p[n - 1];
}

void RleDeflater::Drain() {
  if (nout_ > 0) sink_(out_.data(), nout_);
  nout_ = 0;
}

// One block: its Huffman trees (RFC 1951 3.2.7), then the tokens, then end-of-block.
void RleDeflater::Block(bool final) {
  std::vector<uint32_t> lf(freq_.begin(), freq_.end());
  std::fill(freq_.begin(), freq_.end(), 0);
  lf[256] = 1;
  // Worst case: 15 + 5 + 1 bits a token, the trees, the end.
  out_.resize(std::max(out_.size(), nout_ + 3 * ntokens_ + 4096));
  uint8_t lens[kLitCodes] = {0};
  CodeLengths(lf, 15, lens);
  int hlit = kLitCodes;
  while (hlit > 257 && lens[hlit - 1] == 0) --hlit;
  Bits b{out_.data() + nout_, acc_, nacc_};
  b.Put(final ? 1 : 0, 1), b.Put(2, 2);  // BFINAL, dynamic Huffman
  WriteTrees(lens, hlit, b);
  TokenCodes codes(lens);
  const uint16_t* tok = tokens_.data();
  const size_t nt = ntokens_;  // a local: the byte stores could alias ntokens_
  for (size_t k = 0; k < nt; ++k) b.Put(codes.bits[tok[k]], codes.n[tok[k]]);
  b.Put(codes.bits[256], codes.n[256]);  // end of block
  if (final && b.n > 0) b.Put(0, 8 - b.n);  // the stream ends on a byte boundary
  nout_ = static_cast<size_t>(b.out - out_.data()), acc_ = b.acc, nacc_ = b.n;
  ntokens_ = 0;
  Drain();
}

void RleDeflater::Finish() {
  Block(true);
  const uint8_t tail[4] = {static_cast<uint8_t>(adler_ >> 24), static_cast<uint8_t>(adler_ >> 16),
                           static_cast<uint8_t>(adler_ >> 8), static_cast<uint8_t>(adler_)};
  sink_(tail, 4);
}

}  // namespace glassgen
