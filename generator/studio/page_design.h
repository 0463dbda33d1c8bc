// A design as the page sends it, turned into `glassgen window` arguments.
//
// The page's design is a JSON object whose keys are window flags without
// their dashes ({"size": "420x600", "cell": 40, "jitter": 0.85, ...}), plus
// "overrides" ([{"piece": N, "glass": "R2"}]) and "photo" (true: the tab's
// uploaded picture). Only the flags listed in design.cpp are taken: none
// names a file (--palette only by a built-in name), so no client ever gives
// the server a path. Values are handed to the command line as text, so a
// bad value gets the command line's own message naming the flag.
#pragma once
#include <stdexcept>
#include <string>
#include <vector>

namespace glassgen::studio {

// The window arguments of `design_json` (without --out and --formats).
// `photo_path` is the tab's uploaded picture ("" when none). Throws
// DesignError with one line naming the flag or field.
std::vector<std::string> DesignToArgs(const std::string& design_json, const std::string& photo_path);

// The design of a NAME.json that glassgen wrote ("args" and "overrides"),
// as the page's design object. Throws DesignError.
std::string DesignFromLayoutJson(const std::string& layout_json);

struct DesignError : std::runtime_error {
  using std::runtime_error::runtime_error;
};

}  // namespace glassgen::studio
