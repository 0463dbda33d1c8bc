// class_diff: compares two id passes of the pane scene (render_bench.py):
// 16-bit RGB renders where glass shows its cell as grey (id + 1) / 65535,
// lead shows pure red and anything else is other.
//
//   class_diff TEST.png REF.png
// Prints: pixels,class_differs,cell_differs,class_share,cell_share
// over the pixels that are glass or lead in either image; cell_differs
// counts pixels glass in both with different cells, or of different class.
#include <cstdio>
#include <string>
#include <vector>

#include <OpenImageIO/imageio.h>

namespace glassgen {
namespace detail {

bool Read(const std::string& path, int* w, int* h, std::vector<uint16_t>* px) {
  auto in = OIIO::ImageInput::open(path);
  if (!in) return false;
  const OIIO::ImageSpec& spec = in->spec();
  if (spec.nchannels < 3) return false;
  *w = spec.width, *h = spec.height;
  std::vector<uint16_t> all(static_cast<size_t>(spec.width) * spec.height * spec.nchannels);
  if (!in->read_image(0, 0, 0, spec.nchannels, OIIO::TypeDesc::UINT16, all.data())) return false;
  px->resize(static_cast<size_t>(spec.width) * spec.height * 3);
  for (size_t k = 0; k < static_cast<size_t>(spec.width) * spec.height; ++k)
    for (int c = 0; c < 3; ++c) (*px)[3 * k + c] = all[k * spec.nchannels + c];
  return true;
}

// -2 other, -1 lead, >= 0 cell id.
int Classify(const uint16_t* p) {
  if (p[0] >= 65000 && p[1] <= 500 && p[2] <= 500) return -1;
  if (p[0] == p[1] && p[1] == p[2] && p[0] > 0) return p[0] - 1;
  return -2;
}

int Run(int argc, char** argv) {
  if (argc != 3) {
    std::fprintf(stderr, "usage: class_diff TEST.png REF.png\n");
    return 2;
  }
  int w1, h1, w2, h2;
  std::vector<uint16_t> a, b;
  if (!Read(argv[1], &w1, &h1, &a)) { std::fprintf(stderr, "glassgen: %s: cannot read\n", argv[1]); return 2; }
  if (!Read(argv[2], &w2, &h2, &b)) { std::fprintf(stderr, "glassgen: %s: cannot read\n", argv[2]); return 2; }
  if (w1 != w2 || h1 != h2) { std::fprintf(stderr, "glassgen: %s: size differs from %s\n", argv[1], argv[2]); return 2; }
  long long n = 0, cls = 0, cell = 0;
  for (size_t k = 0; k < static_cast<size_t>(w1) * h1; ++k) {
    int ca = Classify(&a[3 * k]), cb = Classify(&b[3 * k]);
    if (ca == -2 && cb == -2) continue;
    ++n;
    bool glass_a = ca >= 0, glass_b = cb >= 0;
    if (glass_a != glass_b || (ca == -1) != (cb == -1)) ++cls, ++cell;
    else if (glass_a && ca != cb) ++cell;
  }
  std::printf("%lld,%lld,%lld,%.6g,%.6g\n", n, cls, cell, n ? double(cls) / n : 0.0, n ? double(cell) / n : 0.0);
  return 0;
}

}  // namespace detail
}  // namespace glassgen

int main(int argc, char** argv) { return glassgen::detail::Run(argc, argv); }
