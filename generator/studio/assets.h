// Files the studio serves or renders with, embedded into the binary at build
// time (embed.cmake): the page, and the scene and POV-Ray library a render
// needs, so the server reads nothing from the source tree.
#pragma once
#include <cstddef>
#include <string>
#include <vector>

namespace glassgen::studio {

struct Asset {
  const char* name;
  const unsigned char* data;
  size_t size;
};

std::vector<const Asset*> AllAssets();

// nullptr when there is no asset of that name.
const Asset* FindAsset(const std::string& name);

inline std::string AssetText(const Asset& a) { return std::string(reinterpret_cast<const char*>(a.data), a.size); }

}  // namespace glassgen::studio
