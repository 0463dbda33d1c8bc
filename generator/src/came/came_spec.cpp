// Joining and came style names (came_spec.h).
#include "came/came_spec.h"

namespace glassgen {

std::optional<Joining> ParseJoining(const std::string& s) {
  if (s == "lead") return Joining::Lead;
  if (s == "foil") return Joining::Foil;
  return std::nullopt;
}

std::string ToString(Joining j) { return j == Joining::Foil ? "foil" : "lead"; }

std::optional<CameStyle> ParseCameStyle(const std::string& s) {
  if (s == "geometry") return CameStyle::Geometry;
  if (s == "painted") return CameStyle::Painted;
  if (s == "none") return CameStyle::None;
  return std::nullopt;
}

std::string ToString(CameStyle s) {
  switch (s) {
    case CameStyle::Geometry: return "geometry";
    case CameStyle::Painted: return "painted";
    case CameStyle::None: break;
  }
  return "none";
}

}  // namespace glassgen
