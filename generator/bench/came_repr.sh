#!/usr/bin/env bash
# generator/bench/came_repr.sh: re-runs the lead came representation
# comparison (glassgen --came-repr mesh2|prism|box) and prints a markdown
# table: POV-Ray parse time, trace time, peak memory, include size.
#
#   BUILD=dir   build directory with bin/glassgen (default build)
#   QUICK=1     a smaller window and image (CI smoke run)
#   CELLS=S     lattice cell size in mm (default 50: ~2000 cells)
#   SIZE=WxH    render size (default 640x480)
#   RUNS=N      renders per representation, best time kept (default 3)
#
# Each representation renders the same scene (window filling the view, a
# light in front and behind, the came's shadows on the glass), same flags,
# 2 threads. Times are POV-Ray's own Parse/Trace Time (wall clock) and the
# CPU seconds of the run; memory is the peak resident size (/usr/bin/time -v).
set -euo pipefail
repo=$(cd "$(dirname "${BASH_SOURCE[0]}")/../.." && pwd)
build=${BUILD:-build}
case "$build" in /*) ;; *) build="$repo/$build" ;; esac
bin="$build/bin/glassgen"
[ -x "$bin" ] || { echo "came_repr.sh: $bin: not built" >&2; exit 1; }
[ -x /usr/bin/time ] || { echo "came_repr.sh: /usr/bin/time missing (apt-get install time)" >&2; exit 1; }
if [ -n "${QUICK:-}" ]; then
  win=800x960 cell=${CELLS:-60} size=${SIZE:-320x240}
else
  win=2000x2400 cell=${CELLS:-50} size=${SIZE:-640x480}
fi
w=${size%x*} h=${size#*x}
runs=${RUNS:-$([ -n "${QUICK:-}" ] && echo 1 || echo 3)}
dir=$(mktemp -d /tmp/came_repr.XXXXXX)
trap 'rm -rf "$dir"' EXIT

cat >"$dir/bench.pov" <<'EOF'
#version 3.7;
global_settings { assumed_gamma 1.0 }
#include "Bench.inc"
camera {
  location <Bench_Width / 2, Bench_Height / 2, -1.25 * Bench_Height>
  look_at <Bench_Width / 2, Bench_Height / 2, 0>
  right x * image_width / image_height angle 45
}
background { rgb 1 }
light_source { <-0.3 * Bench_Width, 1.2 * Bench_Height, -2 * Bench_Height> rgb 0.6 }
light_source { <0.7 * Bench_Width, 1.5 * Bench_Height, 2 * Bench_Height> rgb 1 }
object { Bench }
EOF

cells=""
printf '| representation | parse (s) | trace (s) | CPU (s) | peak memory (MB) | include (KB) | objects |\n'
printf '|---|---|---|---|---|---|---|\n'
for repr in mesh2 meshes prism box; do
  out=$("$bin" window --name Bench --size "$win" --cell "$cell" --seed 1 --formats inc,json \
        --out "$dir" --came-repr "$repr" --threads 1)
  cells=$(sed -n 's/.*: \([0-9]*\) cells.*/\1/p' <<<"$out")
  kb=$(( $(stat -c %s "$dir/Bench.inc") / 1024 ))
  case $repr in
    mesh2) objects="1 mesh2, $(sed -n 's/.*face_indices { \([0-9]*\),.*/\1/p' "$dir/Bench.inc") triangles" ;;
    meshes) objects="$(grep -c "mesh2 {" "$dir/Bench.inc") mesh2" ;;
    prism) objects="$(grep -c 'prism {' "$dir/Bench.inc") prisms" ;;
    box) objects="$(grep -c 'box {' "$dir/Bench.inc") boxes" ;;
  esac
  # Best of RUNS renders (the machine may be shared): wall-clock parse and
  # trace as POV-Ray reports them, and CPU seconds (user + system).
  best_cpu="" parse="" trace="" rss=0
  for ((r = 0; r < runs; ++r)); do
    (cd "$dir" && /usr/bin/time -v povray +Ibench.pov +Obench.png +W"$w" +H"$h" +A0.3 +AM1 -D +WT2 \
        +L/usr/share/povray-3.7/include) >"$dir/log" 2>&1 || { tail "$dir/log" >&2; exit 1; }
    p=$(sed -n 's/.*Parse Time:.*(\([0-9.]*\) seconds).*/\1/p' "$dir/log" | head -1)
    t=$(sed -n 's/.*Trace Time:.*(\([0-9.]*\) seconds).*/\1/p' "$dir/log" | head -1)
    u=$(sed -n 's/.*User time (seconds): \([0-9.]*\)/\1/p' "$dir/log")
    sy=$(sed -n 's/.*System time (seconds): \([0-9.]*\)/\1/p' "$dir/log")
    m=$(sed -n 's/.*Maximum resident set size (kbytes): \([0-9]*\)/\1/p' "$dir/log")
    cpu=$(awk -v a="$u" -v b="$sy" 'BEGIN { printf "%.2f", a + b }')
    if [ -z "$best_cpu" ] || awk -v a="$cpu" -v b="$best_cpu" 'BEGIN { exit !(a < b) }'; then best_cpu=$cpu; fi
    if [ -z "$parse" ] || awk -v a="$p" -v b="$parse" 'BEGIN { exit !(a < b) }'; then parse=$p; fi
    if [ -z "$trace" ] || awk -v a="$t" -v b="$trace" 'BEGIN { exit !(a < b) }'; then trace=$t; fi
    [ "$m" -gt "$rss" ] && rss=$m
  done
  printf '| %s | %s | %s | %s | %d | %d | %s |\n' "$repr" "$parse" "$trace" "$best_cpu" $((rss / 1024)) "$kb" "$objects"
done
printf '\n%s cells, window %s mm, cell %s mm, render %s, +A0.3, 2 threads, best of %s runs, POV-Ray %s.\n' \
  "$cells" "$win" "$cell" "$size" "$runs" "$(povray --version 2>&1 | sed -n 's/^POV-Ray \([0-9.a-z]*\).*/\1/p' | head -1)"
printf 'Look: mesh2 (the default) has the bevelled face with rounding normals and\n'
printf 'clean joints; meshes is the same split per cell; prism has clean joints but a\n'
printf 'flat face; box (one per edge) overlaps at joints and pokes out of the outline.\n'
