#!/usr/bin/env python3
"""generator/bench/report.py: runs glassgen's benchmarks and writes report.md.

Called by generator/bench/run.sh (`make bench`). Every number in the report
is measured in this run on this machine (named at the top); sections whose
inputs are missing say "not measured" and why. Outputs in --out:
report.md, *.png plots, data/ (CSV and .dat files), work/ (scratch).
"""
import argparse
import json
import math
import os
import re
import shutil
import subprocess
import sys
import time

ARGS = None
LAST_CPU = [float("nan")]


def say(msg):
    print(msg, flush=True)


def run(cmd, timeout=900, env=None, cwd=None, check=True):
    """Runs cmd (list); returns (rc, stdout, stderr, seconds)."""
    t0 = time.monotonic()
    e = dict(os.environ)
    if env:
        e.update(env)
    p = subprocess.run(cmd, capture_output=True, text=True, timeout=timeout, env=e, cwd=cwd)
    dt = time.monotonic() - t0
    if check and p.returncode != 0:
        errs = [l for l in p.stderr.splitlines() if re.search(r"rror|Parse Error|line \d+", l)
                and "user configuration" not in l]
        raise RuntimeError("%s: exit %d: %s" % (" ".join(cmd[:6]), p.returncode,
                                                "\n".join(errs[:8]) or p.stderr.strip()[-800:]))
    return p.returncode, p.stdout, p.stderr, dt


def timed(cmd, timeout=900, cwd=None, check=True):
    """Runs cmd under /usr/bin/time -v; returns (stdout, stderr, wall s, peak RSS MB).
    The process CPU time (user + sys) of the last call is in LAST_CPU[0]."""
    rc, out, err, dt = run(["/usr/bin/time", "-v"] + cmd, timeout=timeout, cwd=cwd, check=check)
    m = re.search(r"Maximum resident set size \(kbytes\): (\d+)", err)
    rss = int(m.group(1)) / 1024.0 if m else float("nan")
    u = re.search(r"User time \(seconds\): ([\d.]+)", err)
    sy = re.search(r"System time \(seconds\): ([\d.]+)", err)
    LAST_CPU[0] = (float(u.group(1)) if u else float("nan")) + (float(sy.group(1)) if sy else 0.0)
    return out, err, dt, rss


def fit_exponent(xs, ys):
    """Least-squares slope of log y against log x."""
    pts = [(math.log(x), math.log(y)) for x, y in zip(xs, ys) if x > 0 and y > 0]
    if len(pts) < 2:
        return float("nan")
    mx = sum(p[0] for p in pts) / len(pts)
    my = sum(p[1] for p in pts) / len(pts)
    sxx = sum((p[0] - mx) ** 2 for p in pts)
    sxy = sum((p[0] - mx) * (p[1] - my) for p in pts)
    return sxy / sxx if sxx > 0 else float("nan")


def fmt_rate(r):
    if r >= 1e6:
        return "%.2f M/s" % (r / 1e6)
    return "%.0f k/s" % (r / 1e3)


def fmt_n(n):
    n = float(n)
    e = int(round(math.log10(n))) if n > 0 else 0
    return "1e%d" % e if abs(n - 10 ** e) < 1e-9 * n else "%g" % n


def table(header, rows):
    out = "| " + " | ".join(header) + " |\n|" + "|".join("---" for _ in header) + "|\n"
    for r in rows:
        out += "| " + " | ".join(str(c) for c in r) + " |\n"
    return out


def gnuplot(script, name):
    path = os.path.join(ARGS.out, "data", name + ".gp")
    png = os.path.join(ARGS.out, name + ".png")
    with open(path, "w") as f:
        f.write("set terminal pngcairo size 900,540 font 'DejaVu Sans,11'\nset output '%s'\n" % png)
        f.write("set grid\nset key left top\n" + script)
    run(["gnuplot", path], timeout=60)
    return os.path.basename(png)


def write_dat(name, header, rows):
    path = os.path.join(ARGS.out, "data", name)
    with open(path, "w") as f:
        f.write("# " + " ".join(header) + "\n")
        for r in rows:
            f.write(" ".join(str(c) for c in r) + "\n")
    return path


def mem_available_gb():
    try:
        with open("/proc/meminfo") as f:
            for line in f:
                if line.startswith("MemAvailable:"):
                    return int(line.split()[1]) / 1024.0 / 1024.0
    except OSError:
        pass
    return 0.0


def machine():
    model, cores = "unknown CPU", os.cpu_count()
    try:
        _, out, _, _ = run(["lscpu"], timeout=10)
        m = re.search(r"Model name:\s*(.+)", out)
        if m:
            model = m.group(1).strip()
    except Exception:
        pass
    mem = 0.0
    with open("/proc/meminfo") as f:
        for line in f:
            if line.startswith("MemTotal:"):
                mem = int(line.split()[1]) / 1024.0 / 1024.0
    load = os.getloadavg()[0]
    try:
        _, rev, _, _ = run(["git", "-C", ARGS.root, "rev-parse", "--short", "HEAD"], timeout=10)
        rev = rev.strip()
    except Exception:
        rev = "?"
    try:
        _, pv, pe, _ = run(["povray", "--version"], timeout=10, check=False)
        pv = (pv or "") + (pe or "")
    except Exception:
        pv = ""
    m = re.search(r"POV-Ray,? [Vv]ersion (\S+)|POV-Ray (\d\S+)", pv)
    return {"model": model, "cores": cores, "mem_gb": mem, "load": load, "rev": rev,
            "povray": (m.group(1) or m.group(2)) if m else "?"}


# ---------------------------------------------------------------- 1. cells
def section_cells(H):
    sizes = [1e4, 1e5] if ARGS.quick else [1e4, 1e5, 1e6]
    if not ARGS.quick and mem_available_gb() > 14:
        sizes.append(1e7)
    data = os.path.join(ARGS.out, "data")
    cmd = [os.path.join(ARGS.build, "bin", "cells_bench"), "--sizes", ",".join("%g" % s for s in sizes),
           "--reps", "1" if ARGS.quick else "3", "--texel-cells", "150" if ARGS.quick else "1000",
           "--texels-per-cell", "8", "--out", data]
    say("bench: cells: glassgen vs CGAL, %s cells" % ", ".join(fmt_n(s) for s in sizes))
    rc, out, err, dt = run(cmd, timeout=1200, check=False)
    if rc not in (0, 1):
        return "## 1. Cells: glassgen against CGAL\n\nnot measured: cells_bench failed: %s\n\n" % err.strip()[-400:]
    rows = {}
    for line in open(os.path.join(data, "cells.csv")).read().splitlines()[1:]:
        target, cells, method, threads, secs, rate, cpu, agree = line.split(",")
        # [2]: cells/s by process CPU time for 1 thread (robust on a shared machine), by wall time for 2.
        r = int(cells) / float(cpu) if int(threads) == 1 else float(rate)
        rows[(float(target), method, int(threads))] = (int(cells), float(secs), r, agree, float(rate))
    three = {}
    for line in open(os.path.join(data, "threebythree.csv")).read().splitlines()[1:]:
        target, cells, overlap, differ = line.split(",")
        three[float(target)] = (float(overlap), float(differ))
    tex = open(os.path.join(data, "texels.csv")).read().splitlines()[1].split(",")
    texels, wrong, share, ns5, ns3 = int(tex[0]), int(tex[1]), float(tex[2]), float(tex[3]), float(tex[4])
    head = ["cells", "glassgen 1 thread", "glassgen 2 threads", "CGAL (1 thread)", "ratio 1 thread",
            "ratio 2 threads", "same cells and neighbours"]
    wall_rows = []
    body, dat = [], []
    for s in sizes:
        g1, g2, c = rows[(s, "glassgen", 1)], rows[(s, "glassgen", 2)], rows[(s, "cgal", 1)]
        body.append([fmt_n(s), fmt_rate(g1[2]), fmt_rate(g2[2]), fmt_rate(c[2]), "%.1fx" % (g1[2] / c[2]),
                     "%.1fx" % (g2[2] / c[2]), c[3]])
        wall_rows.append([fmt_n(s), fmt_rate(g1[4]), fmt_rate(g2[4]), fmt_rate(c[4]), "%.1fx" % (g1[4] / c[4]),
                          "%.1fx" % (g2[4] / c[4])])
        nan = (0, 0, float("nan"))  # the 3x3 variant stops at 1e6 cells (cells_bench.cpp)
        t1, t2 = rows.get((s, "glassgen-3x3", 1), nan), rows.get((s, "glassgen-3x3", 2), nan)
        dat.append([g1[0], g1[2], g2[2], c[2], t1[2], t2[2]])
    H["cells"] = table(head, body)
    H["exp_bench"] = fit_exponent([rows[(s, "glassgen", 1)][0] for s in sizes],
                                  [rows[(s, "glassgen", 1)][0] / rows[(s, "glassgen", 1)][2] for s in sizes])
    H["exp_cgal"] = fit_exponent([rows[(s, "cgal", 1)][0] for s in sizes],
                                 [rows[(s, "cgal", 1)][0] / rows[(s, "cgal", 1)][2] for s in sizes])
    write_dat("cells.dat", ["cells", "glassgen1", "glassgen2", "cgal", "g3x3_1", "g3x3_2"], dat)
    plot = gnuplot(
        "set logscale xy\nset autoscale xfix\nset offsets graph 0.05, graph 0.05, 0, 0\nset xlabel 'cells'\nset ylabel 'cells per second'\n"
        "set title 'Cells: glassgen (exact) vs CGAL Delaunay + dual + clip'\n"
        "set key right bottom\n"
        "plot '%s' u 1:2 w lp lw 2 t 'glassgen, 1 thread', '' u 1:3 w lp lw 2 t 'glassgen, 2 threads', "
        "'' u 1:4 w lp lw 2 t 'CGAL, 1 thread', '' u 1:5 w lp dt 2 t 'glassgen 3x3 (wrong), 1 thread', "
        "'' u 1:6 w lp dt 2 t 'glassgen 3x3 (wrong), 2 threads'\n" % os.path.join(data, "cells.dat"),
        "cells_throughput")
    H["cells_plot"] = plot
    s = "## 1. Cells: glassgen against CGAL\n\n"
    s += ("Square rect windows of N lattice cells (50 mm, jitter 1, seed 1). glassgen: `ComputeCells` "
          "(exact neighbour search); CGAL: `ComputeCellsCgal` (Delaunay_triangulation_2 with Epick of the "
          "same sites + a 6-cell margin, dual cells, clipped to the same outline), the same Layout out. "
          "Best of %s runs (one run when a run takes > 4 s). *ratio* = glassgen cells/s / CGAL cells/s (CGAL on "
          "1 thread). 1-thread rates are cells per second of process CPU time, so other work on a shared machine "
          "does not skew them; 2-thread rates are wall time. The last column compares the two cell sets and "
          "every neighbour set by lattice index.\n\n"
          % ("1" if ARGS.quick else "3"))
    s += H["cells"] + ("\nExponent of CPU time against cells (%s to %s): glassgen **%.3f**, CGAL %.3f.\n"
                       % (fmt_n(sizes[0]), fmt_n(sizes[-1]), H["exp_bench"], H["exp_cgal"]))
    s += "\n![throughput](%s)\n\n" % plot
    s += "The same runs by wall time (load average %.1f now):\n\n" % os.getloadavg()[0]
    s += table(head[:6], wall_rows) + "\n"
    s += "### The 3x3-neighbour variant (`NeighborSearch::ThreeByThree`): fast but wrong\n\n"
    b3 = []
    sizes3 = [sz for sz in sizes if (sz, "glassgen-3x3", 1) in rows]
    for sz in sizes3:
        g1, t1, t2 = rows[(sz, "glassgen", 1)], rows[(sz, "glassgen-3x3", 1)], rows[(sz, "glassgen-3x3", 2)]
        ov, df = three[sz]
        b3.append([fmt_n(sz), fmt_rate(t1[2]), fmt_rate(t2[2]), "%.2fx" % (t1[2] / g1[2]),
                   "%.3g%%" % (100 * df), "%.3g%%" % (100 * ov)])
    s += table(["cells", "3x3, 1 thread", "3x3, 2 threads", "speed vs exact (1 thread)",
                "cells that differ", "window area claimed by a wrong cell"], b3)
    s += ("\nA cell built from its 8 lattice neighbours only misses Voronoi neighbours 2 or 3 lattice "
          "cells away, so it is too large and overlaps its neighbours; the last column is the overlap "
          "(sum of 3x3 areas minus the window area) over the window area, i.e. the share of texels a "
          "rasteriser of these polygons may give to a wrong cell.\n\n")
    s += ("Per texel instead (the seed shader's way: nearest site among the 3x3 lattice cells around the "
          "texel, against the exact nearest site among the 5x5 block): %d of %.3g texels wrong = **%.2g** "
          "(%d x %d lattice cells, 8 x 8 texels each, jitter 1); %.1f ns per texel for the 3x3 lookup, "
          "%.1f ns for the exact 5x5 lookup (1 thread, sites precomputed).\n\n"
          % (wrong, texels, share, 150 if ARGS.quick else 1000, 150 if ARGS.quick else 1000, ns3, ns5))
    H["three"] = (three[sizes3[-1]], rows[(sizes3[-1], "glassgen-3x3", 1)][2] / rows[(sizes3[-1], "glassgen", 1)][2],
                  share)
    if rc == 1:
        s += "**glassgen and CGAL disagree:** %s\n\n" % err.strip()[-400:]
    return s


# ------------------------------------------------------ 6. scaling, memory
def glassgen_run(args, outdir, timeout=900):
    cmd = [os.path.join(ARGS.build, "bin", "glassgen"), "window"] + args + ["--out", outdir]
    out, err, wall, rss = timed(cmd, timeout=timeout)
    m = re.search(r"(\d+) cells \(([\d.]+) s cells, ([\d.]+) s total\)", out)
    if not m:
        raise RuntimeError("glassgen: no summary line in: " + out + err)
    return int(m.group(1)), float(m.group(2)), float(m.group(3)), wall, rss


def section_scaling(H):
    work = os.path.join(ARGS.out, "work", "scaling")
    sizes_none = [1e3, 1e4, 3e4] if ARGS.quick else [1e3, 1e4, 1e5, 1e6, 1e7]
    if not ARGS.quick and mem_available_gb() < 10:
        sizes_none = sizes_none[:-1]
    sizes_json = [1e3, 1e4, 3e4] if ARGS.quick else [1e3, 1e4, 1e5, 1e6]
    say("bench: scaling and memory (--formats none to %s cells, json to %s)" % (fmt_n(sizes_none[-1]), fmt_n(sizes_json[-1])))
    rows, dat = [], []
    res = {}
    for fmt, sizes in (("none", sizes_none), ("json", sizes_json)):
        for n in sizes:
            side = round(math.sqrt(n)) * 50
            shutil.rmtree(work, ignore_errors=True)
            os.makedirs(work, exist_ok=True)
            cells, t_cells, t_total, wall, rss = glassgen_run(
                ["--size", "%dx%d" % (side, side), "--cell", "50", "--formats", fmt, "--threads", "1",
                 "--max-memory", "60000"], work, timeout=900)
            size_mb = sum(os.path.getsize(os.path.join(work, f)) for f in os.listdir(work)) / 1e6
            cpu = LAST_CPU[0]
            res[(fmt, n)] = (cells, t_cells, t_total, wall, rss, size_mb, cpu)
            rows.append([fmt, fmt_n(n), cells, "%.3f" % t_cells, "%.3f" % t_total, "%.2f" % wall, "%.2f" % cpu,
                         "%.0f" % rss,
                         "%.0f" % (rss * 1048576 / cells), "%.1f" % size_mb if fmt != "none" else "-"])
            dat.append([fmt, cells, t_cells, t_total, wall, rss])
    shutil.rmtree(work, ignore_errors=True)
    big = [n for n in sizes_none if n >= 1e4]
    exp_cells = fit_exponent([res[("none", n)][0] for n in big], [res[("none", n)][1] for n in big])
    exp_mem = fit_exponent([res[("none", n)][0] for n in big], [res[("none", n)][4] for n in big])
    bigj = [n for n in sizes_json if n >= 1e4]
    exp_json = fit_exponent([res[("json", n)][0] for n in bigj], [res[("json", n)][2] for n in bigj])
    # Process CPU minus the start-up (the smallest run's CPU), so fixed costs do not flatten the fit.
    base = res[("none", sizes_none[0])][6]
    exp_cpu = fit_exponent([res[("none", n)][0] for n in big], [res[("none", n)][6] - base for n in big])
    exp_cpu_json = fit_exponent([res[("json", n)][0] for n in bigj], [res[("json", n)][6] - base for n in bigj])

    def marginal(fmt, sizes):
        a, b = res[(fmt, sizes[-2])], res[(fmt, sizes[-1])]
        return (b[4] - a[4]) * 1048576 / (b[0] - a[0])
    mem_none, mem_json = marginal("none", sizes_none), marginal("json", sizes_json)
    H["mem"] = (mem_none, mem_json, fmt_n(sizes_none[-1]), fmt_n(sizes_json[-1]))
    H["exp"] = (exp_cells, exp_json, exp_cpu, exp_cpu_json)
    # Texels: the image layers (--formats png) of one window at growing resolution.
    tex_rows, tex_dat = [], []
    helptext = run([os.path.join(ARGS.build, "bin", "glassgen"), "window", "--help"], timeout=30)[1]
    exp_tex = float("nan")
    if "--px-per-mm" in helptext:
        ppms = [0.25, 0.5, 1] if ARGS.quick else [0.5, 1, 2, 4, 8]
        os.makedirs(work, exist_ok=True)
        glassgen_run(["--size", "600x900", "--cell", "50", "--formats", "none", "--threads", "1"], work)
        cpu0 = LAST_CPU[0]  # the same window without layers
        for r in ppms:
            os.makedirs(work, exist_ok=True)
            cells, t_cells, t_total, wall, rss = glassgen_run(
                ["--size", "600x900", "--cell", "50", "--formats", "png", "--px-per-mm", "%g" % r, "--threads", "1"],
                work)
            texels = round(600 * r) * round(900 * r)
            cpu = LAST_CPU[0]
            size_mb = sum(os.path.getsize(os.path.join(work, f)) for f in os.listdir(work)) / 1e6
            shutil.rmtree(work, ignore_errors=True)
            tex_rows.append(["%g" % r, "%.3g" % texels, "%.3f" % (t_total - t_cells), "%.2f" % cpu, "%.0f" % rss,
                             "%.1f" % size_mb, "%.1f" % (cpu * 1e9 / texels)])
            tex_dat.append([texels, max(1e-3, cpu - cpu0), rss])
        big = tex_dat[-3:]  # the three largest: start-up costs fade
        exp_tex = fit_exponent([d[0] for d in big], [d[1] for d in big])
    H["exp_tex"] = exp_tex
    write_dat("scaling.dat", ["format", "cells", "t_cells", "t_total", "wall", "rss_mb"], dat)
    none_dat = write_dat("scaling_none.dat", ["cells", "t_cells", "rss"],
                         [[res[("none", n)][0], res[("none", n)][1], res[("none", n)][4]] for n in sizes_none])
    json_dat = write_dat("scaling_json.dat", ["cells", "t_total", "rss"],
                         [[res[("json", n)][0], res[("json", n)][2], res[("json", n)][4]] for n in sizes_json])
    script = ("set logscale xy\nset autoscale xfix\nset offsets graph 0.05, graph 0.05, 0, 0\nset xlabel 'cells'\nset ylabel 'seconds (1 thread)'\nset y2label 'peak memory, MB'\n"
              "set y2tics\nset logscale y2\nset title 'Scaling: generator time and peak memory against cells'\n"
              "plot '%s' u 1:2 w lp lw 2 t 'cells time, --formats none (exponent %.3f)', "
              "'%s' u 1:2 w lp lw 2 t 'total time, --formats json (exponent %.3f)', "
              "'%s' u 1:3 axes x1y2 w lp dt 2 t 'peak RSS, none', '%s' u 1:3 axes x1y2 w lp dt 2 t 'peak RSS, json'\n"
              % (none_dat, exp_cells, json_dat, exp_json, none_dat, json_dat))
    plot = gnuplot(script, "scaling")
    s = "## 6. Scaling: generator time and peak memory\n\n"
    s += ("`glassgen window --size SxS --cell 50 --threads 1` under `/usr/bin/time -v`; *cells s* is the "
          "command's own cells time, *total s* includes writing, *wall s* includes start-up; bytes per cell = "
          "peak RSS / cells.\n\n")
    s += table(["formats", "target", "cells", "cells s", "total s", "wall s", "CPU s", "peak RSS MB", "bytes/cell",
                "files MB"], rows)
    s += ("\nFitted exponents (log-log least squares, sizes >= 1e4): cells time **%.3f**, process CPU time %.3f "
          "(minus the 1e3 run's start-up CPU), "
          "peak memory %.3f (--formats none); with json: total time **%.3f**, process CPU time %.3f. Aim: 1.0 "
          "within 0.05. Marginal memory per cell (between the two largest sizes): %.0f bytes (none), %.0f bytes "
          "(json). *CPU s* (user + sys of the whole command, 1 thread) is the robust figure on a shared machine.\n\n"
          % (exp_cells, exp_cpu, exp_mem, exp_json, exp_cpu_json, mem_none, mem_json))
    s += "![scaling](%s)\n\n" % plot
    if tex_rows:
        s += ("### Texels: image layers of a 600 x 900 mm window (--formats png)\n\n" +
              table(["px/mm", "texels", "layer s", "CPU s", "peak RSS MB", "PNG MB", "CPU ns/texel"], tex_rows) +
              "\nFitted exponent of the layers' CPU time (the command's minus the same window's with --formats none) "
              "against texels (the three largest): **%.3f**. *layer s* "
              "is the command's total minus its cells time (wall: colours, layers and the other stages); *CPU s* "
              "is the whole command's user + sys time, 1 thread.\n\n" % exp_tex)
    else:
        s += "Texels: not measured: this glassgen has no --px-per-mm (image layers).\n\n"
    return s


# ------------------------------------------------------------- 5. crackle
def povray(pov, cwd, out_png, w, h, extra, timeout=900):
    cmd = ["povray", "+I" + pov, "+O" + out_png, "+W%d" % w, "+H%d" % h, "-D", "-V",
           "+L" + os.path.join(ARGS.root, "pov"), "+L" + os.path.join(ARGS.root, "scenes"),
           "+L/usr/share/povray-3.7/include"] + extra
    out, err, wall, rss = timed(cmd, timeout=timeout, cwd=cwd)
    def t(label):
        m = re.search(label + r" Time:.*\(([\d.]+) seconds\)", err)
        return float(m.group(1)) if m else float("nan")
    if not os.path.exists(os.path.join(cwd, out_png)):
        raise RuntimeError("povray wrote no image: " + err[-600:])
    st = os.path.join(cwd, out_png + ".pov-state")
    if os.path.exists(st):
        os.remove(st)
    return t("Parse"), t("Trace"), wall, rss


def lead_width(args):
    _, out, _, _ = run([os.path.join(ARGS.build, "bin", "lead_width")] + args, timeout=300)
    f = out.strip().split(",")
    return {"samples": int(f[1]), "mean": float(f[2]), "sd": float(f[3]), "cv": float(f[4]), "p05": float(f[5]),
            "p50": float(f[6]), "p95": float(f[7]), "maxmin": float(f[8])}


def section_crackle(H):
    work = os.path.join(ARGS.out, "work", "crackle")
    shutil.rmtree(work, ignore_errors=True)
    os.makedirs(work)
    src = os.path.join(ARGS.root, "generator", "bench", "crackle", "crackle.pov")
    shutil.copy(src, work)
    ppm = 0.5 if ARGS.quick else 1.5
    W, H_, cell, came, lead_t = 600, 900, 50, 6.35, 0.10
    decl = ["Declare=Pane_W=%d" % W, "Declare=Pane_H=%d" % H_, "Declare=Cell=%d" % cell, "Declare=Lead_T=%g" % lead_t]
    say("bench: crackle anchor vs glassgen (lead width, trace time)")
    mw, mh = round(W * ppm), round(H_ * ppm)
    povray("crackle.pov", work, "crackle_flat.png", mw, mh, ["-A", "+WT2", "Declare=Measure=1"] + decl)
    shutil.copy(os.path.join(work, "crackle_flat.png"), os.path.join(ARGS.out, "crackle_flat.png"))
    crk = lead_width(["--image", os.path.join(work, "crackle_flat.png"), "--px-per-mm", "%g" % ppm, "--lead-below", "0.35"])
    rw, rh = (100, 150) if ARGS.quick else (640, 960)
    gg_args = ["--size", "%dx%d" % (W, H_), "--cell", str(cell), "--came", "%g" % came, "--threads", "1"]
    helptext = run([os.path.join(ARGS.build, "bin", "glassgen"), "window", "--help"], timeout=30)[1]
    layers = "--max-screen-px" in helptext
    glassgen_run(gg_args + ["--formats", "json"], work)
    ours_geo = lead_width(["--layout", os.path.join(work, "Window.json"), "--px-per-mm", "%g" % ppm, "--came", "%g" % came,
                           "--write-png", os.path.join(ARGS.out, "ours_lead_geometry.png")])
    ours_layer, t_ours = None, None
    reps = 1 if ARGS.quick else 2
    if layers:
        glassgen_run(gg_args + ["--formats", "png,inc,json", "--px-per-mm", "%g" % ppm], work)
        ours_layer = lead_width(["--image", os.path.join(work, "Window_lead.png"), "--px-per-mm", "%g" % ppm,
                                 "--lead-above", "0.5"])
        # For the timing: the map resolution --max-screen-px picks for this render (the window fills the height).
        glassgen_run(gg_args + ["--formats", "png,inc,json", "--max-screen-px", str(rh)], work)
        t_ours = min((povray("crackle.pov", work, "ours_lit.png", rw, rh, ["+A0.3", "+WT2", "Declare=Ours=1"] + decl)
                      for _ in range(reps)), key=lambda r: r[1])
        shutil.copy(os.path.join(work, "ours_lit.png"), os.path.join(ARGS.out, "ours_lit.png"))
    t_crk = min((povray("crackle.pov", work, "crackle_lit.png", rw, rh, ["+A0.3", "+WT2"] + decl) for _ in range(reps)),
                key=lambda r: r[1])
    shutil.copy(os.path.join(work, "crackle_lit.png"), os.path.join(ARGS.out, "crackle_lit.png"))
    H["crackle"] = (crk, ours_geo, ours_layer, t_crk, t_ours)
    rows = [["crackle (F2-F1 < %g cell)" % lead_t, crk["samples"], "%.2f" % crk["mean"], "%.2f" % crk["p05"],
             "%.2f" % crk["p95"], "**%.3f**" % crk["cv"], "%.1f" % crk["maxmin"]],
            ["glassgen geometry (cell inset by came/2)", ours_geo["samples"], "%.2f" % ours_geo["mean"],
             "%.2f" % ours_geo["p05"], "%.2f" % ours_geo["p95"], "**%.3f**" % ours_geo["cv"], "%.1f" % ours_geo["maxmin"]]]
    if ours_layer:
        rows.append(["glassgen lead layer (Window_lead.png > 0.5)", ours_layer["samples"], "%.2f" % ours_layer["mean"],
                     "%.2f" % ours_layer["p05"], "%.2f" % ours_layer["p95"], "**%.3f**" % ours_layer["cv"],
                     "%.1f" % ours_layer["maxmin"]])
    s = "## 5. What a POV-Ray user writes instead: `crackle`\n\n"
    s += ("`generator/bench/crackle/crackle.pov` is the crackle anchor scaled to a %d x %d mm pane: `crackle solid` "
          "cells, an F2-F1 border (`form <-1,1,0>`, lead where F2-F1 < %g cells), one nucleus per %d mm cube, z "
          "stretched 1000x. glassgen: the same pane size, %d mm cells, %g mm came. Lead width is measured by "
          "`lead_width` at %g px/mm across the lines between two pieces, away from junctions (a third piece "
          "closer than twice the width) and the edges; the width is d1 + d2 - 1 px at points midway between "
          "the nearest pixels of two pieces.\n\n" % (W, H_, lead_t, cell, cell, came, ppm))
    s += table(["lead of", "points", "mean mm", "5% mm", "95% mm", "CV (sd/mean)", "max/min"], rows)
    s += ("\nThe glassgen rows show the measurement's own floor (pixel quantisation at %g px/mm): its lines are %g mm "
          "wide by construction. crackle's lines vary with the angle between neighbouring nuclei and merge into blobs "
          "near close nuclei; blobs wider than the search radius and junction regions are not measured, so "
          "crackle's CV here is a lower bound.\n\n" % (ppm, came))
    s += "![crackle, flat](crackle_flat.png) ![glassgen lead, geometry](ours_lead_geometry.png)\n\n"
    trows = [["crackle pigment", "%.3f" % t_crk[0], "%.3f" % t_crk[1], "%.0f" % t_crk[3]]]
    if t_ours:
        trows.append(["glassgen Window_Pigment (image maps, --max-screen-px %d)" % rh, "%.3f" % t_ours[0],
                      "%.3f" % t_ours[1], "%.0f" % t_ours[3]])
    s += ("Trace time, the same lit box (specular 0.3, ior 1.5, one light, a wall behind), %dx%d, +A0.3, 2 threads, "
          "best of %d:\n\n" % (rw, rh, reps))
    s += table(["pigment", "parse s", "trace s", "peak RSS MB"], trows)
    if t_ours:
        s += "\nRatio crackle / glassgen trace time: **%.2fx**.\n\n" % (t_crk[1] / t_ours[1])
        s += "![crackle lit](crackle_lit.png) ![glassgen lit](ours_lit.png)\n\n"
    else:
        s += "\nglassgen's pigment: not measured (this glassgen has no image layers).\n\n"
    return s


# ------------------------------------------- other engineers' benchmarks
def section_others(H):
    s = ""
    lb = os.path.join(ARGS.build, "bin", "layers_bench")
    s += "## Image layers: ns per texel (layers_bench)\n\n"
    if os.access(lb, os.X_OK):
        say("bench: layers_bench")
        args = ["--benchmark_min_time=0.05"] if ARGS.quick else []
        rc, out, err, dt = run([lb] + args, timeout=400, check=False, env={"QUICK": "1" if ARGS.quick else ""})
        if rc == 0:
            s += "```\n" + out.strip() + "\n```\n\n(%.1f s)\n\n" % dt
        else:
            s += "not measured: layers_bench failed (exit %d): %s\n\n" % (rc, err.strip()[-300:])
    else:
        s += "not measured: generator/bench/layers_bench.cpp (image-layers engineer) is not built here.\n\n"
    cr = os.path.join(ARGS.root, "generator", "bench", "came_repr.sh")
    s += "## 4. Came representations (came_repr.sh)\n\n"
    if os.path.exists(cr):
        say("bench: came_repr.sh")
        rc, out, err, dt = run(["bash", cr], timeout=600, check=False,
                               env={"BUILD": ARGS.build, "QUICK": "1" if ARGS.quick else "",
                                    "BENCH_OUT": os.path.join(ARGS.out, "came_repr")})
        if rc == 0:
            s += out.strip() + "\n\n(%.1f s)\n\n" % dt
        else:
            s += "not measured: came_repr.sh failed (exit %d): %s\n\n" % (rc, err.strip()[-300:])
    else:
        s += "not measured: generator/bench/came_repr.sh (came/pane engineer) is not present.\n\n"
    return s


def section_anchor(H):
    import anchor_bench  # generator/bench/anchor_bench.py
    ctx = {"timed": timed, "last_cpu": LAST_CPU, "glassgen_run": glassgen_run, "build": ARGS.build, "say": say,
           "table": table, "fmt_rate": fmt_rate, "fmt_n": fmt_n}
    return anchor_bench.section(ARGS, H, ctx)


def section_photo(H):
    """The photo table (generator/bench/photo_bench.py, Debian's python3 with python3-skimage)."""
    py = "/usr/bin/python3"
    bench = os.path.join(ARGS.root, "generator", "bench", "photo_bench.py")
    cmd = [py, bench, "--build", ARGS.build, "--out", ARGS.out] + (["--quick"] if ARGS.quick else [])
    rc, out, err, dt = run(cmd, timeout=3600, check=False)
    md = os.path.join(ARGS.out, "photo.md")
    if rc != 0 or not os.path.exists(md):
        return "## Photo windows\n\nnot measured: photo_bench.py failed: %s\n\n" % err.strip()[-600:]
    say(out.strip().splitlines()[-1] if out.strip() else "photo bench done")
    with open(md) as f:
        return f.read()


def section_nudge(H):
    import nudge_bench  # generator/bench/nudge_bench.py
    ctx = {"timed": timed, "run": run, "last_cpu": LAST_CPU, "build": ARGS.build, "say": say, "table": table}
    return nudge_bench.section(ARGS, H, ctx)


def section_curves(H):
    import curves_bench  # generator/bench/curves_bench.py
    ctx = {"timed": timed, "run": run, "last_cpu": LAST_CPU, "build": ARGS.build, "root": ARGS.root, "say": say,
           "table": table}
    return curves_bench.section(ARGS, H, ctx)


def section_nest(H):
    """Nesting cut templates on glass sheets against a bounding-box shelf packing (nest_bench)."""
    nb = os.path.join(ARGS.build, "bin", "nest_bench")
    s = "## Glass sheets: nesting against shelf packing (nest_bench)\n\n"
    if not os.access(nb, os.X_OK):
        return s + "not measured: nest_bench is not built here.\n\n"
    say("bench: nest_bench")
    rc, out, err, dt = run([nb], timeout=900, check=False)
    s += ("Each bench window's cut templates on 305 x 305 mm sheets, 3 mm apart; utilisation = template area "
          "over the sheets' area (the last sheet up to its highest template).\n\n")
    s += out.strip() + "\n\n(%.1f s)\n\n" % dt
    H["nest"] = out.strip().splitlines()[-1] if out.strip() else "nest_bench printed nothing"
    return s


def section_studio(H):
    import studio_bench  # generator/bench/studio_bench.py
    ctx = {"build": ARGS.build, "say": say, "table": table}
    return studio_bench.section(ARGS, H, ctx)


def section_render(H):
    try:
        import render_bench  # generator/bench/render_bench.py
    except ImportError:
        return ("## 2. Image-map resolution\n\nnot measured: generator/bench/render_bench.py is missing.\n\n"
                "## 3. Antialiasing and quality presets\n\nnot measured.\n\n")
    return render_bench.sections(ARGS, H, run, timed, povray, glassgen_run, table, gnuplot, write_dat, say)


def main():
    global ARGS
    ap = argparse.ArgumentParser()
    ap.add_argument("--root", required=True)
    ap.add_argument("--build", required=True)
    ap.add_argument("--out", required=True)
    ap.add_argument("--quick", action="store_true")
    ARGS = ap.parse_args()
    sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
    os.makedirs(os.path.join(ARGS.out, "data"), exist_ok=True)
    t0 = time.monotonic()
    M = machine()
    H = {}
    sections = []
    skip = set(os.environ.get("BENCH_SKIP", "").replace(",", " ").split())
    for fn in (section_anchor, section_cells, section_scaling, section_render, section_others, section_crackle,
               section_photo, section_nudge, section_nest, section_curves, section_studio):
        only = os.environ.get("BENCH_ONLY", "").replace(",", " ").split()
        if fn.__name__.replace("section_", "") in skip or (only and fn.__name__.replace("section_", "") not in only):
            sections.append("## %s\n\nnot measured: skipped (BENCH_SKIP / BENCH_ONLY)\n\n"
                            % fn.__name__.replace("section_", ""))
            continue
        ts = time.monotonic()
        try:
            sections.append(fn(H))
        except Exception as e:  # a broken section must not hide the others
            sections.append("## %s\n\nnot measured: failed: %s\n\n" % (fn.__name__, str(e)[-600:]))
            say("bench: %s failed: %s" % (fn.__name__, e))
        say("bench: %s: %.1f s" % (fn.__name__, time.monotonic() - ts))
    total = time.monotonic() - t0
    mname = "%s, %d cores, %.0f GB RAM" % (M["model"], M["cores"], M["mem_gb"])
    head = "# glassgen benchmark report\n\n"
    head += ("Machine: **%s**; Debian, POV-Ray %s; glassgen %s. Load average at start %.1f (other work on "
             "the machine skews timings: read ratios). Mode: %s; the whole run took %.0f s.\n\n"
             % (mname, M["povray"], M["rev"], M["load"], "QUICK" if ARGS.quick else "full", total))
    head += "## Headline (README-ready)\n\n"
    headline = ""
    if "anchor" in H:
        headline += ("Against a minimal CGAL program (Delaunay + circumcentres, nothing else; section 0), %s, "
                     "load average %.1f:\n\n" % (mname, M["load"])) + H["anchor"] + "\n"
    headline += "Cells per second, %s (`make bench`):\n\n" % mname
    headline += H.get("cells", "cells: not measured\n")
    headline += ("\n1 thread: cells per second of CPU time; 2 threads: wall time (load average %.0f at the start, "
                 "so 2-thread figures understate). Ratio = glassgen / CGAL.\n" % M["load"])
    extra = []
    if "mem" in H:
        extra.append("Peak memory per cell: %.0f bytes with `--formats none`, %.0f bytes with json (marginal, "
                     "up to %s / %s cells)." % H["mem"])
    if "exp_bench" in H:
        extra.append("Exponent of cells CPU time against cells: glassgen %.3f, CGAL %.3f." % (H["exp_bench"], H["exp_cgal"]))
    if "exp" in H:
        extra.append("Scaling exponent of time against cells: %.3f (cells), %.3f (whole command, CPU), %.3f (with json)%s."
                     % (H["exp"][0], H["exp"][2], H["exp"][1],
                        "" if math.isnan(H.get("exp_tex", float("nan"))) else
                        ", %.3f against texels (image layers)" % H["exp_tex"]))
    if "three" in H:
        (ov, df), sp, tshare = H["three"]
        extra.append("3x3-neighbour variant: %.2fx the exact speed, but %.2g%% of cells wrong (%.2g%% of the area "
                     "claimed by a wrong cell); per-texel 3x3 lookup wrong on %.2g of texels." % (sp, 100 * df, 100 * ov, tshare))
    if "crackle" in H:
        crk, geo, layer, tc, to = H["crackle"]
        t = "POV-Ray `crackle` instead: lead-width CV %.2f vs glassgen %.3f" % (crk["cv"], (layer or geo)["cv"])
        if to:
            t += "; trace time %.2fx ours" % (tc[1] / to[1])
        extra.append(t + ".")
    if "render_default" in H:
        rmse, cls, cell, trace = H["render_default"]
        extra.append("Pane scene, --max-screen-px default (2 texels per screen pixel): RMSE %.4f to a 16-texel, "
                     "16-sample reference; %.2f%% of window pixels change lead/glass class or cell." % (rmse, 100 * cell))
    if "nest" in H:
        extra.append("Glass sheets (section nest_bench): " + H["nest"])
    headline += "\n" + "\n".join("- " + e for e in extra) + "\n"
    if "nudge" in H:
        headline += "\n--fix-small nudge (section Cuttable by construction), flags per 1000 pieces:\n\n" + H["nudge"]
    if "cells_plot" in H:
        headline += "\n![cells per second](%s)\n" % H["cells_plot"]
    with open(os.path.join(ARGS.out, "headline.md"), "w") as f:
        f.write(headline)
    report = head + headline + "\n" + "".join(sections)
    path = os.path.join(ARGS.out, "report.md")
    with open(path + ".tmp", "w") as f:
        f.write(report)
    os.replace(path + ".tmp", path)
    shutil.rmtree(os.path.join(ARGS.out, "work"), ignore_errors=True)
    say("\n" + headline)
    say("bench: wrote %s (%.0f s)" % (path, total))


if __name__ == "__main__":
    main()
