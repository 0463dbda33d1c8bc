// A small streaming JSON writer: fast for millions of cells, numbers in the
// shortest form that reads back to the same double (std::to_chars).
#pragma once
#include <charconv>
#include <cstdint>
#include <ostream>
#include <string>

#include "util/format.h"

namespace glassgen {

class JsonWriter {
 public:
  // With a sink, Spill() hands the text written so far to it once there is a
  // megabyte of it, so a layout of millions of cells never sits in memory
  // whole; Flush() hands over the rest. Without one, str() holds it all.
  JsonWriter() = default;
  explicit JsonWriter(std::ostream* sink) : sink_(sink) {}
  std::string& str() { return out_; }
  void Spill() {
    if (sink_ && out_.size() >= (1u << 20)) Flush();
  }
  void Flush() {
    if (!sink_) return;
    sink_->write(out_.data(), static_cast<std::streamsize>(out_.size()));
    out_.clear();
  }

  JsonWriter& Raw(const std::string& s) { out_ += s; return *this; }
  JsonWriter& Number(double v) {
    AppendShortest(out_, v);
    return *this;
  }
  JsonWriter& Int(int64_t v) {
    char buf[24];
    auto r = std::to_chars(buf, buf + sizeof buf, v);
    out_.append(buf, r.ptr);
    return *this;
  }
  JsonWriter& String(const std::string& s) {
    out_ += '"';
    for (char c : s) {
      switch (c) {
        case '"': out_ += "\\\""; break;
        case '\\': out_ += "\\\\"; break;
        case '\n': out_ += "\\n"; break;
        case '\t': out_ += "\\t"; break;
        default:
          if (static_cast<unsigned char>(c) < 0x20) {
            char buf[8];
            std::snprintf(buf, sizeof buf, "\\u%04x", c);
            out_ += buf;
          } else {
            out_ += c;
          }
      }
    }
    out_ += '"';
    return *this;
  }
  // "key": (with a leading comma when `comma`).
  JsonWriter& Key(const char* key, bool comma = true) {
    if (comma) out_ += ", ";
    out_ += '"';
    out_ += key;
    out_ += "\": ";
    return *this;
  }
  JsonWriter& Point(double x, double y) {
    out_ += '[';
    Number(x);
    out_ += ", ";
    Number(y);
    out_ += ']';
    return *this;
  }

 private:
  std::string out_;
  std::ostream* sink_ = nullptr;
};

}  // namespace glassgen
