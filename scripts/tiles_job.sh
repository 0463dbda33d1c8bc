#!/bin/bash
# tiles_job.sh NAME: one tile or frame of a render_tiles.sh / animate.sh job.
#
# Copied into the job folder as job.sh and run from there: locally, on a
# remote host (GNU parallel --workdir, with bundle.tar.gz shipped as a
# --basefile) or as a Slurm array task on a shared path. It renders the
# folder bundle/ (scene, generated includes and image maps, job.ini,
# radiosity samples) with POV-Ray, using the arguments on the line
# "NAME ARGS..." of jobs.txt, into out/NAME.png. The image appears only when
# POV-Ray succeeded (it renders to a temporary name first), so a killed or
# failed attempt leaves nothing that looks finished.
#   out/NAME.png       the render (a partial render is full-frame, black outside)
#   out/NAME.time      "wall user sys" seconds of the successful attempt
#   out/NAME.log       POV-Ray's output of the last attempt
#   out/NAME.attempts  attempts made in this folder
#   out/NAME.history   "attempt K host H exit C" per attempt (C: POV-Ray's
#                      exit status, 128+signal when it was killed)
# Exit codes (README): 0 done or already done, 2 broken job folder or a name
# not in jobs.txt, 3 out/ not writable, 4 POV-Ray failed or was killed.
set -euo pipefail
cd "$(dirname "$0")"
name=${1:?usage: job.sh NAME}
[ -s "out/$name.png" ] && { echo "job $name: already done"; exit 0; }
mkdir -p out || { echo "glassgen: $(pwd)/out: cannot create" >&2; exit 3; }

# A remote host receives the bundle as one archive; the first job unpacks it.
if [ ! -f bundle/.complete ] && [ -f bundle.tar.gz ]; then
  flock bundle.tar.gz -c '[ -f bundle/.complete ] || { rm -rf bundle && tar -xzf bundle.tar.gz; }' ||
    { echo "glassgen: $(pwd)/bundle.tar.gz: cannot unpack" >&2; exit 2; }
fi
[ -f bundle/.complete ] || { echo "glassgen: $(pwd)/bundle: missing or incomplete" >&2; exit 2; }
args=$(awk -v n="$name" '$1 == n { $1 = ""; print; found = 1; exit } END { exit !found }' jobs.txt) ||
  { echo "glassgen: $(pwd)/jobs.txt: job $name is not listed" >&2; exit 2; }

attempt=$(( $(cat "out/$name.attempts" 2>/dev/null || echo 0) + 1 ))
echo "$attempt" > "out/$name.attempts"
partial="out/.$name.partial.png"
rm -f "$partial" "out/$name.time.part"
rc=0
# shellcheck disable=SC2086  # args are POV-Ray switches without spaces
(cd bundle && /usr/bin/time -f "%e %U %S" -o "../out/$name.time.part" \
   povray job.ini $args "+O../$partial" > "../out/$name.log" 2>&1) || rc=$?
echo "attempt $attempt host $(hostname) exit $rc" >> "out/$name.history"
if [ "$rc" = 0 ] && [ -s "$partial" ]; then
  tail -n 1 "out/$name.time.part" > "out/$name.time"
  rm -f "out/$name.time.part" "$partial.pov-state"
  mv -f "$partial" "out/$name.png"
  exit 0
fi
rm -f "$partial" "$partial.pov-state" "out/$name.time.part"
echo "job $name: attempt $attempt failed with exit $rc (log: $(pwd)/out/$name.log)" >&2
exit 4
