// `glassgen window --catalog/--grain` end to end: a bad catalogue gets one
// message with its line, exit 2 and no files; with a catalogue every
// piece's colour snaps to its nearest glass (the colour it had without
// one); NAME.json lists the glasses and each cell's grain; NAME.inc
// carries the glass of each piece.
#include <gtest/gtest.h>

#include <nlohmann/json.hpp>

#include <cmath>
#include <filesystem>
#include <map>
#include <set>
#include <vector>

#include "glass/catalog.h"
#include "support/support.h"

namespace {

namespace fs = std::filesystem;
const std::string kBin = GLASSGEN_BIN;
const std::string kWindow = " window -q --name Gw --size 300x240 --cell 40 --seed 8 --came-style painted ";

nlohmann::json Json(const std::string& path) { return nlohmann::json::parse(glassgen_test::Slurp(path)); }

TEST(GlassCli, BadCatalogueOneMessageExit2NothingWritten) {
  glassgen_test::Scratch s("glass_cli_bad");
  const std::string cat = s.path() + "/bad.csv";
  ASSERT_TRUE(glassgen_test::WriteFile(cat, "code,name,type,color\nA1,amber,cathedral,#c47a19\nA1,again,cathedral,#c47a1a\n"));
  const auto r = glassgen_test::Shell(kBin + kWindow + "--catalog '" + cat + "' --formats json,inc,svg --out '" + s.path() +
                                      "/out' 2>&1");
  EXPECT_EQ(r.code, 2) << r.out;
  EXPECT_EQ(r.out, "glassgen: " + cat + ": line 3: duplicate code A1\n");
  EXPECT_FALSE(fs::exists(s.path() + "/out")) << "nothing written";
  const auto missing = glassgen_test::Shell(kBin + kWindow + "--catalog '" + s.path() + "/none.csv' --out '" + s.path() +
                                            "/out' 2>&1");
  EXPECT_EQ(missing.code, 2);
  EXPECT_NE(missing.out.find("--catalog: cannot read"), std::string::npos) << missing.out;
  const auto palette = glassgen_test::Shell(kBin + kWindow + "--palette catalog --out '" + s.path() + "/out' 2>&1");
  EXPECT_EQ(palette.code, 2);
  EXPECT_NE(palette.out.find("--palette: catalog needs --catalog"), std::string::npos) << palette.out;
}

TEST(GlassCli, PiecesSnapToTheNearestCatalogueGlass) {
  glassgen_test::Scratch s("glass_cli_snap");
  ASSERT_EQ(glassgen_test::Shell(kBin + kWindow + "--out '" + s.path() + "/plain'").code, 0);
  ASSERT_EQ(glassgen_test::Shell(kBin + kWindow + "--catalog builtin --formats json,inc --out '" + s.path() + "/cat'").code, 0);
  const auto plain = Json(s.path() + "/plain/Gw.json"), cat = Json(s.path() + "/cat/Gw.json");
  const glassgen::Catalog builtin = glassgen::BuiltinCatalog();
  std::map<std::string, std::string> listed;  // code -> colour in "glasses"
  for (const auto& g : cat.at("glasses")) listed[g.at("code")] = g.at("color");
  ASSERT_EQ(plain.at("cells").size(), cat.at("cells").size());
  std::set<std::string> used;
  for (size_t k = 0; k < cat.at("cells").size(); ++k) {
    const auto& was = plain.at("cells")[k];
    const auto& now = cat.at("cells")[k];
    const uint32_t colour = static_cast<uint32_t>(std::stoul(was.at("color").get<std::string>().substr(1), nullptr, 16));
    const auto& want = builtin.glasses[static_cast<size_t>(glassgen::NearestGlass(builtin, colour))];
    EXPECT_EQ(now.at("code"), want.code) << "cell " << k;
    ASSERT_TRUE(listed.count(now.at("code"))) << "cell " << k << "'s glass is listed";
    EXPECT_EQ(now.at("color"), listed[now.at("code")]) << "a piece is its glass's colour";
    used.insert(now.at("code"));
  }
  EXPECT_EQ(used.size(), listed.size()) << "the glasses listed are the glasses used";
  // NAME_glass.inc: one glass index per piece into the catalogue's tables; NAME.inc its macros.
  const std::string data = glassgen_test::Slurp(s.path() + "/cat/Gw_glass.inc");
  EXPECT_NE(data.find("#declare Gw_Glass_Count = " + std::to_string(builtin.glasses.size()) + ";"), std::string::npos);
  const std::string inc = glassgen_test::Slurp(s.path() + "/cat/Gw.inc");
  EXPECT_NE(inc.find("#include \"Gw_glass.inc\""), std::string::npos);
  EXPECT_NE(inc.find("#macro Gw_Real()"), std::string::npos);
}

TEST(GlassCli, GrainIsTheFlagOrEachPiecesLongestDirection) {
  glassgen_test::Scratch s("glass_cli_grain");
  ASSERT_EQ(glassgen_test::Shell(kBin + kWindow + "--grain 200 --out '" + s.path() + "/fixed'").code, 0);
  const auto fixed = Json(s.path() + "/fixed/Gw.json");
  ASSERT_GT(fixed.at("cells").size(), 20u);
  for (const auto& c : fixed.at("cells")) EXPECT_EQ(c.at("grain").get<double>(), 20);
  ASSERT_EQ(glassgen_test::Shell(kBin + kWindow + "--out '" + s.path() + "/auto'").code, 0);
  int checked = 0;
  const auto automatic = Json(s.path() + "/auto/Gw.json");
  for (const auto& c : automatic.at("cells")) {
    // Reference: the major axis of the covariance of points on a 0.25 mm
    // grid inside the (convex) piece, where it is well defined.
    const auto& p = c.at("polygon");
    std::vector<std::pair<double, double>> v;
    double x0 = 1e300, x1 = -1e300, y0 = 1e300, y1 = -1e300;
    for (const auto& q : p) {
      v.push_back({q[0].get<double>(), q[1].get<double>()});
      x0 = std::min(x0, v.back().first), x1 = std::max(x1, v.back().first);
      y0 = std::min(y0, v.back().second), y1 = std::max(y1, v.back().second);
    }
    double n = 0, sx = 0, sy = 0, sxx = 0, syy = 0, sxy = 0;
    for (double y = y0 + 0.125; y < y1; y += 0.25)
      for (double x = x0 + 0.125; x < x1; x += 0.25) {
        bool inside = true;
        for (size_t k = 0; k < v.size() && inside; ++k) {
          const auto [ax, ay] = v[k];
          const auto [bx, by] = v[(k + 1) % v.size()];
          inside = (bx - ax) * (y - ay) - (by - ay) * (x - ax) >= 0;
        }
        if (inside) n += 1, sx += x, sy += y, sxx += x * x, syy += y * y, sxy += x * y;
      }
    const double mxx = sxx / n - sx * sx / n / n, myy = syy / n - sy * sy / n / n, mxy = sxy / n - sx * sy / n / n;
    const double spread = std::hypot(mxx - myy, 2 * mxy);
    if (spread < 0.3 * (mxx + myy)) continue;  // nearly round: the axis is ill defined
    double best_deg = 0.5 * std::atan2(2 * mxy, mxx - myy) * 180 / M_PI;
    if (best_deg < 0) best_deg += 180;
    const double g = c.at("grain").get<double>();
    double diff = std::fmod(std::fabs(g - best_deg), 180.0);
    diff = std::min(diff, 180 - diff);
    EXPECT_LT(diff, 2) << "cell " << c.at("id") << " grain " << g << " sampled axis " << best_deg;
    ++checked;
  }
  EXPECT_GE(checked, 3);
}

TEST(GlassCli, BadGrainIsRefused) {
  const auto r = glassgen_test::Shell(kBin + kWindow + "--grain north --formats none 2>&1");
  EXPECT_EQ(r.code, 2);
  EXPECT_NE(r.out.find("--grain"), std::string::npos) << r.out;
}

}  // namespace
