#!/usr/bin/env bash
# scenes/render.sh SCENE: generate the windows SCENE needs and render it.
#
#   QUALITY=draft|preview|final  preset scenes/quality/<QUALITY>.ini (default preview)
#   SIZE=WxH                     render size (default: the preset's)
#   THREADS=N                    POV-Ray threads (default: every core)
#   BUILD=dir                    build directory holding bin/glassgen (default build)
#   VERBOSE=1                    POV-Ray's own progress (shown anyway on a terminal)
#
# scenes/SCENE.windows holds one `glassgen window` argument list per line
# (# comments and blank lines allowed; arguments are split on blanks, no
# quoting). Each runs with --out BUILD/scenes/SCENE --formats png,inc,json and
# --max-screen-px set from the render size (the larger side), unless the line
# has its own --max-screen-px or --px-per-mm. A line may say
# `--max-screen-px-frac F`: the window covers about F of the image width, so
# the layers get round(F * width) pixels. A window is regenerated only when
# its line, the image size it gets or the glassgen binary changed
# (tl_generate_assets in scripts/tiles_lib.sh, shared with the tiled renders).
#
# POV-Ray runs in BUILD/scenes/SCENE (generated includes and images are
# found in the working directory), with library paths for pov/, scenes/ and
# the standard includes, and renders BUILD/renders/SCENE_QUALITY.png (one file
# per scene and quality, so a draft never replaces a final render); the last
# line names it.
# Exit codes (README): 0 ok, 2 bad input or a missing tool, 3 cannot write,
# 4 POV-Ray failed.
set -euo pipefail
source "$(dirname "${BASH_SOURCE[0]}")/../scripts/tiles_lib.sh"

[ $# = 1 ] || tl_die "SCENE: usage: scenes/render.sh SCENE (one of: $(tl_scenes))"
SCENE=$1 POV="" ASSETS_SET=0 QUALITY=${QUALITY:-preview}
tl_check_scene
build=$(tl_build_dir "${BUILD:-build}")
bin="$build/bin/glassgen"
ini=$(tl_quality_ini "$QUALITY")
[ -n "$ini" ] || tl_die "QUALITY: no preset scenes/quality/$QUALITY.ini"
[ -x "$bin" ] || tl_die "$bin: glassgen is not built (run make scene, or set BUILD)"
command -v povray >/dev/null || tl_die "povray: not installed (make deps-render)"
threads=$(tl_threads "${THREADS:-}")

# Render size: SIZE, else the preset's Width/Height.
if [ -n "${SIZE:-}" ]; then
  tl_parse_size SIZE "$SIZE"
else
  read -r TL_W TL_H < <(tl_ini_size "$ini") || tl_die "SIZE: not given and $ini sets no Width/Height"
fi
width=$TL_W height=$TL_H

out="$build/scenes/$SCENE"
renders="$build/renders"
image="$renders/${SCENE}_$QUALITY.png"
mkdir -p "$out" "$renders" || tl_die "$build: cannot create the scene and render folders" 3
tl_generate_assets "$SCENE" "$width" "$height" "$out" "$bin"

# Render in the output folder; POV-Ray deletes an existing output at start,
# so it renders to a temp name that is moved into place on success.
t0=$(tl_now)
log="$out/$SCENE.log"
tmp="$SCENE.render.png"
render() {
  (cd "$out" && povray "$ini" "+I$POV" "+O$tmp" +W"$width" +H"$height" \
    "+L$TL_REPO/pov" "+L$TL_REPO/scenes" +L/usr/share/povray-3.7/include -D +WT"$threads")
}
# POV-Ray's own progress shows on a terminal (or with VERBOSE=1); the log
# keeps everything for the warning count and the timings either way.
rc=0
if [ -t 2 ] || [ -n "${VERBOSE:-}" ]; then
  echo "render $SCENE: POV-Ray ${width}x${height} $QUALITY, $threads threads (log $log)" >&2
  render 2>&1 | tee "$log" >&2 || rc=${PIPESTATUS[0]}
else
  render >"$log" 2>&1 || rc=$?
fi
if [ "$rc" -ne 0 ] || [ ! -s "$out/$tmp" ]; then
  grep -E 'Error|error|Warning' "$log" | grep -v 'user configuration' >&2 || tail -20 "$log" >&2
  tl_die "$POV: POV-Ray failed (exit $rc, log $log)" 4
fi
mv -f "$out/$tmp" "$image" || tl_die "$image: cannot write" 3
rm -f "$out/$tmp.pov-state"
warnings=$(grep -c 'Warning:' "$log" || true)
[ "$warnings" = 0 ] || grep 'Warning:' "$log" >&2
parse=$(sed -n 's/.*Parse Time:.*(\([0-9.]*\) seconds).*/\1/p' "$log" | head -1)
trace=$(sed -n 's/.*Trace Time:.*(\([0-9.]*\) seconds).*/\1/p' "$log" | head -1)
echo "render $SCENE: ${width}x${height} $QUALITY, $threads threads, parse ${parse:-?} s, trace ${trace:-?} s," \
     "$warnings warnings ($(tl_elapsed "$t0") s) -> $image"
