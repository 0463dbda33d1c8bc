#!/usr/bin/env bash
# generator/bench/run.sh: `make bench`. Runs every benchmark of glassgen on
# this machine and writes BENCH_OUT/report.md (default BUILD/bench) with
# tables, PNG plots (gnuplot) and the README-ready headline table on top;
# prints the headline table. Builds nothing: `make bench` builds first.
#
#   BUILD=dir      build directory with bin/glassgen, bin/cells_bench, ... (default build)
#   QUICK=1        small sizes only (< 2 minutes; what tests/bench_quick_test runs)
#   BENCH_OUT=dir  where the report, data and plots go (default BUILD/bench)
set -euo pipefail
root=$(cd "$(dirname "${BASH_SOURCE[0]}")/../.." && pwd)
build=${BUILD:-build}
[ -n "$build" ] || build=build
case "$build" in /*) ;; *) build="$root/$build" ;; esac
out=${BENCH_OUT:-$build/bench}
quick=()
case "${QUICK:-}" in ""|0|no|false) ;; *) quick=(--quick) ;; esac
for tool in python3 gnuplot povray /usr/bin/time; do
  command -v "$tool" >/dev/null || { echo "glassgen: $tool: not installed (make deps-bench)" >&2; exit 2; }
done
for b in glassgen cells_bench lead_width cgal_minimal; do
  [ -x "$build/bin/$b" ] || { echo "glassgen: $build/bin/$b: not built (make bench, or set BUILD)" >&2; exit 2; }
done
exec python3 "$root/generator/bench/report.py" --root "$root" --build "$build" --out "$out" "${quick[@]}"
