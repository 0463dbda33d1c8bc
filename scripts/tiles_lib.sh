# tiles_lib.sh: shell functions shared by render_tiles.sh and animate.sh
# (sourced, not run). A "job folder" holds everything one distributed render
# needs, so that it can be run here, shipped to other hosts or left on a
# shared path for Slurm:
#   bundle/        the scene file, its generated includes and image maps,
#                  the repository's pov/ and scenes/ include folders (lib/),
#                  job.ini (all POV-Ray settings) and radiosity.rca
#   bundle.tar.gz  bundle/ as one archive, for ssh hosts
#   job.sh         the runner (scripts/tiles_job.sh)
#   jobs.txt       "NAME POV-RAY-SWITCHES..." per tile or frame
#   todo.txt       names of the jobs whose out/NAME.png does not exist yet
#   out/           results (see tiles_job.sh)
#   stamp          hash of bundle/ and the settings; a change clears out/
# Errors: "glassgen: <flag or file>: <why>" on stderr, exit 2 (bad input) or
# 4 (render failed).

TL_REPO=$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)

tl_die() { echo "glassgen: $1" >&2; exit "${2:-2}"; }
tl_log() { [ "${TL_QUIET:-0}" = 1 ] || echo "$*" >&2; }
tl_now() { date +%s.%N; }
tl_elapsed() { awk -v a="$1" -v b="$(tl_now)" 'BEGIN { printf "%.2f", b - a }'; }

# tl_parse_size FLAG VALUE: sets TL_W, TL_H from "WxH".
tl_parse_size() {
  [[ $2 =~ ^([0-9]+)x([0-9]+)$ ]] || tl_die "$1: '$2' must be WxH, e.g. 1280x960"
  TL_W=${BASH_REMATCH[1]} TL_H=${BASH_REMATCH[2]}
  [ "$TL_W" -ge 1 ] && [ "$TL_H" -ge 1 ] || tl_die "$1: '$2' must be at least 1x1"
}

# tl_quality_ini QUALITY: prints the preset's path, or nothing if it does not exist.
tl_quality_ini() {
  local f="$TL_REPO/scenes/quality/$1.ini"
  [ -f "$f" ] && echo "$f"
  return 0
}

# tl_quality_number QUALITY: the Declare=Quality value of the presets contract.
tl_quality_number() {
  case $1 in draft) echo 0 ;; preview) echo 1 ;; final) echo 2 ;; *) echo 1 ;; esac
}

# tl_ini_size INI: prints "W H" from Width=/Height= (or +W/+H) lines, if any.
tl_ini_size() {
  awk -F= 'BEGIN { IGNORECASE = 1 }
    /^[ \t]*Width[ \t]*=/  { gsub(/[ \t;].*/, "", $2); w = $2 }
    /^[ \t]*Height[ \t]*=/ { gsub(/[ \t;].*/, "", $2); h = $2 }
    /^[ \t]*\+W[0-9]+/     { sub(/^[ \t]*\+W/, ""); w = $0 + 0 }
    /^[ \t]*\+H[0-9]+/     { sub(/^[ \t]*\+H/, ""); h = $0 + 0 }
    END { if (w != "" && h != "") print w, h }' "$1"
}

# tl_check_scene: checks and completes the globals SCENE, POV, ASSETS
# (unless ASSETS_SET=1) and QUALITY that render_tiles.sh and animate.sh take.
tl_check_scene() {
  [ -n "$SCENE$POV" ] || tl_die "SCENE: give a scene name (scenes/SCENE.pov) or --pov FILE"
  if [ -n "$POV" ]; then
    [ -f "$POV" ] || tl_die "--pov: $POV: no such file"
    POV=$(cd "$(dirname "$POV")" && pwd)/$(basename "$POV")
    [ -n "$SCENE" ] || SCENE=$(basename "$POV" .pov)
    [ "$ASSETS_SET" = 1 ] || ASSETS=$(dirname "$POV")
  else
    POV="$TL_REPO/scenes/$SCENE.pov"
    [ -f "$POV" ] || tl_die "SCENE: scenes/$SCENE.pov does not exist"
  fi
  [[ $SCENE =~ ^[A-Za-z0-9_.-]+$ ]] || tl_die "SCENE: '$SCENE' may contain only letters, digits, '_', '-', '.'"
  case $QUALITY in draft|preview|final) ;; *) tl_die "QUALITY: '$QUALITY' must be draft, preview or final" ;; esac
}

# tl_generate_assets SCENE W H DEST BIN: runs every `glassgen window` line of
# scenes/SCENE.windows once into DEST, as scenes/render.sh does for a single
# render (same line syntax: arguments split on blanks, # comments): with
# --formats png,inc,json and --max-screen-px from the whole image's larger
# side unless the line sets --max-screen-px or --px-per-mm itself;
# --max-screen-px-frac F becomes --max-screen-px round(F * W). A window is
# regenerated only when its line, the image size or the glassgen binary
# changed, so every tile and frame uses the same files.
tl_generate_assets() {
  local scene=$1 w=$2 h=$3 dest=$4 bin=$5 windows="$TL_REPO/scenes/$1.windows" raw line n=0
  [ -f "$windows" ] || return 0
  [ -x "$bin" ] || tl_die "$bin: glassgen is not built (run make build)"
  mkdir -p "$dest/.stamps" || tl_die "$dest: cannot create" 3
  local formats=png,inc,json layers=1
  # grep reads the whole help (no -q): quitting early would SIGPIPE glassgen and, under pipefail, fail.
  "$bin" window --help 2>/dev/null | grep -- '--max-screen-px' >/dev/null || { formats=inc,json layers=0; }
  local binsum; binsum=$(sha256sum "$bin" | cut -d' ' -f1)
  while IFS= read -r raw || [ -n "$raw" ]; do
    line=${raw%%#*}
    local -a args=() pass=() extra=()
    read -r -a args <<< "$line" || true
    [ ${#args[@]} -gt 0 ] || continue
    n=$((n + 1))
    local px=$((w > h ? w : h)) own=0 name="window$n" a k
    for ((k = 0; k < ${#args[@]}; k++)); do
      a=${args[k]}
      case $a in
        --max-screen-px-frac)
          [[ ${args[k + 1]:-} =~ ^[0-9]*\.?[0-9]+$ ]] || tl_die "$windows: line $n: --max-screen-px-frac needs a number"
          px=$(awk -v f="${args[k + 1]}" -v w="$w" 'BEGIN { p = int(f * w + 0.5); print (p < 1 ? 1 : p) }')
          k=$((k + 1)); continue ;;
        --max-screen-px|--max-screen-px=*|--px-per-mm|--px-per-mm=*) own=1 ;;
        --name) name=${args[k + 1]:-$name} ;;
      esac
      pass+=("$a")
    done
    [ "$layers" = 1 ] && [ "$own" = 0 ] && extra=(--max-screen-px "$px")
    local -a cmd=("$bin" window "${pass[@]}" --out "$dest" --formats "$formats" "${extra[@]}")
    local key; key=$(printf '%s\n' "$binsum" "${cmd[@]:1}" | sha256sum | cut -d' ' -f1)
    if [ "$(cat "$dest/.stamps/$name" 2>/dev/null)" = "$key" ] && [ -f "$dest/$name.inc" ]; then
      tl_log "generate $name: up to date"
      continue
    fi
    local t0; t0=$(tl_now)
    "${cmd[@]}" -q || tl_die "$windows: line $n: glassgen window failed" 4
    echo "$key" > "$dest/.stamps/$name"
    tl_log "generate $name: ${pass[*]} ${extra[*]} ($(tl_elapsed "$t0") s)"
  done < "$windows"
}

# tl_make_bundle JOBDIR POVFILE ASSETS_DIR INI_TEXT STAMP_TEXT: fills
# JOBDIR/bundle (unless an identical one is there) and JOBDIR/job.sh.
# Sets TL_FRESH=1 when the bundle changed (results in out/ were cleared).
tl_make_bundle() {
  local jobdir=$1 pov=$2 assets=$3 ini=$4 stamp_text=$5
  local new="$jobdir/bundle.new"
  rm -rf "$new" && mkdir -p "$new/lib" "$jobdir/out" || tl_die "$jobdir: cannot create the job folder" 3
  if [ -n "$assets" ] && [ -d "$assets" ]; then
    (cd "$assets" && find . -maxdepth 1 -type f ! -name '.*' ! -name '*.pov-state' -exec cp -p {} "$new/" \;)
  fi
  cp -p "$pov" "$new/$(basename "$pov")"
  [ -d "$TL_REPO/pov" ] && cp -rp "$TL_REPO/pov" "$new/lib/pov"
  [ -d "$TL_REPO/scenes" ] && cp -rp "$TL_REPO/scenes" "$new/lib/scenes"
  printf '%s\n' "$ini" > "$new/job.ini"
  local stamp
  stamp=$( { printf '%s\n' "$stamp_text"; (cd "$new" && find . -type f | LC_ALL=C sort | xargs -d '\n' sha1sum); } |
           sha1sum | cut -c1-40)
  TL_FRESH=0
  if [ -f "$jobdir/bundle/.complete" ] && [ "$(cat "$jobdir/stamp" 2>/dev/null)" = "$stamp" ]; then
    rm -rf "$new"
  else
    rm -rf "$jobdir/bundle" "$jobdir/out" "$jobdir/bundle.tar.gz" "$jobdir/joblog" "$jobdir/pretrace.time"
    touch "$new/.complete"
    mv "$new" "$jobdir/bundle" && mkdir -p "$jobdir/out"
    echo "$stamp" > "$jobdir/stamp"
    TL_FRESH=1
  fi
  cp -p "$TL_REPO/scripts/tiles_job.sh" "$jobdir/job.sh" && chmod +x "$jobdir/job.sh"
}

# tl_write_todo JOBDIR: todo.txt = jobs of jobs.txt without out/NAME.png.
tl_write_todo() {
  local jobdir=$1 name
  : > "$jobdir/todo.txt"
  while read -r name _; do
    [ -s "$jobdir/out/$name.png" ] || echo "$name" >> "$jobdir/todo.txt"
  done < "$jobdir/jobs.txt"
}

# tl_run_parallel JOBDIR RETRIES JOBS HOSTS SSH REMOTE_DIR: runs every job of
# todo.txt through GNU parallel, here or on the ssh logins HOSTS ("h1,h2",
# parallel --sshlogin syntax). Returns parallel's status (failed job count).
tl_run_parallel() {
  local jobdir=$1 retries=$2 jobs=$3 hosts=$4 ssh=$5 remote=$6
  command -v parallel >/dev/null || tl_die "parallel: GNU parallel is not installed (make deps)" 2
  local -a p=(parallel --will-cite --retries "$retries" --joblog "$jobdir/joblog" --halt never)
  [ -n "$jobs" ] && p+=(-j "$jobs")
  if [ -n "$hosts" ]; then
    command -v rsync >/dev/null || tl_die "rsync: needed by parallel --sshlogin (make deps)" 2
    [ -f "$jobdir/bundle.tar.gz" ] || tar -C "$jobdir" -czf "$jobdir/bundle.tar.gz" bundle ||
      tl_die "$jobdir/bundle.tar.gz: cannot write" 3
    p+=(--sshlogin "$hosts" --workdir "$remote" --basefile bundle.tar.gz --basefile job.sh
        --basefile jobs.txt --return 'out/{}.png' --return 'out/{}.time' --return 'out/{}.log'
        --return 'out/{}.history')
    [ -n "$ssh" ] && p+=(--ssh "$ssh")
  fi
  (cd "$jobdir" && "${p[@]}" ./job.sh '{}' :::: todo.txt)
}

# tl_clean_remote HOSTS SSH REMOTE_DIR: removes the unpacked bundles.
tl_clean_remote() {
  local -a p=(parallel --will-cite --nonall --sshlogin "$1")
  [ -n "$2" ] && p+=(--ssh "$2")
  "${p[@]}" rm -rf "$3" >/dev/null 2>&1 || true
}

# tl_sum_times JOBDIR: prints "JOBS WALL CPU" summed over out/*.time.
tl_sum_times() {
  cat "$1"/out/*.time 2>/dev/null | awk '{ n++; w += $1; c += $2 + $3 } END { printf "%d %.2f %.2f\n", n, w, c }'
}

# tl_slurm_job JOBDIR DRIVER SCENE BUILD THREADS RETRIES MAXPAR PRETRACE NTODO
# OUT: writes JOBDIR/slurm_job.sh (from scripts/slurm_job.sh.in) and
# JOBDIR/submit.sh, which submits: the pretrace (PRETRACE=on), then an array
# of NTODO tasks (at most MAXPAR at a time) after it succeeded, then
# `DRIVER --stage finish` after the array ended in any state (so that it
# names missing results).
tl_slurm_job() {
  local jobdir=$1 driver=$2 scene=$3 build=$4 threads=$5 retries=$6 maxpar=$7 pre=$8 ntodo=$9 out=${10}
  driver=$(cd "$(dirname "$driver")" && pwd)/$(basename "$driver")
  sed -e "s|@JOB_NAME@|glassgen-$scene|g" -e "s|@JOBDIR@|$jobdir|g" -e "s|@DRIVER@|$driver|g" \
      -e "s|@THREADS@|$threads|g" -e "s|@RETRIES@|$retries|g" -e "s|@BUILD@|$build|g" \
      "$TL_REPO/scripts/slurm_job.sh.in" > "$jobdir/slurm_job.sh" && chmod +x "$jobdir/slurm_job.sh" ||
    tl_die "$jobdir/slurm_job.sh: cannot write" 3
  mkdir -p "$jobdir/slurm"
  {
    echo "#!/bin/bash"
    echo "# submit.sh: written by $(basename "$driver"); submits the $scene job to Slurm (sbatch)"
    echo "set -e"
    echo "cd $(printf %q "$jobdir")"
    echo 'dep=""'
    if [ "$pre" = on ]; then
      echo 'pre=$(sbatch --parsable --job-name=glassgen-'"$scene"'-pretrace ./slurm_job.sh pretrace)'
      echo 'dep="--dependency=afterok:$pre"'
    fi
    if [ "$ntodo" -gt 0 ]; then
      echo 'arr=$(sbatch --parsable $dep --array=0-'"$((ntodo - 1))${maxpar:+%$maxpar}"' ./slurm_job.sh task)'
      echo 'dep="--dependency=afterany:$arr"  # the last step runs, and names anything missing'
    fi
    echo '# WAIT=1: block until the last step has ended, and exit with its status'
    echo 'fin=$(sbatch --parsable ${WAIT:+--wait} $dep --job-name=glassgen-'"$scene"'-finish ./slurm_job.sh finish)'
    echo 'echo "submitted: ${pre:+pretrace $pre, }array ${arr:-none}, finish $fin -> '"$out"'"'
  } > "$jobdir/submit.sh" && chmod +x "$jobdir/submit.sh" || tl_die "$jobdir/submit.sh: cannot write" 3
}
