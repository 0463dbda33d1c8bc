#!/usr/bin/env bash
# animate.sh: renders FRAMES frames of a scene, frame k with POV-Ray's clock
# = start + k (end - start) / (FRAMES - 1) (scenes move the sun with
# `clock`: 0 morning, 1 evening), through the same engines as
# render_tiles.sh (GNU parallel here or over ssh, or a Slurm job array),
# and assembles them: an image sequence OUTDIR/SCENE_0000.png ..., a contact
# sheet OUTDIR/SCENE_sheet.png (OpenImageIO oiiotool --mosaic), a video
# SCENE_QUALITY.mp4 (H.264, yuv420p) and a small looping SCENE_QUALITY.gif
# (at most 320 pixels wide, its own 128-colour palette) next to OUTDIR,
# both encoded by ffmpeg.
#
#   scripts/animate.sh [options] SCENE | --pov FILE
#
# Generated includes and image maps are made once for the frame size and
# shipped with the job; a failed frame is retried (parallel --retries, Slurm
# requeue); finished frames are not rendered again by a re-run with the
# same settings; a frame still missing fails the assembly, which names it.
# Each frame runs its own radiosity pretrace (the light changes per frame).
#
# Options (defaults in brackets):
#   --frames N        number of frames [24]
#   --clock A:B       clock of the first and last frame [0:1]
#   --fps N           frame rate of the video [12]
#   --quality Q       draft|preview|final [preview]   --ini FILE   ini instead of the preset
#   --size WxH        frame size [the preset's]
#   --engine E        parallel | slurm [parallel]
#   --hosts LIST      ssh logins (parallel --sshlogin) [this machine]
#   --ssh CMD         ssh command for parallel --ssh   --remote-dir D  work folder on hosts
#   --jobs N          frames at a time per host [one per core]
#   --threads N       POV-Ray threads per frame [1] (Makefile: THREADS)
#   --retries N       attempts per frame [3]
#   --pov FILE        scene file   --assets DIR  includes/images to ship (as render_tiles.sh)
#   --povray-opts S   extra POV-Ray switches
#   --out-dir DIR     where the sequence goes [BUILD/renders/SCENE_QUALITY_frames]
#   --gif-width N     width of the GIF in pixels [320, or the frame width if smaller]
#   --jobdir DIR      job folder [BUILD/frames/SCENE-WxH-N-Q]
#   --build DIR       build folder [build]
#   --wait           Slurm: wait for the job to end (sbatch --wait on its last step)
#   --dry-run         prepare the job (and Slurm scripts) only
#   --stage finish    assemble the frames of an existing --jobdir (what Slurm runs)
#   -q                quiet
# Exit codes (README): 0 ok, 2 bad arguments or a missing tool, 3 cannot
# write, 4 a render or the assembly failed.
set -euo pipefail
source "$(dirname "${BASH_SOURCE[0]}")/tiles_lib.sh"

# ---- options (the shared ones: tl_parse_options in tiles_lib.sh)
tl_defaults
FRAMES=${FRAMES:-24} CLOCK=0:1 FPS=12 OUTDIR="" OUTDIR_GIVEN="" GIF_WIDTH=320
frames_option() {
  case $1 in
    --frames) FRAMES=$2 ;; --clock) CLOCK=$2 ;; --fps) FPS=$2 ;; --out-dir) OUTDIR=$2 OUTDIR_GIVEN=$2 ;;
    --gif-width) GIF_WIDTH=$2 ;;
    *) return 1 ;;
  esac
}
tl_parse_options frames_option "$@"

# ---- assembly: the sequence, a contact sheet, the video and the GIF
# encode OUT ARGS...: ffmpeg from the sequence into OUT (through a temp file).
encode() {
  local out=$1; shift
  command -v ffmpeg >/dev/null || tl_die "ffmpeg: not installed (make deps-tiles)"
  ffmpeg -loglevel error -y -framerate "$FPS" -i "$OUTDIR/${SCENE}_%04d.png" "$@" "$out.tmp" &&
    mv -f "$out.tmp" "$out" || { rm -f "$out.tmp"; tl_die "$out: ffmpeg failed" "$TL_FAILED"; }
}
assemble() {
  local missing="" name k
  while read -r name _; do
    [ -s "$JOBDIR/out/$name.png" ] || missing+="${missing:+, }$name ($JOBDIR/out/$name.png)"
  done < "$JOBDIR/jobs.txt"
  [ -z "$missing" ] || tl_die "animate: missing frame(s): $missing" "$TL_FAILED"
  mkdir -p "$OUTDIR" || tl_die "$OUTDIR: cannot create" "$TL_CANNOT_WRITE"
  local -a seq=()
  k=0
  while read -r name _; do
    local dst; dst=$(printf '%s/%s_%04d.png' "$OUTDIR" "$SCENE" "$k")
    cp -p "$JOBDIR/out/$name.png" "$dst.tmp" && mv -f "$dst.tmp" "$dst" || tl_die "$dst: cannot write" "$TL_CANNOT_WRITE"
    seq+=("$dst"); k=$((k + 1))
  done < "$JOBDIR/jobs.txt"
  local cols=$(( k < 6 ? k : 6 )) rows=$(( (k + 5) / 6 )) sheet="$OUTDIR/${SCENE}_sheet.png"
  local tw=$(( W > 240 ? 240 : W )); local th=$(( H * tw / W ))
  oiiotool "${seq[@]}" --resize "${tw}x$th" --mosaic:pad=2 "${cols}x$rows" -o "$sheet.tmp.png" &&
    mv -f "$sheet.tmp.png" "$sheet" || tl_die "$sheet: oiiotool --mosaic failed" "$TL_FAILED"
  local stem; stem="$(dirname "$OUTDIR")/${SCENE}_$QUALITY" gw=$(( W < GIF_WIDTH ? W : GIF_WIDTH ))
  encode "$stem.mp4" -c:v libx264 -pix_fmt yuv420p -vf "pad=ceil(iw/2)*2:ceil(ih/2)*2" -f mp4
  encode "$stem.gif" -vf "scale=$gw:-1:flags=lanczos,split[a][b];[a]palettegen=max_colors=128[p];[b][p]paletteuse" \
    -loop 0 -f gif
  tl_log "animate: $k frames -> ${OUTDIR}/${SCENE}_NNNN.png, sheet $sheet, video $stem.mp4, GIF $stem.gif"
}
if [ -n "$STAGE" ]; then
  tl_stage
  [ -z "$OUTDIR_GIVEN" ] || OUTDIR=$(tl_abs "$OUTDIR_GIVEN")
  case $STAGE in finish|assemble) assemble ;; pretrace) ;; *) tl_die "--stage: '$STAGE' must be finish" ;; esac
  exit "$TL_OK"
fi

# ---- check the settings
tl_check_scene
[[ $FRAMES =~ ^[1-9][0-9]*$ ]] && [ "$FRAMES" -le 10000 ] || tl_die "FRAMES: '$FRAMES' must be 1 to 10000"
[[ $CLOCK =~ ^(-?[0-9]*\.?[0-9]+):(-?[0-9]*\.?[0-9]+)$ ]] || tl_die "--clock: '$CLOCK' must be A:B, e.g. 0:1"
C0=${BASH_REMATCH[1]} C1=${BASH_REMATCH[2]}
[[ $FPS =~ ^[1-9][0-9]*$ ]] || tl_die "--fps: '$FPS' must be a positive integer"
[[ $GIF_WIDTH =~ ^[1-9][0-9]*$ ]] || tl_die "--gif-width: '$GIF_WIDTH' must be a positive integer"
tl_check_job
grep -qw clock "$POV" || tl_log "animate: warning: $POV does not read clock, so every frame will be the same"
[ -n "$JOBDIR" ] || JOBDIR="$BUILD/frames/$SCENE-${W}x$H-$FRAMES-$QUALITY"
mkdir -p "$JOBDIR" && JOBDIR=$(cd "$JOBDIR" && pwd) || tl_die "$JOBDIR: cannot create the job folder" "$TL_CANNOT_WRITE"
[ -n "$OUTDIR" ] || OUTDIR="$BUILD/renders/${SCENE}_${QUALITY}_frames"
OUTDIR=$(tl_abs "$OUTDIR")
[ -n "$REMOTE_DIR" ] || REMOTE_DIR="glassgen-frames/$(basename "$JOBDIR")"

# ---- assets once, the bundle, the frame list
T_ALL=$(tl_now)
tl_assets "$JOBDIR"
tl_make_bundle "$JOBDIR" "$POV" "$ASSETS" "$(tl_job_ini animate.sh "$FRAMES frames")" "frames"
: > "$JOBDIR/jobs.txt"
for ((k = 0; k < FRAMES; k++)); do
  c=$(awk -v a="$C0" -v b="$C1" -v k="$k" -v n="$FRAMES" 'BEGIN { printf "%.6f", (n > 1 ? a + (b - a) * k / (n - 1) : a) }')
  printf 'f%04d +K%s\n' "$k" "$c" >> "$JOBDIR/jobs.txt"
done
tl_write_todo "$JOBDIR"
ntodo=$(wc -l < "$JOBDIR/todo.txt")
cat > "$JOBDIR/config.sh" <<EOF
# written by scripts/animate.sh: what --stage reads
W=$W H=$H FPS=$FPS GIF_WIDTH=$GIF_WIDTH QUALITY=$QUALITY
SCENE=$(printf %q "$SCENE")
OUTDIR=$(printf %q "$OUTDIR")
EOF

# ---- the frames: a Slurm job array on the shared job folder, or GNU parallel here or over ssh
# (each frame runs its own radiosity pretrace: the light changes per frame)
tl_run_jobs animate.sh frames "$ntodo" "$FRAMES" off "$OUTDIR"
FRAMES_S=$JOBS_S
assemble
read -r n sumwall sumcpu < <(tl_sum_times "$JOBDIR")
cat > "$JOBDIR/timing.txt" <<EOF
scene $SCENE
size ${W}x$H
frames $FRAMES
frames_rendered_now $ntodo
frames_wall_sum $sumwall
frames_cpu_sum $sumcpu
frames_phase_wall $FRAMES_S
job_wall $(tl_elapsed "$T_ALL")
EOF
tl_log "animate: $SCENE $FRAMES frames ${W}x$H ($ntodo rendered now): ${FRAMES_S} s wall (summed ${sumwall} s wall, ${sumcpu} s CPU)"
