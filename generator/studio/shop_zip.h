// One zip of a window's files for the shop, written with libzip.
#pragma once
#include <map>
#include <string>

namespace glassgen::studio {

// A deflated zip holding `files` by name, with one fixed timestamp so the
// same files give the same bytes. Throws std::runtime_error when libzip fails.
std::string ZipFiles(const std::map<std::string, std::string>& files);

}  // namespace glassgen::studio
