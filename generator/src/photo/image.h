// A photograph as the site placement and the colour stage see it: read
// through OpenImageIO (any format it reads; 8/16-bit or float, grey, RGB,
// alpha), framed onto the window's bounding box (--fit, --focus) and
// resampled into a working raster in CIELAB (D65).
//
// Contract:
//   - Pixels are decoded to linear light: integer formats and files without
//     a colour-space tag are sRGB-encoded; "Linear"/"scene_linear" files are
//     taken as they are. Grey files give R = G = B. Alpha is composited over
//     white: a transparent pixel is clear glass.
//   - Framing maps the window's bounding box [0, W] x [0, H] mm (y up) to
//     photo pixel coordinates (u right, v down, pixel k covers [k, k + 1)):
//       cover    keep the aspect, scale so the photo covers the box, crop;
//       contain  keep the aspect, scale so the photo fits inside the box;
//                the rest of the box is clear glass (white);
//       stretch  the photo's corners on the box's corners.
//     --focus X,Y (photo fractions, 0,0 the top-left, default 0.5,0.5) says
//     which point of the photo stays put when cropping or padding: the crop
//     slides so that X,Y of the spare width/height lies left/above.
//   - Refused before reading (InputError naming the flag): missing or
//     unreadable files, zero-size images, images over 256 megapixels.
#pragma once
#include <array>
#include <cstdint>
#include <string>
#include <vector>

namespace glassgen {

struct Photo {
  int width = 0, height = 0;
  std::vector<float> rgb;  // linear light, alpha composited over white, row 0 at the top
  std::array<float, 3> At(int x, int y) const {
    const float* p = &rgb[(static_cast<size_t>(y) * width + x) * 3];
    return {p[0], p[1], p[2]};
  }
};

constexpr double kMaxPhotoMegapixels = 256;

// Checks the header (exists, readable, size) without reading pixels.
void CheckPhotoFile(const std::string& flag, const std::string& path);
Photo ReadPhoto(const std::string& flag, const std::string& path);

enum class Fit { Cover, Contain, Stretch };

struct Framing {
  Fit fit = Fit::Cover;
  double focus_x = 0.5, focus_y = 0.5;
};

// Parses "cover|contain|stretch" and "X,Y"; throws InputError naming the flag.
Fit ParseFit(const std::string& s);
void ParseFocus(const std::string& s, double* x, double* y);

// Window mm (y up) -> photo pixel coordinates: u = ux * x + u0, v = vy * y + v0.
struct PhotoFrame {
  double ux = 1, u0 = 0, vy = -1, v0 = 0;
  int width = 0, height = 0;  // the photo's
  double U(double x) const { return ux * x + u0; }
  double V(double y) const { return vy * y + v0; }
};
PhotoFrame MakeFrame(int photo_w, int photo_h, double box_w, double box_h, const Framing& framing);

// CIELAB (D65, L in [0, 100]) of a linear RGB colour, and back.
std::array<float, 3> LinearToLab(const std::array<float, 3>& rgb);
std::array<double, 3> LabToLinear(const std::array<double, 3>& lab);

// A CIELAB raster over the window's bounding box: pixel (c, r) covers
// x in [c, c + 1) * sx, y in (H - (r + 1) sy, H - r sy], row 0 at the top.
struct LabImage {
  int w = 0, h = 0;
  double box_w = 0, box_h = 0;  // mm
  double sx = 1, sy = 1;        // mm per pixel
  std::vector<float> lab;       // 3 per pixel
  const float* At(int c, int r) const { return &lab[(static_cast<size_t>(r) * w + c) * 3]; }
  // Pixel centre in window mm.
  double X(int c) const { return (c + 0.5) * sx; }
  double Y(int r) const { return box_h - (r + 0.5) * sy; }
  // Bilinear sample at window mm (clamped to the raster).
  void Sample(double x, double y, float out[3]) const;
};

// The photo framed onto a box_w x box_h mm box and box-filtered (in linear
// light) to about `pixels` working pixels (square-ish), at most the photo's
// own resolution over the box unless `pixels_min` asks for more (a tiny
// photo is upsampled bilinearly so the geometry still has room).
LabImage MakeLabImage(const Photo& photo, const PhotoFrame& frame, double box_w, double box_h, double pixels,
                      double pixels_min);

// Halves the resolution (2x2 means in Lab; odd edges keep one pixel).
LabImage Downsample(const LabImage& img);

}  // namespace glassgen
