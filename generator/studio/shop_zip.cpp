// One zip of a window's files (zip.h), built in memory with libzip.
#include "shop_zip.h"

#include <stdexcept>
#include <zip.h>

namespace glassgen::studio {
namespace {

// 2000-01-01 00:00 UTC: any fixed time; the files have none of their own.
constexpr time_t kFixedTime = 946684800;

std::string ErrorOf(zip_error_t* e) {
  std::string s = zip_error_strerror(e);
  zip_error_fini(e);
  return s;
}

}  // namespace

std::string ZipFiles(const std::map<std::string, std::string>& files) {
  zip_error_t error;
  zip_error_init(&error);
  zip_source_t* buffer = zip_source_buffer_create(nullptr, 0, 0, &error);
  if (!buffer) throw std::runtime_error("zip: " + ErrorOf(&error));
  zip_source_keep(buffer);  // read back after zip_close
  zip_t* archive = zip_open_from_source(buffer, ZIP_TRUNCATE, &error);
  if (!archive) {
    zip_source_free(buffer);
    throw std::runtime_error("zip: " + ErrorOf(&error));
  }
  for (const auto& [name, bytes] : files) {
    zip_source_t* s = zip_source_buffer(archive, bytes.data(), bytes.size(), 0);
    const zip_int64_t k = s ? zip_file_add(archive, name.c_str(), s, ZIP_FL_ENC_UTF_8) : -1;
    if (k < 0) {
      if (s) zip_source_free(s);
      const std::string why = zip_strerror(archive);
      zip_discard(archive);
      zip_source_free(buffer);
      throw std::runtime_error("zip: " + name + ": " + why);
    }
    zip_file_set_mtime(archive, static_cast<zip_uint64_t>(k), kFixedTime, 0);
  }
  if (zip_close(archive) != 0) {
    const std::string why = zip_strerror(archive);
    zip_discard(archive);
    zip_source_free(buffer);
    throw std::runtime_error("zip: " + why);
  }
  std::string out;
  zip_stat_t st;
  if (zip_source_stat(buffer, &st) == 0 && zip_source_open(buffer) == 0) {
    out.resize(static_cast<size_t>(st.size));
    const zip_int64_t n = zip_source_read(buffer, out.data(), st.size);
    zip_source_close(buffer);
    if (n != static_cast<zip_int64_t>(st.size)) out.clear();
  }
  zip_source_free(buffer);
  if (out.empty()) throw std::runtime_error("zip: cannot read the archive back");
  return out;
}

}  // namespace glassgen::studio
