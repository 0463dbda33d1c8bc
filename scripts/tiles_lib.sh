# tiles_lib.sh: shell functions shared by render_tiles.sh, animate.sh and
# scenes/render.sh (sourced, not run). A "job folder" holds everything one
# distributed render needs, so that it can be run here, shipped to other
# hosts or left on a shared path for Slurm:
#   bundle/        the scene file, its generated includes and image maps,
#                  the repository's pov/ and scenes/ include folders (lib/),
#                  job.ini (all POV-Ray settings) and radiosity.rca
#   bundle.tar.gz  bundle/ as one archive, for ssh hosts
#   job.sh         the runner (scripts/tiles_job.sh)
#   jobs.txt       "NAME POV-RAY-SWITCHES..." per tile or frame
#   todo.txt       names of the jobs whose out/NAME.png does not exist yet
#   out/           results (see tiles_job.sh)
#   stamp          hash of bundle/ and the settings; a change clears out/
# Errors: "glassgen: <flag or file>: <why>" on stderr and the exit codes of
# every glassgen tool (README, "Exit codes"):
TL_OK=0 TL_DISAGREES=1 TL_BAD_INPUT=2 TL_CANNOT_WRITE=3 TL_FAILED=4

TL_REPO=$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)

tl_die() { echo "glassgen: $1" >&2; exit "${2:-$TL_BAD_INPUT}"; }
tl_log() { [ "${TL_QUIET:-0}" = 1 ] || echo "$*" >&2; }
tl_now() { date +%s.%N; }
tl_elapsed() { awk -v a="$1" -v b="$(tl_now)" 'BEGIN { printf "%.2f", b - a }'; }

# tl_scenes: the scenes here (scenes/NAME.pov with a scenes/NAME.windows), one line.
tl_scenes() {
  local w s out=""
  for w in "$TL_REPO"/scenes/*.windows; do
    s=$(basename "$w" .windows)
    [ -f "$TL_REPO/scenes/$s.pov" ] && out+="${out:+ }$s"
  done
  echo "$out"
}

# tl_build_dir DIR: DIR as an absolute path (relative to the repository), created.
tl_build_dir() {
  local d=$1
  case $d in /*) ;; *) d="$TL_REPO/$d" ;; esac
  mkdir -p "$d" || tl_die "$d: cannot create the build folder" "$TL_CANNOT_WRITE"
  (cd "$d" && pwd)
}

# tl_abs PATH: PATH made absolute against the working directory.
tl_abs() { case $1 in /*) echo "$1" ;; *) echo "$(pwd)/$1" ;; esac; }

# tl_threads VALUE: VALUE checked as a thread count, or every core when empty.
tl_threads() {
  if [ -z "$1" ]; then nproc 2>/dev/null || echo 2; return 0; fi
  [[ $1 =~ ^[1-9][0-9]*$ ]] || tl_die "THREADS: '$1' must be a positive integer"
  echo "$1"
}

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

# ---- the drivers' shared options (render_tiles.sh, animate.sh)
# tl_defaults: the options both drivers take, from the environment the
# Makefile passes (QUALITY, SIZE, ENGINE, HOSTS, THREADS, BUILD) or empty.
tl_defaults() {
  SCENE="" QUALITY=${QUALITY:-preview} INI="" SIZE=${SIZE:-} ENGINE=${ENGINE:-parallel} HOSTS=${HOSTS:-}
  SSH_CMD=${TILES_SSH:-} REMOTE_DIR="" JOBS="" THREADS=${THREADS:-} RETRIES=3 POV="" ASSETS="" ASSETS_SET=0
  POVOPTS="" JOBDIR="" BUILD=${BUILD:-build} DRY=0 WAIT=0 STAGE="" TL_QUIET=0
}

# tl_parse_options DRIVER_OPTION "$@": parses the shared options into the
# globals of tl_defaults; an option with a value that is not shared goes to
# `DRIVER_OPTION OPT VALUE`, which returns 1 when it does not know it.
# --help prints the driver's header comment (up to its `set -` line).
tl_parse_options() {
  local driver_option=$1 opt val; shift
  while [ $# -gt 0 ]; do
    opt=$1
    case $opt in
      --dry-run) DRY=1; shift; continue ;;
      --wait) WAIT=1; shift; continue ;;
      -q) TL_QUIET=1; shift; continue ;;
      -h|--help) sed -n '2,/^set -/p' "$0" | sed -e '$d' -e 's/^# \{0,1\}//'; exit "$TL_OK" ;;
      --*) ;;
      -*) tl_die "$opt: unknown option (see --help)" ;;
      *) [ -z "$SCENE" ] || tl_die "$opt: only one scene may be given"; SCENE=$1; shift; continue ;;
    esac
    [ $# -ge 2 ] || tl_die "$opt: needs a value (see --help)"
    val=$2; shift 2
    case $opt in
      --quality) QUALITY=$val ;; --ini) INI=$val ;; --size) SIZE=$val ;; --engine) ENGINE=$val ;;
      --hosts) HOSTS=$val ;; --ssh) SSH_CMD=$val ;; --remote-dir) REMOTE_DIR=$val ;; --jobs) JOBS=$val ;;
      --threads) THREADS=$val ;; --retries) RETRIES=$val ;; --pov) POV=$val ;;
      --assets) ASSETS=$val ASSETS_SET=1 ;; --povray-opts) POVOPTS=$val ;; --jobdir) JOBDIR=$val ;;
      --build) BUILD=$val ;; --stage) STAGE=$val ;;
      *) "$driver_option" "$opt" "$val" || tl_die "$opt: unknown option (see --help)" ;;
    esac
  done
  BUILD=$(tl_build_dir "$BUILD")
}

# tl_check_scene: checks and completes SCENE, POV, ASSETS (unless
# ASSETS_SET=1) and QUALITY.
tl_check_scene() {
  [ -n "$SCENE$POV" ] || tl_die "SCENE: give a scene name (scenes/SCENE.pov) or --pov FILE"
  if [ -n "$POV" ]; then
    [ -f "$POV" ] || tl_die "--pov: $POV: no such file"
    POV=$(cd "$(dirname "$POV")" && pwd)/$(basename "$POV")
    [ -n "$SCENE" ] || SCENE=$(basename "$POV" .pov)
    [ "$ASSETS_SET" = 1 ] || ASSETS=$(dirname "$POV")
  else
    POV="$TL_REPO/scenes/$SCENE.pov"
    [ -f "$POV" ] || tl_die "SCENE: scenes/$SCENE.pov does not exist (scenes: $(tl_scenes))"
  fi
  [[ $SCENE =~ ^[A-Za-z0-9_.-]+$ ]] || tl_die "SCENE: '$SCENE' may contain only letters, digits, '_', '-', '.'"
  case $QUALITY in draft|preview|final) ;; *) tl_die "QUALITY: '$QUALITY' must be draft, preview or final" ;; esac
}

# tl_check_job: the checks both drivers make after tl_check_scene; sets W, H
# (SIZE, else the ini's), INI (the preset unless --ini), THREADS (1 per job
# unless given: the engine runs one job per core) and PRETRACE_THREADS
# (THREADS if given, else every core: the pretrace is one job alone).
tl_check_job() {
  case $ENGINE in parallel|slurm) ;; *) tl_die "ENGINE: '$ENGINE' must be parallel or slurm" ;; esac
  PRETRACE_THREADS=$THREADS  # empty: resolved where the pretrace runs (a Slurm node may differ)
  [ -z "$THREADS" ] || tl_threads "$THREADS" >/dev/null
  THREADS=$(tl_threads "${THREADS:-1}")
  [[ $RETRIES =~ ^[1-9][0-9]*$ ]] || tl_die "--retries: '$RETRIES' must be a positive integer"
  [ -z "$JOBS" ] || [[ $JOBS =~ ^[1-9][0-9]*$ ]] || tl_die "--jobs: '$JOBS' must be a positive integer"
  [ "$ENGINE" = slurm ] && [ -n "$HOSTS" ] && tl_die "HOSTS: Slurm chooses the hosts; use HOSTS with ENGINE=parallel"
  command -v povray >/dev/null || tl_die "povray: not installed (make deps-tiles)"
  if [ -n "$INI" ]; then
    [ -f "$INI" ] || tl_die "--ini: $INI: no such file"
  else
    INI=$(tl_quality_ini "$QUALITY")
  fi
  if [ -n "$SIZE" ]; then
    tl_parse_size SIZE "$SIZE"
  elif [ -n "$INI" ] && read -r TL_W TL_H < <(tl_ini_size "$INI"); then :
  else
    tl_die "SIZE: not given and ${INI:-no quality preset} sets no Width/Height"
  fi
  W=$TL_W H=$TL_H
}

# tl_assets JOBDIR: the generated includes and image maps of a repository
# scene, once for the whole image, into JOBDIR/assets (ASSETS).
tl_assets() {
  if [ "$ASSETS_SET" = 0 ] && [ "$POV" = "$TL_REPO/scenes/$SCENE.pov" ]; then
    ASSETS="$1/assets"
    tl_generate_assets "$SCENE" "$W" "$H" "$ASSETS" "$BUILD/bin/glassgen"
  fi
  [ -z "$ASSETS" ] || [ -d "$ASSETS" ] || tl_die "--assets: $ASSETS: no such folder"
}

# tl_job_ini DRIVER WHAT [LINE...]: job.ini's text: the preset (or the
# quality contract's Declare), then size, library paths, threads, the LINEs
# and --povray-opts.
tl_job_ini() {
  local driver=$1 what=$2 s; shift 2
  echo "; job.ini: written by scripts/$driver for $SCENE ${W}x$H, $what"
  if [ -n "$INI" ]; then
    echo "; from $INI"
    cat "$INI"
  else
    echo "Declare=Quality=$(tl_quality_number "$QUALITY")"
  fi
  printf '%s\n' "Input_File_Name=$(basename "$POV")" "Width=$W" "Height=$H" Library_Path=lib/pov \
    Library_Path=lib/scenes Library_Path=/usr/share/povray-3.7/include Display=Off Pause_When_Done=Off \
    Output_File_Type=N "Work_Threads=$THREADS" "$@"
  for s in $POVOPTS; do echo "$s"; done
}

# tl_stage DRIVER: for --stage, reads the prepared job's config.sh (the
# settings the driver wrote; --out or --out-dir given now win).
tl_stage() {
  [ -n "$JOBDIR" ] && [ -f "$JOBDIR/config.sh" ] || tl_die "--stage: needs --jobdir of a prepared job"
  source "$JOBDIR/config.sh"
}

# tl_run_jobs DRIVER WHAT NTODO NTOTAL PRETRACE OUT: runs the jobs of
# todo.txt: as a Slurm job (ENGINE=slurm: writes and runs submit.sh, then
# exits), not at all (--dry-run: exits), or through GNU parallel here or on
# HOSTS. Sets JOBS_S (wall seconds of the parallel phase).
tl_run_jobs() {
  local driver=$1 what=$2 ntodo=$3 ntotal=$4 pre=$5 out=$6 failed=0 t0
  if [ "$ENGINE" = slurm ]; then
    tl_slurm_job "$JOBDIR" "$TL_REPO/scripts/$driver" "$SCENE" "$BUILD" "$THREADS" "$RETRIES" "$JOBS" "$pre" \
      "$ntodo" "$out"
    if [ "$DRY" = 1 ] || ! command -v sbatch >/dev/null; then
      tl_log "${driver%.sh}: Slurm job ready, $ntodo of $ntotal $what to render: run $JOBDIR/submit.sh on the cluster"
      [ "$DRY" = 1 ] || tl_log "${driver%.sh}: (sbatch is not installed here, so nothing was submitted)"
      exit "$TL_OK"
    fi
    WAIT=$( [ "$WAIT" = 1 ] && echo 1 ) "$JOBDIR/submit.sh" || tl_die "sbatch: $JOBDIR/submit.sh failed" "$TL_FAILED"
    exit "$TL_OK"
  fi
  if [ "$DRY" = 1 ]; then
    tl_log "${driver%.sh}: job ready, $ntodo of $ntotal $what to render: $JOBDIR"
    exit "$TL_OK"
  fi
  [ "$pre" = on ] && pretrace
  t0=$(tl_now)
  if [ "$ntodo" -gt 0 ]; then
    tl_log "${driver%.sh}: $ntodo of $ntotal $what of $SCENE ${W}x$H through GNU parallel on ${HOSTS:-this machine}"
    tl_run_parallel "$JOBDIR" "$RETRIES" "$JOBS" "$HOSTS" "$SSH_CMD" "$REMOTE_DIR" || failed=$?
    [ -n "$HOSTS" ] && [ "$failed" = 0 ] && tl_clean_remote "$HOSTS" "$SSH_CMD" "$REMOTE_DIR"
    [ "$failed" = 0 ] || tl_log "${driver%.sh}: $failed of $what still failed after $RETRIES attempts"
  else
    tl_log "${driver%.sh}: all $ntotal $what already rendered"
  fi
  JOBS_S=$(tl_elapsed "$t0")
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
  mkdir -p "$dest/.stamps" || tl_die "$dest: cannot create" "$TL_CANNOT_WRITE"
  local formats=png,inc,json layers=1
  local help; help=$("$bin" window --help 2>/dev/null || true)  # (no pipe into grep -q: SIGPIPE under pipefail)
  [[ $help == *--max-screen-px* ]] || { formats=inc,json layers=0; }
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
    "${cmd[@]}" -q || tl_die "$windows: line $n: glassgen window failed" "$TL_FAILED"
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
  rm -rf "$new" && mkdir -p "$new/lib" "$jobdir/out" || tl_die "$jobdir: cannot create the job folder" "$TL_CANNOT_WRITE"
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
  command -v parallel >/dev/null || tl_die "parallel: GNU parallel is not installed (make deps-tiles)"
  local -a p=(parallel --will-cite --retries "$retries" --joblog "$jobdir/joblog" --halt never)
  [ -n "$jobs" ] && p+=(-j "$jobs")
  if [ -n "$hosts" ]; then
    command -v rsync >/dev/null || tl_die "rsync: needed by parallel --sshlogin (make deps-tiles)"
    [ -f "$jobdir/bundle.tar.gz" ] || tar -C "$jobdir" -czf "$jobdir/bundle.tar.gz" bundle ||
      tl_die "$jobdir/bundle.tar.gz: cannot write" "$TL_CANNOT_WRITE"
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
# OUT: copies scripts/slurm_job.sh into JOBDIR with its settings in
# JOBDIR/slurm_job.env (values quoted with printf %q, so any path works) and
# writes JOBDIR/submit.sh, which submits: the pretrace (PRETRACE=on), then
# an array of NTODO tasks (at most MAXPAR at a time) after it succeeded, then
# `DRIVER --stage finish` after the array ended in any state (so that it
# names missing results). Paths go to sbatch as quoted arguments.
tl_slurm_job() {
  local jobdir=$1 driver=$2 scene=$3 build=$4 threads=$5 retries=$6 maxpar=$7 pre=$8 ntodo=$9 out=${10}
  local q_jobdir; q_jobdir=$(printf %q "$jobdir")
  cp -p "$TL_REPO/scripts/slurm_job.sh" "$jobdir/slurm_job.sh" && chmod +x "$jobdir/slurm_job.sh" ||
    tl_die "$jobdir/slurm_job.sh: cannot write" "$TL_CANNOT_WRITE"
  {
    echo "# slurm_job.env: written by $(basename "$driver"); read by slurm_job.sh"
    printf 'DRIVER=%q\nBUILD=%q\nJOBDIR=%q\nRETRIES=%q\n' "$driver" "$build" "$jobdir" "$retries"
  } > "$jobdir/slurm_job.env" || tl_die "$jobdir/slurm_job.env: cannot write" "$TL_CANNOT_WRITE"
  mkdir -p "$jobdir/slurm" || tl_die "$jobdir/slurm: cannot create" "$TL_CANNOT_WRITE"
  {
    echo "#!/bin/bash"
    echo "# submit.sh: written by $(basename "$driver"); submits the $scene job to Slurm (sbatch)"
    echo "set -euo pipefail"
    echo "cd $q_jobdir"
    echo "sb=(sbatch --parsable --chdir=$q_jobdir --output=$(printf %q "$jobdir/slurm/%x-%A_%a.out")" \
         "--cpus-per-task=$threads)"
    echo 'dep="" pre="" arr=""'
    if [ "$pre" = on ]; then
      echo 'pre=$("${sb[@]}" --job-name=glassgen-'"$scene"'-pretrace ./slurm_job.sh pretrace)'
      echo 'dep="--dependency=afterok:$pre"'
    fi
    if [ "$ntodo" -gt 0 ]; then
      echo 'arr=$("${sb[@]}" $dep --job-name=glassgen-'"$scene"' --array=0-'"$((ntodo - 1))${maxpar:+%$maxpar}"' ./slurm_job.sh task)'
      echo 'dep="--dependency=afterany:$arr"  # the last step runs, and names anything missing'
    fi
    echo '# WAIT=1: block until the last step has ended, and exit with its status'
    echo 'fin=$("${sb[@]}" ${WAIT:+--wait} $dep --job-name=glassgen-'"$scene"'-finish ./slurm_job.sh finish)'
    echo 'echo "submitted: ${pre:+pretrace $pre, }array ${arr:-none}, finish $fin -> "'"$(printf %q "$out")"
  } > "$jobdir/submit.sh" && chmod +x "$jobdir/submit.sh" || tl_die "$jobdir/submit.sh: cannot write" "$TL_CANNOT_WRITE"
}
