#!/usr/bin/env bash
# scenes/render.sh SCENE: generate the windows SCENE needs and render it.
#
#   QUALITY=draft|preview|final  preset scenes/quality/<QUALITY>.ini (default preview)
#   SIZE=WxH                     render size (default: the preset's)
#   BUILD=dir                    build directory holding bin/glassgen (default build)
#
# scenes/SCENE.windows holds one `glassgen window` argument list per line
# (# comments and blank lines allowed; arguments are split on blanks, no
# quoting). Each runs with --out BUILD/scenes/SCENE --formats png,inc,json and
# --max-screen-px set from the render size (the larger side), unless the line
# has its own --max-screen-px or --px-per-mm. A line may say
# `--max-screen-px-frac F`: the window covers about F of the image width, so
# the layers get round(F * width) pixels. A window is regenerated only when
# its line, the image size it gets or the glassgen binary changed.
#
# POV-Ray runs in BUILD/scenes/SCENE (generated includes and images are
# found in the working directory), with library paths for pov/, scenes/ and
# the standard includes, and renders BUILD/renders/SCENE.png.
set -euo pipefail

scene=${1:?usage: scenes/render.sh SCENE (pane, church, turtle)}
repo=$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)
quality=${QUALITY:-preview}
build=${BUILD:-build}
[ -n "$build" ] || build=build
case "$build" in /*) ;; *) build="$repo/$build" ;; esac
bin="$build/bin/glassgen"
ini="$repo/scenes/quality/$quality.ini"
pov="$repo/scenes/$scene.pov"
out="$build/scenes/$scene"
renders="$build/renders"

die() { echo "render.sh: $*" >&2; exit 1; }
[ -f "$pov" ] || die "$pov: no such scene"
[ -f "$ini" ] || die "QUALITY=$quality: no preset $ini (draft, preview, final)"
[ -x "$bin" ] || die "$bin: not built (run make build, or set BUILD)"
command -v povray >/dev/null || die "povray: not installed (make deps)"

# Render size: SIZE, else the preset's Width/Height.
if [ -n "${SIZE:-}" ]; then
  [[ "$SIZE" =~ ^([0-9]+)x([0-9]+)$ ]] || die "SIZE=$SIZE: must look like WxH, e.g. 640x480"
  width=${BASH_REMATCH[1]} height=${BASH_REMATCH[2]}
  [ "$width" -gt 0 ] && [ "$height" -gt 0 ] || die "SIZE=$SIZE: must be positive"
else
  width=$(sed -n 's/^Width=\([0-9]*\).*/\1/p' "$ini")
  height=$(sed -n 's/^Height=\([0-9]*\).*/\1/p' "$ini")
fi

now() { date +%s.%N; }
elapsed() { awk -v a="$1" -v b="$(now)" 'BEGIN { printf "%.2f", b - a }'; }

mkdir -p "$out/.stamps" "$renders"

# The windows: one implementation of the .windows rules (above), shared with
# the tiled and animated renders (scripts/render_tiles.sh, animate.sh).
source "$repo/scripts/tiles_lib.sh"
tl_generate_assets "$scene" "$width" "$height" "$out" "$bin"

# Render in the output folder; POV-Ray deletes an existing output at start,
# so it renders to a temp name that is moved into place on success.
t0=$(now)
log="$out/$scene.log"
tmp="$scene.render.png"
threads=$(nproc 2>/dev/null || echo 2)
render() {
  (cd "$out" && povray "$ini" "+I$pov" "+O$tmp" +W"$width" +H"$height" \
    "+L$repo/pov" "+L$repo/scenes" +L/usr/share/povray-3.7/include -D +WT"$threads")
}
set +e
# POV-Ray's own progress shows on a terminal (or with VERBOSE=1); the log
# keeps everything for the warning count and the timings either way.
if [ -t 2 ] || [ -n "${VERBOSE:-}" ]; then
  echo "render $scene: POV-Ray ${width}x${height} $quality (log $log)" >&2
  render 2>&1 | tee "$log" >&2
  rc=${PIPESTATUS[0]}
else
  render >"$log" 2>&1
  rc=$?
fi
set -e
if [ $rc -ne 0 ] || [ ! -s "$out/$tmp" ]; then
  grep -E 'Error|error|Warning' "$log" | grep -v 'user configuration' >&2 || tail -20 "$log" >&2
  die "povray failed on $pov (exit $rc, log $log)"
fi
mv -f "$out/$tmp" "$renders/$scene.png"
rm -f "$out/$tmp.pov-state"
warnings=$(grep -c 'Warning:' "$log" || true)
[ "$warnings" = 0 ] || grep 'Warning:' "$log" >&2
parse=$(sed -n 's/.*Parse Time:.*(\([0-9.]*\) seconds).*/\1/p' "$log" | head -1)
trace=$(sed -n 's/.*Trace Time:.*(\([0-9.]*\) seconds).*/\1/p' "$log" | head -1)
echo "render $scene: ${width}x${height} $quality, parse ${parse:-?} s, trace ${trace:-?} s, $warnings warnings ($(elapsed "$t0") s) -> $renders/$scene.png"
