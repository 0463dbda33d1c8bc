"""generator/bench/nudge_bench.py: --fix-small nudge, flags before and after.

Flags per 1000 pieces (small + narrow + acute + short edges, as the summary
line counts them) before (--fix-small none) and after (--fix-small nudge) on
jittered windows of 50 mm cells, jitters 0.5, 0.75, 1, several seeds; the
largest and mean site move (mm); the nudge's process CPU time (user + sys,
/usr/bin/time) over the same run without it; and `glassgen verify` on every
nudged layout. QUICK: one 400x600 window (~100 pieces) per jitter.
"""
import json
import os
import re
import shutil

JITTERS = (0.5, 0.75, 1.0)
CUT = re.compile(r"cuttability: (\d+) small .*?, (\d+) narrow .*?, (\d+) acute .*?, (\d+) short edges")
PIECES = re.compile(r", (\d+) pieces \(")
MOVED = re.compile(r"nudge moved (\d+) sites \(largest ([\d.]+) mm, mean ([\d.]+) mm")


def _window(ctx, work, size, jitter, seed, mode):
    shutil.rmtree(work, ignore_errors=True)
    os.makedirs(work, exist_ok=True)
    cmd = [os.path.join(ctx["build"], "bin", "glassgen"), "window", "--size", size, "--cell", "50",
           "--jitter", "%g" % jitter, "--seed", str(seed), "--formats", "json,svg", "--fix-small", mode,
           "--threads", "1", "--out", work]
    out, err, wall, rss = ctx["timed"](cmd, timeout=1800)
    cut = CUT.search(out)
    pieces = PIECES.search(out)
    if not cut or not pieces:
        raise RuntimeError("nudge bench: no cuttability summary in: " + out + err)
    flags = sum(int(g) for g in cut.groups())
    m = MOVED.search(out)
    moved = (int(m.group(1)), float(m.group(2)), float(m.group(3))) if m else (0, 0.0, 0.0)
    with open(os.path.join(work, "Window.json")) as f:  # flag bits per piece (a short edge flags both pieces)
        bits = sum(len([x for x in c.get("cut_flags", "").split(",") if x]) for c in json.load(f)["cells"])
    return int(pieces.group(1)), (flags, bits), moved, ctx["last_cpu"][0]


def _verify(ctx, work):
    rc, out, err, _ = ctx["run"]([os.path.join(ctx["build"], "bin", "glassgen"), "verify",
                                  os.path.join(work, "Window.json")], timeout=900, check=False)
    return rc == 0


def section(args, H, ctx):
    """Returns the markdown section; puts the table into H["nudge"]."""
    say, table = ctx["say"], ctx["table"]
    sizes, seeds = (["400x600"], [1]) if args.quick else (["600x900", "1500x1500"], [1, 2, 3])
    work = os.path.join(args.out, "work", "nudge")
    say("bench: --fix-small nudge (jitters %s, sizes %s, seeds %s)" % (JITTERS, sizes, seeds))
    rows = []
    for j in JITTERS:
        pieces = before = after = moved = bits0 = bits1 = 0
        largest = mean_sum = 0.0
        cpu_none = cpu_nudge = 0.0
        verified = True
        for size in sizes:
            for seed in seeds:
                n0, f0, _, c0 = _window(ctx, work, size, j, seed, "none")
                n1, f1, mv, c1 = _window(ctx, work, size, j, seed, "nudge")
                verified = verified and _verify(ctx, work)
                pieces += n0
                before += f0[0]
                after += f1[0] * n0 / max(n1, 1)
                bits0 += f0[1]
                bits1 += f1[1] * n0 / max(n1, 1)
                moved += mv[0]
                largest = max(largest, mv[1])
                mean_sum += mv[2] * mv[0]
                cpu_none += c0
                cpu_nudge += c1
        rows.append(["%g" % j, str(pieces), "%.0f" % (1000.0 * before / pieces), "%.0f" % (1000.0 * after / pieces),
                     "%.0f -> %.0f" % (1000.0 * bits0 / pieces, 1000.0 * bits1 / pieces),
                     str(moved), "%.1f" % largest, "%.1f" % (mean_sum / moved if moved else 0.0),
                     "%.2f" % (cpu_nudge - cpu_none), "yes" if verified else "NO"])
    shutil.rmtree(work, ignore_errors=True)
    tab = table(["jitter", "pieces", "flags / 1000 before", "flags / 1000 after", "piece flags / 1000", "sites moved",
                 "largest move mm", "mean move mm", "nudge CPU s", "verify agrees"], rows)
    H["nudge"] = tab
    return ("## Cuttable by construction: --fix-small nudge\n\n"
            "Windows of 50 mm cells (%s; seeds %s), default limits (--min-piece 200 mm2, --min-width 12 mm, "
            "--min-angle 30 deg, --min-edge = --came 6.35 mm). Flags = small + narrow + acute pieces + short "
            "lead edges, as the summary line counts them, per 1000 pieces; piece flags: the flag bits of every "
            "piece (`cut_flags` in NAME.json; a short edge flags both its pieces); before: --fix-small none, after: "
            "--fix-small nudge. Moves are distances from the hashed site, mm. Nudge CPU = process CPU time "
            "(user + sys) with nudge minus without, summed over the windows. `glassgen verify` recomputes the "
            "cells from NAME.json (lattice.moved) with CGAL.\n\n" % (", ".join(sizes), ", ".join(map(str, seeds)))
            + tab + "\n")
