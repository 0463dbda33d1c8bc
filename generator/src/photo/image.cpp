#include "photo/image.h"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstring>
#include <vector>

#include "color/palette.h"
#include "image/image_io.h"
#include "util/error.h"
#include "util/parse.h"

namespace glassgen {
namespace {

// The header, checked before anything is allocated.
ImageInfo CheckedInfo(const std::string& flag, const std::string& path) {
  ImageInfo info;
  std::string why;
  if (!ReadImageInfo(path, &info, &why))
    throw InputError(flag + ": " + path + ": cannot read (" + (why.empty() ? "not an image OpenImageIO can read" : why) + ")");
  if (info.width <= 0 || info.height <= 0 || info.channels <= 0)
    throw InputError(flag + ": " + path + ": the image is empty (" + std::to_string(info.width) + "x" +
                     std::to_string(info.height) + ")");
  // 256 megapixels is far beyond what a window's pieces can show.
  if (static_cast<double>(info.width) * info.height > kMaxPhotoMegapixels * 1e6)
    throw InputError(flag + ": " + path + ": " + std::to_string(info.width) + "x" + std::to_string(info.height) +
                     " is over 256 megapixels; scale it down first");
  return info;
}

bool IsLinear(const std::string& cs) {
  return cs == "Linear" || cs == "linear" || cs == "scene_linear" || cs == "lin_rec709" || cs == "lin_srgb";
}

// SrgbToLinear over one file's samples: a file holds few distinct values
// (256 at 8 bits), so a direct-mapped cache keyed by the value's bits
// computes each about once; the values are SrgbToLinear's own.
class SrgbDecoder {
 public:
  double operator()(double v) {
    uint64_t bits;
    std::memcpy(&bits, &v, sizeof bits);
    Slot& s = slots_[(bits * 0x9E3779B97F4A7C15ull) >> (64 - kBits)];
    if (s.bits != bits) s.bits = bits, s.value = SrgbToLinear(v);
    return s.value;
  }

 private:
  static constexpr int kBits = 12;
  struct Slot {
    uint64_t bits = ~0ull;  // a NaN: no clamped sample has these bits
    double value = 0;
  };
  std::vector<Slot> slots_ = std::vector<Slot>(size_t(1) << kBits);
};

}  // namespace

void CheckPhotoFile(const std::string& flag, const std::string& path) { (void)CheckedInfo(flag, path); }

Photo ReadPhoto(const std::string& flag, const std::string& path) {
  ImageInfo spec = CheckedInfo(flag, path);
  std::vector<float> px;
  std::string why;
  if (!ReadImagePixels(path, &spec, &px, &why)) throw InputError(flag + ": " + path + ": cannot read the pixels (" + why + ")");
  const int w = spec.width, h = spec.height, nch = spec.channels;
  // Files without a colour-space tag are sRGB-encoded.
  const bool linear = IsLinear(spec.color_space);
  const int alpha = spec.alpha_channel;
  // OIIO hands alpha premultiplied unless the file says otherwise.
  const bool associated = !spec.unassociated_alpha;
  const int colour_channels = std::min(3, alpha >= 0 ? std::min(nch, alpha) : nch);
  Photo p;
  p.width = w, p.height = h;
  p.rgb.resize(static_cast<size_t>(w) * h * 3);
  SrgbDecoder decode;
  for (size_t k = 0; k < static_cast<size_t>(w) * h; ++k) {
    const float* s = &px[k * nch];
    const double a = alpha >= 0 ? std::clamp<double>(s[alpha], 0, 1) : 1.0;
    for (int c = 0; c < 3; ++c) {
      double v = s[colour_channels >= 3 ? c : 0];
      if (alpha >= 0 && associated) v = a > 0 ? v / a : 0;
      v = linear ? std::max(0.0, v) : decode(std::clamp(v, 0.0, 1.0));
      p.rgb[k * 3 + c] = static_cast<float>(v * a + (1 - a));
    }
  }
  return p;
}

Fit ParseFit(const std::string& s) {
  if (s == "cover") return Fit::Cover;
  if (s == "contain") return Fit::Contain;
  if (s == "stretch") return Fit::Stretch;
  throw InputError("--fit: unknown mode '" + s + "' (cover, contain, stretch)");
}

void ParseFocus(const std::string& s, double* x, double* y) {
  auto [fx, fy] = ParsePair("--focus", s, ',', false);
  CheckRange("--focus", fx, 0, 1);
  CheckRange("--focus", fy, 0, 1);
  *x = fx, *y = fy;
}

PhotoFrame MakeFrame(int pw, int ph, double W, double H, const Framing& f) {
  PhotoFrame fr;
  fr.width = pw, fr.height = ph;
  if (f.fit == Fit::Stretch) {
    fr.ux = pw / W, fr.u0 = 0;
    fr.vy = -ph / H, fr.v0 = ph;
    return fr;
  }
  // mm per photo pixel.
  const double m = f.fit == Fit::Cover ? std::max(W / pw, H / ph) : std::min(W / pw, H / ph);
  // Spare photo pixels (cover, >= 0) or spare box (contain, <= 0), placed by the focus.
  const double spare_u = pw - W / m, spare_v = ph - H / m;
  fr.ux = 1 / m, fr.u0 = spare_u * f.focus_x;
  fr.vy = -1 / m, fr.v0 = spare_v * f.focus_y + H / m;
  return fr;
}

namespace {
double LabF(double t) { return t > 216.0 / 24389 ? std::cbrt(t) : (24389.0 / 27 * t + 16) / 116; }
double LabFInv(double t) { return t * t * t > 216.0 / 24389 ? t * t * t : (116 * t - 16) * 27 / 24389; }
constexpr double kXn = 0.95047, kYn = 1.0, kZn = 1.08883;  // D65
}  // namespace

std::array<float, 3> LinearToLab(const std::array<float, 3>& c) {
  const double r = c[0], g = c[1], b = c[2];
  const double X = 0.4124564 * r + 0.3575761 * g + 0.1804375 * b;
  const double Y = 0.2126729 * r + 0.7151522 * g + 0.0721750 * b;
  const double Z = 0.0193339 * r + 0.1191920 * g + 0.9503041 * b;
  const double fx = LabF(X / kXn), fy = LabF(Y / kYn), fz = LabF(Z / kZn);
  return {static_cast<float>(116 * fy - 16), static_cast<float>(500 * (fx - fy)), static_cast<float>(200 * (fy - fz))};
}

std::array<double, 3> LabToLinear(const std::array<double, 3>& lab) {
  const double fy = (lab[0] + 16) / 116, fx = fy + lab[1] / 500, fz = fy - lab[2] / 200;
  const double X = kXn * LabFInv(fx), Y = kYn * LabFInv(fy), Z = kZn * LabFInv(fz);
  return {3.2404542 * X - 1.5371385 * Y - 0.4985314 * Z, -0.9692660 * X + 1.8760108 * Y + 0.0415560 * Z,
          0.0556434 * X - 0.2040259 * Y + 1.0572252 * Z};
}

void LabImage::Sample(double x, double y, float out[3]) const {
  const double u = std::clamp(x / sx - 0.5, 0.0, w - 1.0), v = std::clamp((box_h - y) / sy - 0.5, 0.0, h - 1.0);
  const int c0 = std::min(static_cast<int>(u), w - 1), r0 = std::min(static_cast<int>(v), h - 1);
  const int c1 = std::min(c0 + 1, w - 1), r1 = std::min(r0 + 1, h - 1);
  const float fu = static_cast<float>(u - c0), fv = static_cast<float>(v - r0);
  const float *a = At(c0, r0), *b = At(c1, r0), *c = At(c0, r1), *d = At(c1, r1);
  for (int k = 0; k < 3; ++k) {
    const float top = a[k] + fu * (b[k] - a[k]), bot = c[k] + fu * (d[k] - c[k]);
    out[k] = top + fv * (bot - top);
  }
}

namespace {

// Bilinear linear-light sample of the photo at pixel coordinates (u, v);
// white outside it (contain's padding is clear glass).
std::array<float, 3> PhotoBilinear(const Photo& p, double u, double v) {
  if (u < 0 || v < 0 || u > p.width || v > p.height) return {1, 1, 1};
  const double x = std::clamp(u - 0.5, 0.0, p.width - 1.0), y = std::clamp(v - 0.5, 0.0, p.height - 1.0);
  const int x0 = static_cast<int>(x), y0 = static_cast<int>(y);
  const int x1 = std::min(x0 + 1, p.width - 1), y1 = std::min(y0 + 1, p.height - 1);
  const double fx = x - x0, fy = y - y0;
  std::array<float, 3> out;
  auto a = p.At(x0, y0), b = p.At(x1, y0), c = p.At(x0, y1), d = p.At(x1, y1);
  for (int k = 0; k < 3; ++k)
    out[k] = static_cast<float>((a[k] * (1 - fx) + b[k] * fx) * (1 - fy) + (c[k] * (1 - fx) + d[k] * fx) * fy);
  return out;
}

}  // namespace

LabImage MakeLabImage(const Photo& photo, const PhotoFrame& fr, double W, double H, double pixels, double pixels_min) {
  const double native = W * std::fabs(fr.ux) * H * std::fabs(fr.vy);
  const double target = std::max(pixels_min, std::min(pixels, native));
  const double s = std::sqrt(W * H / std::max(1.0, target));
  LabImage img;
  img.w = std::max(1, static_cast<int>(std::lround(W / s)));
  img.h = std::max(1, static_cast<int>(std::lround(H / s)));
  img.box_w = W, img.box_h = H;
  img.sx = W / img.w, img.sy = H / img.h;
  img.lab.resize(static_cast<size_t>(img.w) * img.h * 3);
  for (int r = 0; r < img.h; ++r) {
    // Photo pixels whose centres fall in this working pixel's footprint.
    const double va = fr.V(H - r * img.sy), vb = fr.V(H - (r + 1) * img.sy);
    const int y0 = std::max(0, static_cast<int>(std::ceil(std::min(va, vb) - 0.5)));
    const int y1 = std::min(photo.height, static_cast<int>(std::ceil(std::max(va, vb) - 0.5)));
    for (int c = 0; c < img.w; ++c) {
      const double ua = fr.U(c * img.sx), ub = fr.U((c + 1) * img.sx);
      const int x0 = std::max(0, static_cast<int>(std::ceil(std::min(ua, ub) - 0.5)));
      const int x1 = std::min(photo.width, static_cast<int>(std::ceil(std::max(ua, ub) - 0.5)));
      std::array<float, 3> rgb;
      if (x1 > x0 && y1 > y0) {
        double sum[3] = {0, 0, 0};
        for (int y = y0; y < y1; ++y)
          for (int x = x0; x < x1; ++x) {
            auto q = photo.At(x, y);
            for (int k = 0; k < 3; ++k) sum[k] += q[k];
          }
        const double n = static_cast<double>(x1 - x0) * (y1 - y0);
        for (int k = 0; k < 3; ++k) rgb[k] = static_cast<float>(sum[k] / n);
      } else {
        rgb = PhotoBilinear(photo, fr.U(img.X(c)), fr.V(img.Y(r)));
      }
      auto lab = LinearToLab(rgb);
      std::copy(lab.begin(), lab.end(), &img.lab[(static_cast<size_t>(r) * img.w + c) * 3]);
    }
  }
  return img;
}

LabImage Downsample(const LabImage& in) {
  LabImage out;
  out.w = std::max(1, in.w / 2), out.h = std::max(1, in.h / 2);
  out.box_w = in.box_w, out.box_h = in.box_h;
  out.sx = in.box_w / out.w, out.sy = in.box_h / out.h;
  out.lab.assign(static_cast<size_t>(out.w) * out.h * 3, 0);
  for (int r = 0; r < out.h; ++r)
    for (int c = 0; c < out.w; ++c) {
      // Source rows/columns of this pixel (the last takes the odd leftover).
      const int ra = r * in.h / out.h, rb = (r + 1) * in.h / out.h;
      const int ca = c * in.w / out.w, cb = (c + 1) * in.w / out.w;
      float* o = &out.lab[(static_cast<size_t>(r) * out.w + c) * 3];
      for (int y = ra; y < rb; ++y)
        for (int x = ca; x < cb; ++x)
          for (int k = 0; k < 3; ++k) o[k] += in.At(x, y)[k];
      const float n = static_cast<float>((rb - ra) * (cb - ca));
      for (int k = 0; k < 3; ++k) o[k] /= n;
    }
  return out;
}

}  // namespace glassgen
