// The local model of the nudge (design/nudge.h): the cells of a flagged
// site's neighbourhood computed from nearby sites alone, each cell's
// violation of the cutting limits, and a neighbourhood that keeps both for
// the current sites so that a move of one site recomputes only the cells it
// can change.
#pragma once
#include <vector>

#include "geom/outline.h"
#include "design/nudge.h"

namespace glassgen {
namespace nudge {

// What every local evaluation of one nudge shares.
struct Frame {
  const Outline& outline;
  const Polygon& inner;  // the outline inside the border came
  const NudgeOptions& o;
};

// The outline inset by half the border came (the outline when that is empty).
Polygon InnerOutline(const Outline& outline, const NudgeOptions& o);

// Site c's cell among the candidates `cand`, clipped to the outline, in the
// metric of NudgeOptions::axis_scale; labels: the site across each edge, or
// -1 - e for outline edge e. `raw`: the cell before short edges are merged;
// `active`: the candidates whose bisectors cut it.
// `first`: candidates to take first (the result is the same cell).
LabeledPolygon NearCell(const Frame& f, const std::vector<Vec2>& sites, int c, const std::vector<int>& cand,
                        Polygon* raw = nullptr, std::vector<int>* active = nullptr,
                        const std::vector<int>* first = nullptr);

// The violation of one cell: its glass template and its lead edges (nudge.h).
double CellViolation(const Frame& f, const LabeledPolygon& cell);

// The cells `cells` (candidates `cand`) of one neighbourhood with their
// violations, for the sites they were last computed from.
class Hood {
 public:
  Hood(const Frame& f, std::vector<int> cells, std::vector<int> cand);
  const std::vector<int>& cells() const { return cells_; }
  const std::vector<int>& cand() const { return cand_; }
  // The summed violation of the kept cells.
  double Total() const { return total_; }
  // Recomputes every cell from `sites` and keeps the result.
  double Refresh(const std::vector<Vec2>& sites);
  // The summed violation were site m at `to` (nothing kept): only the cells
  // that m's bisector can change are recomputed, the others' values reused.
  double With(std::vector<Vec2>& sites, int m, Vec2 to) const;

 private:
  struct Cell {
    Polygon raw;
    std::vector<int> active;
    double value = 0;
    bool done = false;  // computed once: `active` says where to start
  };
  // Whether site m at `to` can change kept cell i.
  bool Touches(const std::vector<Vec2>& sites, size_t i, int m, Vec2 to) const;
  // Cell i for `sites`, the bisectors that bounded it last time first.
  LabeledPolygon Build(const std::vector<Vec2>& sites, size_t i, Polygon* raw, std::vector<int>* active) const;

  const Frame& f_;
  std::vector<int> cells_, cand_;
  std::vector<Cell> kept_;
  double total_ = 0;
};

}  // namespace nudge
}  // namespace glassgen
