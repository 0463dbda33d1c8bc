#include "util/parse.h"

#include <cerrno>
#include <cmath>
#include <cstdlib>
#include <sstream>

#include "util/error.h"

namespace glassgen {

namespace {
std::string Fmt(double v) {
  std::ostringstream os;
  os << v;
  return os.str();
}

// Plain decimal notation only: no spaces, hex floats, "nan" or "inf".
bool LooksDecimal(const std::string& s, bool allow_fraction) {
  for (char c : s) {
    bool ok = (c >= '0' && c <= '9') || c == '+' || c == '-' ||
              (allow_fraction && (c == '.' || c == 'e' || c == 'E'));
    if (!ok) return false;
  }
  return true;
}

}  // namespace

double ParseDouble(const std::string& flag, const std::string& s) {
  if (s.empty()) throw InputError(flag + ": empty value, expected a number");
  if (s.size() > 64) throw InputError(flag + ": value too long to be a number");
  if (s.find_first_of("nNiI") != std::string::npos) throw InputError(flag + ": '" + s + "' is not a finite number");
  if (!LooksDecimal(s, true)) throw InputError(flag + ": '" + s + "' is not a number");
  errno = 0;
  char* end = nullptr;
  double v = std::strtod(s.c_str(), &end);
  if (end != s.c_str() + s.size()) throw InputError(flag + ": '" + s + "' is not a number");
  if (!std::isfinite(v) || errno == ERANGE) throw InputError(flag + ": '" + s + "' is not a finite number");
  if (s.find_first_of("nNiI") != std::string::npos) throw InputError(flag + ": '" + s + "' is not a finite number");
  return v;
}

int64_t ParseInt(const std::string& flag, const std::string& s) {
  if (s.empty()) throw InputError(flag + ": empty value, expected an integer");
  if (s.size() > 64 || !LooksDecimal(s, false)) throw InputError(flag + ": '" + (s.size() > 64 ? s.substr(0, 64) + "..." : s) + "' is not an integer");
  errno = 0;
  char* end = nullptr;
  long long v = std::strtoll(s.c_str(), &end, 10);
  if (end != s.c_str() + s.size()) throw InputError(flag + ": '" + s + "' is not an integer");
  if (errno == ERANGE) throw InputError(flag + ": '" + s + "' is out of range");
  return v;
}

std::pair<double, double> ParsePair(const std::string& flag, const std::string& s, char sep, bool single_ok) {
  auto pos = s.find(sep);
  if (pos == std::string::npos) {
    if (!single_ok) throw InputError(flag + ": '" + s + "' must look like A" + sep + "B");
    double v = ParseDouble(flag, s);
    return {v, v};
  }
  if (s.find(sep, pos + 1) != std::string::npos) throw InputError(flag + ": '" + s + "' has more than two parts");
  return {ParseDouble(flag, s.substr(0, pos)), ParseDouble(flag, s.substr(pos + 1))};
}

void CheckPositive(const std::string& flag, double v, double max) {
  if (!(v > 0)) throw InputError(flag + ": must be positive (got " + Fmt(v) + ")");
  if (v > max) throw InputError(flag + ": " + Fmt(v) + " is too large (at most " + Fmt(max) + ")");
}

void CheckRange(const std::string& flag, double v, double lo, double hi) {
  if (!(v >= lo && v <= hi))
    throw InputError(flag + ": must be in [" + Fmt(lo) + ", " + Fmt(hi) + "] (got " + Fmt(v) + ")");
}

}  // namespace glassgen
