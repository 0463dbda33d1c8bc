// Libraries of glassgen opened on first use (dlopen), so that a run loads
// only the shared libraries it needs: libglassgen_image.so (OpenImageIO,
// image/image_io.h) and libglassgen_pdf.so (cairo, export/pdf.h).
//
// A plugin exports `const T* SYMBOL()`, a table of functions whose first
// member is an int version; it is found as $ENV_VAR, else next to
// /proc/self/exe, else in ../lib/glassgen/ from it. A missing or mismatched
// library is an error message naming it and every place tried, not a crash.
#pragma once
#include <string>

namespace glassgen {

// The directory of the running binary ("." when /proc/self/exe is unreadable).
std::string ExeDir();

// The plugin's table, or nullptr and in *error what each place tried said.
const void* OpenPlugin(const char* lib_name, const char* env_var, const char* symbol, int version,
                       std::string* error);

// A plugin's table and why it is missing, for a function-local static const
// (opened once per process; the table never changes after).
template <class Api>
struct Plugin {
  std::string error;  // when api is null: what each place tried said (declared first: api's initialiser sets it)
  const Api* api = nullptr;
  Plugin(const char* lib_name, const char* env_var, const char* symbol, int version)
      : api(static_cast<const Api*>(OpenPlugin(lib_name, env_var, symbol, version, &error))) {}
};

}  // namespace glassgen
