"""generator/bench/curves_bench.py: --lines curved against straight lines.

For each window (50 mm cells, jitter 1, every format): process CPU time of
the whole run (user + sys, /usr/bin/time, --threads 1) curved over straight;
NAME.inc + NAME_came.inc bytes and POV-Ray's parse time of the window
(a 32x32 render of it alone); the lead layer's width spread (bin/lead_width
on NAME_lead.png: coefficient of variation); the cut layer's inset error
(tests/tools/curves_check.py: SVG templates read with svgelements, distance
to the shared curves less the allowance, largest; needs the test venv); and
the flags (summary line: small, narrow, acute, short edges, tight curves,
deep curves, necks) with --fix-small none and with the default (nudge).
QUICK: one 400x600 window.
"""
import json
import os
import re
import shutil
import subprocess

FLAGS = re.compile(r"cuttability: (\d+) small .*?, (\d+) narrow .*?, (\d+) acute .*?, (\d+) short edges"
                   r"(?:.*?, (\d+) tight curves .*?, (\d+) deep curves .*?, (\d+) necks)?")
PARSE = re.compile(r"Parse Time:\s+(\d+) hours\s+(\d+) minutes\s+([\d.]+) seconds")


def _run(ctx, work, size, lines, fix):
    shutil.rmtree(work, ignore_errors=True)
    os.makedirs(work, exist_ok=True)
    cmd = [os.path.join(ctx["build"], "bin", "glassgen"), "window", "--name", "W", "--size", size, "--cell", "50",
           "--jitter", "1", "--lines", lines, "--formats", "json,png,inc,svg,dxf,pdf,bom", "--fix-small", fix,
           "--threads", "1", "--out", work]
    out, err, wall, rss = ctx["timed"](cmd, timeout=1800)
    m = FLAGS.search(out)
    flags = sum(int(g) for g in m.groups() if g) if m else -1
    return ctx["last_cpu"][0], flags


def _inc(ctx, work):
    size = sum(os.path.getsize(os.path.join(work, f)) for f in ("W.inc", "W_came.inc") if os.path.exists(os.path.join(work, f)))
    with open(os.path.join(work, "t.pov"), "w") as f:
        f.write('#version 3.7;\nglobal_settings { assumed_gamma 1 }\n#include "stainedglass.inc"\n#include "W.inc"\n'
                "camera { orthographic location <W_Width / 2, W_Height / 2, -100> right W_Width * x up W_Height * y }\n"
                "background { rgb 1 }\nobject { W }\n")
    p = subprocess.run(["povray", "+It.pov", "+Ot.png", "+W32", "+H32", "-D", "+WT1",
                        "+L" + os.path.join(ctx["root"], "pov"), "+L/usr/share/povray-3.7/include"],
                       cwd=work, capture_output=True, text=True, timeout=900)
    m = PARSE.search(p.stderr + p.stdout)
    parse = float(m.group(3)) + 60 * int(m.group(2)) if m else float("nan")
    return size, parse


def _cv(ctx, work):
    with open(os.path.join(work, "W.json")) as f:
        ppm = json.load(f)["images"]["px_per_mm"]
    rc, out, err, _ = ctx["run"]([os.path.join(ctx["build"], "bin", "lead_width"), "--image",
                                  os.path.join(work, "W_lead.png"), "--px-per-mm", str(ppm), "--lead-above", "0.5"],
                                 timeout=900, check=False)
    row = out.strip().splitlines()[-1].split(",") if rc == 0 and out.strip() else []
    return float(row[4]) if len(row) > 4 else float("nan")


def _inset(ctx, work):
    py = os.path.join(ctx["build"], "venv", "bin", "python")
    tool = os.path.join(ctx["root"], "tests", "tools", "curves_check.py")
    if not os.path.exists(py):
        return float("nan")
    p = subprocess.run([py, tool, work, "W"], capture_output=True, text=True, timeout=900)
    try:
        return json.loads(p.stdout)["svg_inset_error_mm"]
    except (ValueError, KeyError):
        return float("nan")


def section(args, H, ctx):
    say, table = ctx["say"], ctx["table"]
    sizes = ["400x600"] if args.quick else ["600x900", "1500x1500"]
    work = os.path.join(args.out, "work", "curves")
    say("bench: --lines curved (sizes %s)" % sizes)
    rows = []
    for size in sizes:
        cpu_s, flags_s = _run(ctx, work, size, "straight", "auto")
        inc_s, parse_s = _inc(ctx, work)
        cv_s = _cv(ctx, work)
        _, flags_c0 = _run(ctx, work, size, "curved", "none")
        cpu_c, flags_c = _run(ctx, work, size, "curved", "auto")
        inc_c, parse_c = _inc(ctx, work)
        cv_c = _cv(ctx, work)
        inset = _inset(ctx, work)
        rows.append([size, "%.2f / %.2f = %.2fx" % (cpu_c, cpu_s, cpu_c / cpu_s if cpu_s > 0 else float("nan")),
                     "%.0f / %.0f KB" % (inc_c / 1024.0, inc_s / 1024.0), "%.2f / %.2f s" % (parse_c, parse_s),
                     "%.4f / %.4f" % (cv_c, cv_s), "%.1e" % inset, "%d -> %d (straight %d)" % (flags_c0, flags_c, flags_s)])
    shutil.rmtree(work, ignore_errors=True)
    tab = table(["window", "CPU s curved / straight", "NAME.inc + _came.inc", "POV-Ray parse", "lead width cv",
                 "cut inset error mm", "flags none -> fix-small"], rows)
    H["curves"] = tab
    return ("## Curved lead lines (--lines curved)\n\n"
            "Windows of 50 mm cells, jitter 1, every format (json, png, inc, svg, dxf, pdf, bom), --threads 1, "
            "curved (default --curve) against straight: process CPU time of the whole run (user + sys); the "
            "came include files' size and POV-Ray's parse time of the window alone; the lead layer's width "
            "spread (bin/lead_width on NAME_lead.png, cv); the SVG cut layer's inset error (svgelements, largest "
            "distance to the shared curves less the allowance); flags with --fix-small none and with the "
            "default nudge (curved: then eased curves).\n\n" + tab + "\n")
