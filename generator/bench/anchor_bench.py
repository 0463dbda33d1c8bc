"""generator/bench/anchor_bench.py: glassgen against minimal CGAL, measured in the bench run.

The anchor is bin/cgal_minimal (generator/bench/cgal_minimal.cpp): CGAL 5.5
Delaunay_triangulation_2 (Epick) of the same jittered sites by range insert,
then the circumcentres of the faces around each vertex, nothing else.
glassgen is the whole command (`glassgen window ... --formats none`), start-up
included; so is the anchor. Rates on 1 thread are cells per second of process
CPU time (user + sys, /usr/bin/time), robust on a shared machine; the 2-thread
rate is wall time, compared with the anchor's 1-thread CPU time.
"""
import os
import re
import shutil


def _n(n):
    """4e6 rather than 4e+06."""
    e = len("%d" % int(n)) - 1
    m = n / 10 ** e
    return ("%ge%d" % (m, e)) if abs(m - round(m)) < 1e-9 else "%g" % n


def _cgal(ctx, n):
    out, err, wall, rss = ctx["timed"]([os.path.join(ctx["build"], "bin", "cgal_minimal"), "--cells", "%g" % n],
                                       timeout=1800)
    sites = int(out.strip().split(",")[0])
    return sites, max(ctx["last_cpu"][0], 0.01), wall, rss


def _glassgen(ctx, work, side, fmt, threads, extra=(), cell=50):
    shutil.rmtree(work, ignore_errors=True)
    os.makedirs(work, exist_ok=True)
    cells, _, _, wall, rss = ctx["glassgen_run"](
        ["--size", "%dx%d" % (side[0], side[1]), "--cell", "%g" % cell, "--formats", fmt, "--threads", str(threads),
         "--max-memory", "60000"] + list(extra), work, timeout=1800)
    return cells, max(ctx["last_cpu"][0], 0.01), wall, rss


def _median(xs):
    xs = sorted(xs)
    return xs[len(xs) // 2] if len(xs) % 2 else 0.5 * (xs[len(xs) // 2 - 1] + xs[len(xs) // 2])


def _nudge_windows(ctx, work, quick):
    """Cuttable lattice windows (--formats svg, --fix-small nudge) against the same window with
    --fix-small none, in turn (nudge, none, nudge, none, ...): medians of wall and process CPU."""
    wins = [("600x900", 60)] if quick else [("600x900", 60), ("1500x1500", 150)]
    pairs = 1 if quick else 5
    rows = []
    for size, aim_ms in wins:
        for threads in (1, 2):
            fig = {"nudge": ([], []), "none": ([], [])}
            cells = moved = 0
            for _ in range(pairs):
                for mode in ("nudge", "none"):
                    shutil.rmtree(work, ignore_errors=True)
                    os.makedirs(work, exist_ok=True)
                    cmd = [os.path.join(ctx["build"], "bin", "glassgen"), "window", "--size", size, "--cell", "50",
                           "--formats", "svg", "--fix-small", mode, "--threads", str(threads), "--out", work]
                    out, err, wall, rss = ctx["timed"](cmd, timeout=900)
                    fig[mode][0].append(wall)
                    fig[mode][1].append(ctx["last_cpu"][0])
                    if mode == "nudge":
                        m = re.search(r"(\d+) cells \(", out)
                        n = re.search(r"nudge moved (\d+) sites", out)
                        cells, moved = (int(m.group(1)) if m else 0), (int(n.group(1)) if n else 0)
            w1, c1, w0, c0 = (_median(fig["nudge"][0]), _median(fig["nudge"][1]), _median(fig["none"][0]),
                              _median(fig["none"][1]))
            rows.append(["%s mm, %d cells, %d sites moved, %d thread%s" % (size, cells, moved, threads,
                                                                          "s" if threads > 1 else ""),
                         "%.0f ms wall, %.0f ms CPU (without the nudge %.0f / %.0f ms)" % (w1 * 1e3, c1 * 1e3,
                                                                                           w0 * 1e3, c0 * 1e3),
                         "<= %d ms" % aim_ms, "yes" if w1 * 1e3 <= aim_ms else "no"])
    return rows


def _kernel(ctx, args, n, cgal_rate):
    """The row kernel alone (fast_cells_bench), per SIMD target: what the rest of ComputeCells adds on top."""
    exe = os.path.join(ctx["build"], "bin", "fast_cells_bench")
    if not os.access(exe, os.X_OK):
        return "\nThe row kernel alone: not measured (fast_cells_bench is not built).\n"
    out, _, _, _ = ctx["timed"]([exe, "--cells", "%g" % n], timeout=900)
    rows = []
    for line in out.strip().splitlines()[1:]:
        target, cells, hash_s, kernel_s, fallback = line.split(",")
        rate = int(cells) / float(kernel_s)
        rows.append([target, ctx["fmt_rate"](rate), "%.2fx" % (rate / cgal_rate), "%.3f" % float(hash_s), fallback])
    return ("\nThe topology kernel alone (cells/fast_cells.h, `fast_cells_bench`, %s cells, thread CPU time; the "
            "binary picks the first target this CPU runs), against the minimal CGAL program's whole run:\n\n"
            % _n(n) + ctx["table"](["SIMD target", "cells/s", "vs minimal CGAL", "site hashing s",
                                             "cells on the exact 7x7 path"], rows))


def section(args, H, ctx):
    """Returns the markdown section; puts the headline table into H["anchor"]."""
    say, table, fmt_rate, fmt_n = ctx["say"], ctx["table"], ctx["fmt_rate"], _n
    quick = args.quick
    sizes = [3e4, 1e5] if quick else [1e6, 4e6]
    work = os.path.join(args.out, "work", "anchor")
    load = os.getloadavg()
    say("bench: anchor: glassgen vs minimal CGAL at %s cells" % ", ".join(fmt_n(s) for s in sizes))
    rows, fig = [], {}
    for n in sizes:
        side = round(n ** 0.5) * 50
        c_sites, c_cpu, c_wall, c_rss = _cgal(ctx, n)
        g1 = _glassgen(ctx, work, (side, side), "none", 1)
        g2 = _glassgen(ctx, work, (side, side), "none", 2)
        r_c, r_1, r_2 = c_sites / c_cpu, g1[0] / g1[1], g2[0] / g2[2]
        fig[n] = (r_c, r_1, r_2, g1[3] * 1048576 / g1[0], c_rss * 1048576 / c_sites)
        rows.append([fmt_n(n), fmt_rate(r_1), fmt_rate(r_2), fmt_rate(r_c), "**%.2fx**" % (r_1 / r_c),
                     "**%.2fx**" % (r_2 / r_c), "%.0f / %.0f" % (g1[3], c_rss)])
    big = sizes[-1]
    # Peak memory with json at the smaller size, the 10-cell window, the layers.
    gj = _glassgen(ctx, work, (round(sizes[0] ** 0.5) * 50,) * 2, "json", 1)
    small = [_glassgen(ctx, work, (100, 100), "json", 1) for _ in range(3)]
    s_cells, s_cpu, s_wall, s_rss = min(small, key=lambda r: r[2])
    ppm = 1 if quick else 8
    base = _glassgen(ctx, work, (600, 900), "none", 1)
    lay = _glassgen(ctx, work, (600, 900), "png", 1, ["--px-per-mm", "%g" % ppm])
    png_mb = sum(os.path.getsize(os.path.join(work, f)) for f in os.listdir(work) if f.endswith(".png")) / 1e6
    texels = round(600 * ppm) * round(900 * ppm)
    ns_texel = (lay[1] - base[1]) * 1e9 / texels
    # The same figure at 32 texels a cell (20 mm cells at sqrt(32) / 20 px/mm), where per-cell setup
    # (clipping each cell, its rows and columns) weighs most against the per-texel work.
    side32, ppm32 = (1500 if quick else 5000), 32 ** 0.5 / 20
    base32 = _glassgen(ctx, work, (side32, side32), "none", 1, cell=20)
    lay32 = _glassgen(ctx, work, (side32, side32), "png", 1, ["--px-per-mm", "%.4f" % ppm32], cell=20)
    texels32 = round(side32 * ppm32) ** 2
    ns_texel32 = (lay32[1] - base32[1]) * 1e9 / texels32
    shutil.rmtree(work, ignore_errors=True)
    kernel = _kernel(ctx, args, sizes[0], fig[sizes[0]][0])
    aims = [
        ["cells/s, 1 thread, vs minimal CGAL, %s cells" % fmt_n(sizes[0]), "%.2fx" % (fig[sizes[0]][1] / fig[sizes[0]][0]),
         ">= 4x"],
        ["cells/s, 1 thread, vs minimal CGAL, %s cells" % fmt_n(big), "%.2fx" % (fig[big][1] / fig[big][0]), ">= 4x"],
        ["cells/s, 2 threads (wall), vs minimal CGAL on 1 thread, %s cells" % fmt_n(big),
         "%.2fx" % (fig[big][2] / fig[big][0]), ">= 7x"],
        ["peak memory per cell, `--formats none`, %s cells" % fmt_n(big), "%.0f B (CGAL %.0f B)" % (fig[big][3], fig[big][4]),
         "<= 120 B"],
        ["peak memory per cell, `--formats json`, %s cells" % fmt_n(sizes[0]), "%.0f B" % (gj[3] * 1048576 / gj[0]),
         "<= 400 B"],
        ["a %d-cell window, `--formats json` (best of 3)" % s_cells, "%.1f ms wall (%.0f ms CPU), %.1f MB peak" % (s_wall * 1e3, s_cpu * 1e3, s_rss),
         "< 20 ms, < 16 MB"],
        ["image layers + PNG, 600x900 mm at %g px/mm, CPU per texel" % ppm, "%.1f ns (%.1f MB of PNG)" % (ns_texel, png_mb),
         "<= 40 ns"],
        ["image layers + PNG at 32 texels/cell (%d cells), CPU per texel" % lay32[0], "%.0f ns" % ns_texel32,
         "per-cell setup not dominating"],
    ]
    head = ["cells", "glassgen 1 thread", "glassgen 2 threads (wall)", "minimal CGAL (1 thread)", "ratio 1 thread",
            "ratio 2 threads", "peak RSS MB, glassgen / CGAL"]
    H["anchor"] = (table(head, rows) + "\n" + table(["figure", "measured", "aim"], aims))
    nudge_rows = _nudge_windows(ctx, work, quick)
    shutil.rmtree(work, ignore_errors=True)
    H["anchor"] += ("\nA cuttable window (`--formats svg --fix-small nudge`, 50 mm cells) where a designer waits: "
                    "medians of %s paired runs, the same window with `--fix-small none` in turn:\n\n"
                    % ("1" if quick else "5") + table(["window", "measured", "aim", "reached"], nudge_rows))
    s = "## 0. Against minimal CGAL\n\n"
    s += __doc__.split("\n\n", 1)[1].strip() + "\n\n"
    s += ("Load average %.1f / %.1f / %.1f at the start of this section (2 cores shared: the 2-thread wall figure "
          "understates under load).\n\n" % load)
    s += H["anchor"]
    s += kernel
    s += ("\nThe 10-cell window is `--size 100x100 --cell 50 --formats json`; the texel figure is the CPU of "
          "`--formats png --px-per-mm %g` minus the same window's `--formats none` run, over %.3g texels (colours, "
          "rasterising, the glass look and PNG encoding). The 32 texels/cell figure is the same difference for "
          "`--size %dx%d --cell 20 --px-per-mm %.4f` (%.3g texels): there the glass look's noise grid (a point per "
          "texel and octave at this resolution) and per-cell clipping weigh most.\n\n"
          % (ppm, texels, side32, side32, ppm32, texels32))
    return s
