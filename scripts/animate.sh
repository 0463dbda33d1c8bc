#!/bin/bash
# animate.sh: renders FRAMES frames of a scene, frame k with POV-Ray's clock
# = start + k (end - start) / (FRAMES - 1) (scenes move the sun with
# `clock`: 0 morning, 1 evening), through the same engines as
# render_tiles.sh (GNU parallel here or over ssh, or a Slurm job array),
# and assembles them: an image sequence OUTDIR/SCENE_0000.png ..., a contact
# sheet OUTDIR/SCENE_sheet.png (OpenImageIO oiiotool --mosaic) and, when
# ffmpeg is installed, OUTDIR/SCENE.mp4 (H.264, yuv420p).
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
#   --threads N       POV-Ray threads per frame [1]
#   --retries N       attempts per frame [3]
#   --pov FILE        scene file   --assets DIR  includes/images to ship (as render_tiles.sh)
#   --povray-opts S   extra POV-Ray switches
#   --out-dir DIR     where the sequence goes [BUILD/renders/SCENE_frames]
#   --jobdir DIR      job folder [BUILD/frames/SCENE-WxH-N-Q]
#   --build DIR       build folder [build]
#   --wait           Slurm: wait for the job to end (sbatch --wait on its last step)
#   --dry-run         prepare the job (and Slurm scripts) only
#   --stage finish    assemble the frames of an existing --jobdir (what Slurm runs)
#   -q                quiet
# Exit codes: 0 ok, 2 bad arguments, 3 cannot write, 4 a render or the assembly failed.
set -u -o pipefail
source "$(dirname "${BASH_SOURCE[0]}")/tiles_lib.sh"

SCENE="" QUALITY=${QUALITY:-preview} INI="" SIZE=${SIZE:-} FRAMES=${FRAMES:-24} CLOCK=0:1 FPS=12
ENGINE=${ENGINE:-parallel} HOSTS=${HOSTS:-} SSH_CMD=${TILES_SSH:-} REMOTE_DIR="" JOBS="" THREADS=1 RETRIES=3
POV="" ASSETS="" ASSETS_SET=0 POVOPTS="" OUTDIR="" JOBDIR="" BUILD=${BUILD:-build} DRY=0 WAIT=0 STAGE="" TL_QUIET=0
while [ $# -gt 0 ]; do
  opt=$1
  case $opt in
    --frames|--clock|--fps|--quality|--ini|--size|--engine|--hosts|--ssh|--remote-dir|--jobs|--threads|--retries|\
    --pov|--assets|--povray-opts|--out-dir|--jobdir|--build|--stage)
      [ $# -ge 2 ] || tl_die "$opt: needs a value"
      val=$2; shift 2
      case $opt in
        --frames) FRAMES=$val ;; --clock) CLOCK=$val ;; --fps) FPS=$val ;; --quality) QUALITY=$val ;;
        --ini) INI=$val ;; --size) SIZE=$val ;; --engine) ENGINE=$val ;; --hosts) HOSTS=$val ;;
        --ssh) SSH_CMD=$val ;; --remote-dir) REMOTE_DIR=$val ;; --jobs) JOBS=$val ;; --threads) THREADS=$val ;;
        --retries) RETRIES=$val ;; --pov) POV=$val ;; --assets) ASSETS=$val ASSETS_SET=1 ;;
        --povray-opts) POVOPTS=$val ;; --out-dir) OUTDIR=$val ;; --jobdir) JOBDIR=$val ;; --build) BUILD=$val ;;
        --stage) STAGE=$val ;;
      esac ;;
    --dry-run) DRY=1; shift ;;
    --wait) WAIT=1; shift ;;
    -q) TL_QUIET=1; shift ;;
    -h|--help) sed -n '2,/^set -u/p' "$0" | sed -e '$d' -e 's/^# \{0,1\}//'; exit 0 ;;
    -*) tl_die "$opt: unknown option (see --help)" ;;
    *) [ -z "$SCENE" ] || tl_die "$opt: only one scene may be given"; SCENE=$1; shift ;;
  esac
done
BUILD=$(cd "$TL_REPO" && mkdir -p "$BUILD" && cd "$BUILD" && pwd)

# ---- assembly: the sequence, a contact sheet, a video if ffmpeg is there
assemble() {
  local missing="" name k
  while read -r name _; do
    [ -s "$JOBDIR/out/$name.png" ] || missing+="${missing:+, }$name ($JOBDIR/out/$name.png)"
  done < "$JOBDIR/jobs.txt"
  [ -z "$missing" ] || tl_die "animate: missing frame(s): $missing" 4
  mkdir -p "$OUTDIR" || tl_die "$OUTDIR: cannot create" 3
  local -a seq=()
  k=0
  while read -r name _; do
    local dst; dst=$(printf '%s/%s_%04d.png' "$OUTDIR" "$SCENE" "$k")
    cp -p "$JOBDIR/out/$name.png" "$dst.tmp" && mv -f "$dst.tmp" "$dst" || tl_die "$dst: cannot write" 3
    seq+=("$dst"); k=$((k + 1))
  done < "$JOBDIR/jobs.txt"
  local cols=$(( k < 6 ? k : 6 )) rows=$(( (k + 5) / 6 )) sheet="$OUTDIR/${SCENE}_sheet.png"
  local tw=$(( W > 240 ? 240 : W )); local th=$(( H * tw / W ))
  oiiotool "${seq[@]}" --resize "${tw}x$th" --mosaic:pad=2 "${cols}x$rows" -o "$sheet.tmp.png" &&
    mv -f "$sheet.tmp.png" "$sheet" || tl_die "$sheet: oiiotool --mosaic failed" 3
  VIDEO="none (ffmpeg is not installed)"
  if command -v ffmpeg >/dev/null; then
    local mp4="$OUTDIR/$SCENE.mp4"
    ffmpeg -loglevel error -y -framerate "$FPS" -i "$OUTDIR/${SCENE}_%04d.png" -c:v libx264 -pix_fmt yuv420p \
      -vf "pad=ceil(iw/2)*2:ceil(ih/2)*2" -f mp4 "$mp4.tmp" && mv -f "$mp4.tmp" "$mp4" ||
      tl_die "$mp4: ffmpeg failed" 4
    VIDEO=$mp4
  fi
  tl_log "animate: $k frames -> ${OUTDIR}/${SCENE}_NNNN.png, sheet $sheet, video $VIDEO"
}
if [ -n "$STAGE" ]; then
  [ -n "$JOBDIR" ] && [ -f "$JOBDIR/config.sh" ] || tl_die "--stage: needs --jobdir of a prepared job"
  source "$JOBDIR/config.sh"
  case $STAGE in finish|assemble) assemble ;; pretrace) ;; *) tl_die "--stage: '$STAGE' must be finish" ;; esac
  exit 0
fi

# ---- check the settings
tl_check_scene
[[ $FRAMES =~ ^[1-9][0-9]*$ ]] && [ "$FRAMES" -le 10000 ] || tl_die "FRAMES: '$FRAMES' must be 1 to 10000"
[[ $CLOCK =~ ^(-?[0-9]*\.?[0-9]+):(-?[0-9]*\.?[0-9]+)$ ]] || tl_die "--clock: '$CLOCK' must be A:B, e.g. 0:1"
C0=${BASH_REMATCH[1]} C1=${BASH_REMATCH[2]}
[[ $FPS =~ ^[1-9][0-9]*$ ]] || tl_die "--fps: '$FPS' must be a positive integer"
case $ENGINE in parallel|slurm) ;; *) tl_die "ENGINE: '$ENGINE' must be parallel or slurm" ;; esac
[[ $THREADS =~ ^[1-9][0-9]*$ ]] || tl_die "--threads: '$THREADS' must be a positive integer"
[[ $RETRIES =~ ^[1-9][0-9]*$ ]] || tl_die "--retries: '$RETRIES' must be a positive integer"
[ -z "$JOBS" ] || [[ $JOBS =~ ^[1-9][0-9]*$ ]] || tl_die "--jobs: '$JOBS' must be a positive integer"
[ "$ENGINE" = slurm ] && [ -n "$HOSTS" ] && tl_die "HOSTS: Slurm chooses the hosts; use HOSTS with ENGINE=parallel"
command -v povray >/dev/null || tl_die "povray: not installed (make deps)"
if [ -n "$INI" ]; then [ -f "$INI" ] || tl_die "--ini: $INI: no such file"; else INI=$(tl_quality_ini "$QUALITY"); fi
if [ -n "$SIZE" ]; then tl_parse_size SIZE "$SIZE"
elif [ -n "$INI" ] && read -r TL_W TL_H < <(tl_ini_size "$INI"); then :
else tl_die "SIZE: not given and ${INI:-no quality preset} sets no Width/Height"; fi
W=$TL_W H=$TL_H
grep -qw clock "$POV" || tl_log "animate: warning: $POV does not read clock, so every frame will be the same"
[ -n "$JOBDIR" ] || JOBDIR="$BUILD/frames/$SCENE-${W}x$H-$FRAMES-$QUALITY"
mkdir -p "$JOBDIR" && JOBDIR=$(cd "$JOBDIR" && pwd) || tl_die "$JOBDIR: cannot create the job folder" 3
[ -n "$OUTDIR" ] || OUTDIR="$BUILD/renders/${SCENE}_frames"
case $OUTDIR in /*) ;; *) OUTDIR="$(pwd)/$OUTDIR" ;; esac
[ -n "$REMOTE_DIR" ] || REMOTE_DIR="glassgen-frames/$(basename "$JOBDIR")"

# ---- assets once, the bundle, the frame list
T_ALL=$(tl_now)
if [ "$ASSETS_SET" = 0 ] && [ "$POV" = "$TL_REPO/scenes/$SCENE.pov" ]; then
  ASSETS="$JOBDIR/assets"
  tl_generate_assets "$SCENE" "$W" "$H" "$ASSETS" "$BUILD/bin/glassgen"
fi
[ -z "$ASSETS" ] || [ -d "$ASSETS" ] || tl_die "--assets: $ASSETS: no such folder"
ini_text="; job.ini: written by scripts/animate.sh for $SCENE ${W}x$H, $FRAMES frames"
if [ -n "$INI" ]; then ini_text+=$'\n'"; from $INI"$'\n'"$(cat "$INI")"
else ini_text+=$'\n'"Declare=Quality=$(tl_quality_number "$QUALITY")"; fi
ini_text+="
Input_File_Name=$(basename "$POV")
Width=$W
Height=$H
Library_Path=lib/pov
Library_Path=lib/scenes
Library_Path=/usr/share/povray-3.7/include
Display=Off
Pause_When_Done=Off
Output_File_Type=N
Work_Threads=$THREADS"
for s in $POVOPTS; do ini_text+=$'\n'"$s"; done
tl_make_bundle "$JOBDIR" "$POV" "$ASSETS" "$ini_text" "frames"
: > "$JOBDIR/jobs.txt"
for ((k = 0; k < FRAMES; k++)); do
  c=$(awk -v a="$C0" -v b="$C1" -v k="$k" -v n="$FRAMES" 'BEGIN { printf "%.6f", (n > 1 ? a + (b - a) * k / (n - 1) : a) }')
  printf 'f%04d +K%s\n' "$k" "$c" >> "$JOBDIR/jobs.txt"
done
tl_write_todo "$JOBDIR"
ntodo=$(wc -l < "$JOBDIR/todo.txt")
cat > "$JOBDIR/config.sh" <<EOF
# written by scripts/animate.sh: what --stage reads
W=$W H=$H FPS=$FPS
SCENE=$(printf %q "$SCENE")
OUTDIR=$(printf %q "$OUTDIR")
EOF

if [ "$ENGINE" = slurm ]; then
  tl_slurm_job "$JOBDIR" "$0" "$SCENE" "$BUILD" "$THREADS" "$RETRIES" "$JOBS" off "$ntodo" "$OUTDIR"
  if [ "$DRY" = 1 ] || ! command -v sbatch >/dev/null; then
    tl_log "animate: Slurm job ready, $ntodo of $FRAMES frames to render: run $JOBDIR/submit.sh on the cluster"
    [ "$DRY" = 1 ] || tl_log "animate: (sbatch is not installed here, so nothing was submitted)"
    exit 0
  fi
  WAIT=$( [ "$WAIT" = 1 ] && echo 1 ) "$JOBDIR/submit.sh" || tl_die "sbatch: $JOBDIR/submit.sh failed" 4
  exit 0
fi
if [ "$DRY" = 1 ]; then tl_log "animate: job ready, $ntodo of $FRAMES frames to render: $JOBDIR"; exit 0; fi

T_FRAMES=$(tl_now)
if [ "$ntodo" -gt 0 ]; then
  tl_log "animate: $ntodo of $FRAMES frames of $SCENE ${W}x$H through GNU parallel on ${HOSTS:-this machine}"
  tl_run_parallel "$JOBDIR" "$RETRIES" "$JOBS" "$HOSTS" "$SSH_CMD" "$REMOTE_DIR"
  failed=$?
  [ -n "$HOSTS" ] && [ "$failed" = 0 ] && tl_clean_remote "$HOSTS" "$SSH_CMD" "$REMOTE_DIR"
  [ "$failed" = 0 ] || tl_log "animate: $failed frame(s) still failed after $RETRIES attempts"
fi
FRAMES_S=$(tl_elapsed "$T_FRAMES")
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
