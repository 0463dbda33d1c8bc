#include "image/png_file.h"

#include "image/deflate_rle.h"

#include <libdeflate.h>

#include <cerrno>
#include <algorithm>
#include <cstdint>
#include <cstdio>
#include <cstring>
#include <vector>

namespace glassgen {
namespace {

void Put32(std::vector<uint8_t>& b, uint32_t v) {
  for (int s = 24; s >= 0; s -= 8) b.push_back(static_cast<uint8_t>(v >> s));
}

// Appends a chunk: length, type, data, CRC of type and data.
void Chunk(std::vector<uint8_t>& out, const char* type, const uint8_t* data, size_t n) {
  Put32(out, static_cast<uint32_t>(n));
  const size_t at = out.size();
  out.insert(out.end(), type, type + 4);
  out.insert(out.end(), data, data + n);
  Put32(out, libdeflate_crc32(0, out.data() + at, n + 4));
}

void Chunk(std::vector<uint8_t>& out, const char* type, const std::vector<uint8_t>& data) {
  Chunk(out, type, data.data(), data.size());
}

// The metadata chunks OpenImageIO wrote for these colour spaces.
void Metadata(std::vector<uint8_t>& out, bool srgb) {
  std::vector<uint8_t> b;
  Put32(b, srgb ? 45455 : 100000);  // gAMA: 1/2.2 or 1.0
  Chunk(out, "gAMA", b);
  if (srgb) {
    const uint8_t intent = 3;  // absolute colorimetric, as OIIO writes
    Chunk(out, "sRGB", &intent, 1);
    b.clear();
    for (uint32_t v : {31270u, 32900u, 64000u, 33000u, 30000u, 60000u, 15000u, 6000u}) Put32(b, v);
    Chunk(out, "cHRM", b);
  }
  b.assign(9, 0);  // oFFs: 0, 0 pixels
  Chunk(out, "oFFs", b);
  const std::string text = std::string("oiio:ColorSpace") + '\0' + (srgb ? "sRGB" : "Linear");
  Chunk(out, "tEXt", reinterpret_cast<const uint8_t*>(text.data()), text.size());
}

// Writes buffered bytes, counting failures.
struct File {
  std::FILE* f;
  bool ok = true;
  void Write(const uint8_t* p, size_t n) { ok = ok && std::fwrite(p, 1, n, f) == n; }
  void Write(const std::vector<uint8_t>& b) { Write(b.data(), b.size()); }
};

// One IDAT chunk of `n` compressed bytes.
void Idat(File& file, const uint8_t* data, size_t n) {
  std::vector<uint8_t> head;
  Put32(head, static_cast<uint32_t>(n));
  head.insert(head.end(), {'I', 'D', 'A', 'T'});
  const uint32_t crc = libdeflate_crc32(libdeflate_crc32(0, head.data() + 4, 4), data, n);
  std::vector<uint8_t> tail;
  Put32(tail, crc);
  file.Write(head);
  file.Write(data, n);
  file.Write(tail);
}

// Row `cur` filtered against `prev` (zeros above the first row) into
// out[1..]; out[0] is the filter type. `bpp`: bytes per pixel.
void FilterRow(PngFilter f, const uint8_t* cur, const uint8_t* prev, size_t n, size_t bpp, uint8_t* out) {
  out[0] = static_cast<uint8_t>(f);
  uint8_t* o = out + 1;
  switch (f) {
    case PngFilter::kNone: std::memcpy(o, cur, n); break;
    case PngFilter::kSub:
      for (size_t k = 0; k < bpp && k < n; ++k) o[k] = cur[k];
      for (size_t k = bpp; k < n; ++k) o[k] = static_cast<uint8_t>(cur[k] - cur[k - bpp]);
      break;
    case PngFilter::kUp:
      for (size_t k = 0; k < n; ++k) o[k] = static_cast<uint8_t>(cur[k] - prev[k]);
      break;
  }
}

// The zlib stream of the filtered rows (image/deflate_rle.h), as IDAT chunks
// of up to 256 KiB.
void CompressRows(const PngImage& img, const PngEncoding& enc, File& file) {
  const size_t bpp = static_cast<size_t>(img.channels) * (img.bits / 8);
  const size_t row = bpp * static_cast<size_t>(img.width);
  std::vector<uint8_t> cur(row + 1), prev(row, 0), raw(row), chunk;
  const size_t kChunk = size_t{1} << 18;
  chunk.reserve(kChunk);
  RleDeflater z([&](const uint8_t* p, size_t n) {
    while (n > 0) {
      const size_t k = std::min(n, kChunk - chunk.size());
      chunk.insert(chunk.end(), p, p + k);
      p += k, n -= k;
      if (chunk.size() == kChunk) Idat(file, chunk.data(), chunk.size()), chunk.clear();
    }
  });
  for (int y = 0; y < img.height; ++y) {
    img.row(y, raw.data());
    FilterRow(enc.filter, raw.data(), prev.data(), row, bpp, cur.data());
    prev.swap(raw);
    z.Add(cur.data(), row + 1);
  }
  z.Finish();
  if (!chunk.empty()) Idat(file, chunk.data(), chunk.size());
}

}  // namespace

bool WritePngFile(const std::string& path, const PngImage& img, const PngEncoding& enc, std::string* error) {
  if (img.width <= 0 || img.height <= 0 || img.channels < 1 || img.channels > 4 ||
      (img.bits != 8 && img.bits != 16) || !img.row) {
    *error = "unsupported PNG layout";
    return false;
  }
  std::vector<uint8_t> head = {0x89, 'P', 'N', 'G', '\r', '\n', 0x1a, '\n'};
  std::vector<uint8_t> ihdr;
  Put32(ihdr, static_cast<uint32_t>(img.width));
  Put32(ihdr, static_cast<uint32_t>(img.height));
  // PNG colour types: grey 0, grey + alpha 4, RGB 2, RGBA 6.
  static const uint8_t kColorType[] = {0, 0, 4, 2, 6};
  ihdr.insert(ihdr.end(), {static_cast<uint8_t>(img.bits), kColorType[img.channels], 0, 0, 0});
  Chunk(head, "IHDR", ihdr);
  Metadata(head, std::strcmp(img.color_space, "sRGB") == 0);
  File file{std::fopen(path.c_str(), "wb")};
  if (!file.f) {
    *error = std::strerror(errno);
    return false;
  }
  file.Write(head);
  CompressRows(img, enc, file);
  std::vector<uint8_t> end;
  Chunk(end, "IEND", nullptr, 0);
  file.Write(end);
  const bool closed = std::fclose(file.f) == 0;
  if (!(file.ok && closed)) *error = std::strerror(errno);
  return file.ok && closed;
}

}  // namespace glassgen
