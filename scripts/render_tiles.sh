#!/usr/bin/env bash
# render_tiles.sh: renders one POV-Ray image as CxR tiles (+SC/+EC/+SR/+ER
# partial renders) through GNU parallel (here, or over ssh with --hosts) or
# as a Slurm job array, and stitches them (bin/stitch: PNG on libpng, other formats with OpenImageIO)
# into one image of the same size, format and metadata as a single render.
#
#   scripts/render_tiles.sh [options] SCENE        scenes/SCENE.pov
#   scripts/render_tiles.sh [options] --pov FILE   any scene file
#
# Without radiosity the stitched image equals the single render pixel for
# pixel (tile edges sit on POV-Ray's 32-pixel render block grid, which
# anti-aliasing method 1 needs; jitter +J is random and never repeats).
# With radiosity (detected by a 2x2-pixel probe render), a pretrace pass
# over the whole frame (no anti-aliasing) saves the samples with +RFO, and
# every tile loads them with +RFI, so all tiles share one sample set.
# Generated includes and image maps are made once (glassgen window for every
# line of scenes/SCENE.windows, sized for the whole image) and shipped with
# the job: copied into the job folder, sent to ssh hosts once as a parallel
# --basefile, read from the shared job folder by Slurm tasks.
# A failed tile is retried by the engine (parallel --retries, Slurm
# requeue); finished tiles are kept and not rendered again by a re-run with
# the same settings (a changed scene, asset or setting starts afresh); a
# tile still missing at the end fails the stitch, which names it.
#
# Options (defaults in brackets; the Makefile passes its variables):
#   --quality Q      draft|preview|final: scenes/quality/Q.ini [preview]
#   --ini FILE       POV-Ray ini to use instead of the quality preset
#   --size WxH       image size [from the ini]
#   --tiles CxR      columns x rows of tiles [2x2]
#   --engine E       parallel | slurm [parallel]
#   --hosts LIST     ssh logins for parallel --sshlogin, "h1,h2" or "4/h1"; [this machine]
#   --ssh CMD        ssh command for parallel --ssh (e.g. "ssh -F cfg") [ssh]
#   --remote-dir D   work folder on ssh hosts, relative to their home [glassgen-tiles/<job>]
#   --jobs N         tiles at a time per host [one per core]
#   --threads N      POV-Ray threads per tile (+WT) and for the pretrace [1 per tile;
#                    the pretrace, which runs alone, every core] (Makefile: THREADS)
#   --retries N      attempts per tile [3]
#   --radiosity M    auto | on | off: shared pretrace pass (+RFO/+RFI); off: each
#                    tile runs its own pretrace (seams) [auto]
#   --pov FILE       scene file instead of scenes/SCENE.pov
#   --assets DIR     folder of includes/images to ship [generated for SCENE; FILE's folder with --pov]
#   --povray-opts S  extra POV-Ray switches, space separated (e.g. "+A0.3 +AM2")
#   --out FILE       stitched image [BUILD/renders/SCENE_QUALITY_tiled.png]; also with --stage stitch
#   --jobdir DIR     job folder [BUILD/tiles/SCENE-WxH-CxR-Q]
#   --build DIR      build folder (bin/glassgen, bin/stitch) [build]
#   --wait           Slurm: wait for the job to end (sbatch --wait on its last step)
#   --dry-run        prepare the job folder (and Slurm script) but do not render
#   --stage S        pretrace | stitch: one step of an existing --jobdir (Slurm jobs use this)
#   -q               quiet
# Output: the stitched image; JOBDIR/timing.txt with the measured times; a
# summary line on stderr.
# Exit codes (README): 0 ok, 2 bad arguments or a missing tool, 3 cannot
# write, 4 a render or the stitch failed.
set -euo pipefail
source "$(dirname "${BASH_SOURCE[0]}")/tiles_lib.sh"

# ---- options (the shared ones: tl_parse_options in tiles_lib.sh)
tl_defaults
TILES=${TILES:-2x2} RADIOSITY=auto BLOCK=32 OUT="" OUT_GIVEN=""
tiles_option() {
  case $1 in
    --tiles) TILES=$2 ;; --radiosity) RADIOSITY=$2 ;; --out) OUT=$2 OUT_GIVEN=$2 ;;
    *) return 1 ;;
  esac
}
tl_parse_options tiles_option "$@"
STITCH=${STITCH:-$BUILD/bin/stitch}

# ---- one step of an existing job (what Slurm runs)
pretrace() {  # renders the radiosity samples of the whole frame once
  [ -s "$JOBDIR/bundle/radiosity.rca" ] && return 0
  local t0; t0=$(tl_now)
  # It runs alone, before the tiles: every core (or THREADS), not one per tile.
  local threads; threads=$(tl_threads "${PRETRACE_THREADS:-}")
  tl_log "render_tiles: radiosity pretrace over the whole ${W}x${H} frame (+RFO, no anti-aliasing, $threads threads)"
  (cd "$JOBDIR/bundle" && /usr/bin/time -f "%e %U %S" -o ../pretrace.time.part \
     povray job.ini -A -F +RFO +RFradiosity.rca.part +WT"$threads" > ../pretrace.log 2>&1) ||
    tl_die "$JOBDIR/pretrace.log: the radiosity pretrace failed" "$TL_FAILED"
  [ -s "$JOBDIR/bundle/radiosity.rca.part" ] ||
    tl_die "$JOBDIR/pretrace.log: POV-Ray saved no radiosity samples" "$TL_FAILED"
  mv "$JOBDIR/bundle/radiosity.rca.part" "$JOBDIR/bundle/radiosity.rca"
  tail -n 1 "$JOBDIR/pretrace.time.part" > "$JOBDIR/pretrace.time" && rm -f "$JOBDIR/pretrace.time.part"
  rm -f "$JOBDIR/bundle.tar.gz"  # the archive must carry the samples
  tl_log "render_tiles: pretrace took $(tl_elapsed "$t0") s"
}
stitch() {
  [ -x "$STITCH" ] || tl_die "$STITCH: the stitch tool is not built (run make render-tiles)"
  mkdir -p "$(dirname "$OUT")" || tl_die "$OUT: cannot create its folder" "$TL_CANNOT_WRITE"
  local t0 rc=0; t0=$(tl_now)
  "$STITCH" -q --manifest "$JOBDIR/manifest.txt" -o "$OUT" || rc=$?
  # stitch has the same exit codes; it named the problem.
  [ "$rc" = 0 ] || exit "$rc"
  STITCH_S=$(tl_elapsed "$t0")
}
if [ -n "$STAGE" ]; then
  tl_stage
  [ -z "$OUT_GIVEN" ] || OUT=$(tl_abs "$OUT_GIVEN")
  case $STAGE in pretrace) pretrace ;; stitch|finish) stitch ;; *) tl_die "--stage: '$STAGE' must be pretrace or stitch" ;; esac
  exit "$TL_OK"
fi

# ---- check the settings
tl_check_scene
[[ $TILES =~ ^([0-9]+)x([0-9]+)$ ]] || tl_die "TILES: '$TILES' must be CxR, e.g. 4x4"
TC=${BASH_REMATCH[1]} TR=${BASH_REMATCH[2]}
[ "$TC" -ge 1 ] && [ "$TR" -ge 1 ] || tl_die "TILES: '$TILES' needs at least one column and one row"
case $RADIOSITY in auto|on|off) ;; *) tl_die "--radiosity: '$RADIOSITY' must be auto, on or off" ;; esac
tl_check_job
# POV-Ray reads an end column/row of 1 as the fraction 100%: tiles need 2+ pixels.
[ $((W / TC)) -ge 2 ] && [ $((H / TR)) -ge 2 ] || tl_die "TILES: $TILES tiles of a ${W}x${H} image would be under 2 pixels"
[ -n "$JOBDIR" ] || JOBDIR="$BUILD/tiles/$SCENE-${W}x$H-$TILES-$QUALITY"
mkdir -p "$JOBDIR" && JOBDIR=$(cd "$JOBDIR" && pwd) || tl_die "$JOBDIR: cannot create the job folder" "$TL_CANNOT_WRITE"
[ -n "$OUT" ] || OUT="$BUILD/renders/${SCENE}_${QUALITY}_tiled.png"
OUT=$(tl_abs "$OUT")
[ -n "$REMOTE_DIR" ] || REMOTE_DIR="glassgen-tiles/$(basename "$JOBDIR")"

# ---- generated includes and image maps: once, for the whole image
T_ALL=$(tl_now)
tl_assets "$JOBDIR"

# ---- the bundle: scene, assets, include folders, job.ini
tl_make_bundle "$JOBDIR" "$POV" "$ASSETS" "$(tl_job_ini render_tiles.sh "$TILES tiles" "Render_Block_Size=$BLOCK")" \
  "radiosity=$RADIOSITY"
[ "$TL_FRESH" = 1 ] && tl_log "render_tiles: new job folder $JOBDIR" || tl_log "render_tiles: reusing $JOBDIR"

# ---- radiosity: does the scene use it at these settings?
if [ ! -f "$JOBDIR/bundle/.radiosity" ]; then
  if [ "$RADIOSITY" = auto ]; then
    (cd "$JOBDIR/bundle" && povray job.ini -F +SC1 +EC2 +SR1 +ER2 > ../probe.log 2>&1) ||
      tl_die "$JOBDIR/probe.log: the scene does not render (see the log)" "$TL_FAILED"
    if grep -q 'Radiosity Time: *No radiosity' "$JOBDIR/probe.log"; then echo off; else echo on; fi > "$JOBDIR/bundle/.radiosity"
  else
    echo "$RADIOSITY" > "$JOBDIR/bundle/.radiosity"
  fi
fi
RAD=$(cat "$JOBDIR/bundle/.radiosity")

# ---- tiles: jobs.txt and the stitch manifest (tile r/c covers [x0,x1) x [y0,y1))
# Tile edges sit on POV-Ray's render block grid (Render_Block_Size, pinned
# in job.ini): anti-aliasing method 1 compares a pixel with its neighbours
# inside its block, so tiles on the grid see the very blocks a single render
# sees and give the same pixels. Images under BLOCK pixels per tile cannot
# be aligned; their tiles may then differ at the edges with method 1.
edge() {  # edge K N SIZE: the K-th of N edges along SIZE pixels
  local k=$1 n=$2 size=$3 e
  { [ "$ALIGNED" = 1 ] && [ "$k" -gt 0 ] && [ "$k" -lt "$n" ]; } || { echo $((k * size / n)); return; }
  e=$(( (k * size / n + BLOCK / 2) / BLOCK * BLOCK ))
  [ "$e" -gt "$size" ] && e=$size
  echo "$e"
}
ALIGNED=1
{ [ $((W / TC)) -ge "$BLOCK" ] && [ $((H / TR)) -ge "$BLOCK" ]; } || ALIGNED=0
if [ "$ALIGNED" = 1 ]; then
  for ((c = 1; c <= TC; c++)); do [ "$(edge $c $TC $W)" -gt "$(edge $((c - 1)) $TC $W)" ] || ALIGNED=0; done
  for ((r = 1; r <= TR; r++)); do [ "$(edge $r $TR $H)" -gt "$(edge $((r - 1)) $TR $H)" ] || ALIGNED=0; done
fi
[ "$ALIGNED" = 1 ] || tl_log "render_tiles: warning: tiles under $BLOCK pixels are not aligned to POV-Ray's block grid; with antialiasing method 1 tile edges may differ from a single render"
rfi=""; [ "$RAD" = on ] && rfi=" +RFI +RFradiosity.rca"
{ echo "# stitch manifest: written by scripts/render_tiles.sh"; echo "size $W $H"; } > "$JOBDIR/manifest.txt"
: > "$JOBDIR/jobs.txt"
for ((r = 0; r < TR; r++)); do
  y0=$(edge $r $TR $H) y1=$(edge $((r + 1)) $TR $H)
  for ((c = 0; c < TC; c++)); do
    x0=$(edge $c $TC $W) x1=$(edge $((c + 1)) $TC $W)
    name=$(printf 'r%0*dc%0*d' "${#TR}" "$r" "${#TC}" "$c")
    echo "$name +SC$((x0 + 1)) +EC$x1 +SR$((y0 + 1)) +ER$y1$rfi" >> "$JOBDIR/jobs.txt"
    echo "tile $name out/$name.png $x0 $y0 $x1 $y1" >> "$JOBDIR/manifest.txt"
  done
done
tl_write_todo "$JOBDIR"
ntiles=$((TC * TR)) ntodo=$(wc -l < "$JOBDIR/todo.txt")
cat > "$JOBDIR/config.sh" <<EOF
# written by scripts/render_tiles.sh: what --stage reads
W=$W H=$H TILES=$TILES RAD=$RAD
PRETRACE_THREADS=$PRETRACE_THREADS
OUT=$(printf %q "$OUT")
STITCH=$(printf %q "$STITCH")
EOF

# ---- the tiles: a Slurm job array on the shared job folder, or GNU parallel here or over ssh
tl_run_jobs render_tiles.sh tiles "$ntodo" "$ntiles" "$RAD" "$OUT"
TILES_S=$JOBS_S
stitch

# ---- timing: the tiles' summed CPU and wall time against the job's wall time
read -r n sumwall sumcpu < <(tl_sum_times "$JOBDIR")
pre="0 0 0"; [ -f "$JOBDIR/pretrace.time" ] && pre=$(cat "$JOBDIR/pretrace.time")
read -r prewall preuser presys <<< "$pre"
total=$(tl_elapsed "$T_ALL")
cat > "$JOBDIR/timing.txt" <<EOF
scene $SCENE
size ${W}x$H
tiles $TILES
engine $ENGINE
hosts ${HOSTS:-local}
radiosity $RAD
tiles_rendered_now $ntodo
tiles_wall_sum $sumwall
tiles_cpu_sum $sumcpu
pretrace_wall $prewall
pretrace_cpu $(awk -v u="$preuser" -v s="$presys" 'BEGIN { printf "%.2f", u + s }')
tiles_phase_wall $TILES_S
stitch_wall $STITCH_S
job_wall $total
EOF
tl_log "render_tiles: $SCENE ${W}x$H as $TILES tiles ($ntodo rendered now, radiosity $RAD): tiles ${TILES_S} s wall" \
       "(summed: ${sumwall} s wall, ${sumcpu} s CPU), pretrace ${prewall} s, stitch ${STITCH_S} s -> $OUT"
