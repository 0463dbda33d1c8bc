"""generator/bench/render_bench.py: the render-based sections of report.md.

Imported by report.py. Uses the pane scene as `make scene` renders it
(scenes/pane.pov, scenes/pane.windows, scenes/quality/*.ini) with POV-Ray run
directly (as scenes/render.sh does: working directory = generated files,
library paths pov/, scenes/, the standard includes), in scratch folders of
the bench, so the user's build/renders are never touched.

Section 2, image-map resolution: the pane's window regenerated at k texels
per screen pixel (k * P / max(W, H) px/mm, P the on-screen size render.sh
passes as --max-screen-px, so its default pick is k = 2) and each
`interpolate` choice (inserted into the generated include's image maps).
Error against a reference render (k = 16, no interpolation, every pixel
supersampled 4x4): RMSE (idiff, 8-bit encoded values) and, from id passes
(same camera, glass shows its cell id, lead pure red, emission only, 16-bit),
the share of window pixels whose lead/glass class or cell differs.
Section 3: antialiasing settings and the quality presets at a small size,
time against RMSE to the final-quality render.
"""
import os
import re
import shutil

ID_PASS = """#version 3.7;
// Bench id pass: glass shows (cell id + 1) / 65535 as grey, lead pure red.
#declare Bench_Emit = finish { ambient 0 diffuse 0 specular 0 emission 1 }
#declare %(name)s_Came_Texture = texture { pigment { rgb <1, 0, 0> } finish { Bench_Emit } }
#declare Bench_Id_Texture = texture {
  image_pattern { png "%(name)s_lead.png" gamma 1.0 map_type 0 once %(interp)s }
  texture_map {
    [0.5 pigment { image_map { png "%(name)s_id.png" gamma 1.0 map_type 0 once } } finish { Bench_Emit }]
    [0.5 pigment { rgb <1, 0, 0> } finish { Bench_Emit }] } }
#include "%(scene)s"
"""


def patch_include(path, name, interp):
    """Adds the id-pass hook and the interpolate choice to a generated include."""
    s = open(path).read()
    a = "#declare %s_Texture = texture {" % name
    i = s.find(a)
    if i < 0:
        raise RuntimeError("%s: no %s_Texture (image layers) to measure" % (path, name))
    s = s[:i] + "#declare %s_Texture_Bench_Orig = texture {" % name + s[i + len(a):]
    j = s.index("\n}\n", i) + 3
    s = (s[:j] + "#ifdef(Bench_Id_Texture)\n  #declare %(n)s_Texture = texture { Bench_Id_Texture scale "
         "<%(n)s_Width, %(n)s_Height, 1> }\n#else\n  #declare %(n)s_Texture = texture { %(n)s_Texture_Bench_Orig }\n"
         "#end\n" % {"n": name} + s[j:])
    if interp:
        s = s.replace("map_type 0 once", "map_type 0 once interpolate %d" % interp)
    with open(path, "w") as f:
        f.write(s)


def idiff(test, ref, run):
    rc, out, err, _ = run(["idiff", "-fail", "0.1", "-warn", "0.02", test, ref], timeout=120, check=False)
    text = out + err
    m = re.search(r"RMS error = ([\d.eE+-]+)", text)
    rmse = float(m.group(1)) if m else (0.0 if "PASS" in text else float("nan"))
    m = re.search(r"(\d+) pixels \(([\d.]+)%\) over 0.1", text)
    over = float(m.group(2)) / 100 if m else 0.0
    return rmse, over


def sections(A, H, run, timed, povray, glassgen_run, table, gnuplot, write_dat, say):
    scenes = os.path.join(A.root, "scenes")
    pov = os.path.join(scenes, "pane.pov")
    windows = os.path.join(scenes, "pane.windows")
    if not (os.path.exists(pov) and os.path.exists(windows)):
        return ("## 2. Image-map resolution\n\nnot measured: the pane scene (scenes/pane.pov, scenes/pane.windows) "
                "is not here.\n\n## 3. Antialiasing and quality presets\n\nnot measured: no pane scene.\n\n")
    helptext = run([os.path.join(A.build, "bin", "glassgen"), "window", "--help"], timeout=30)[1]
    if "--px-per-mm" not in helptext:
        return ("## 2. Image-map resolution\n\nnot measured: this glassgen has no image layers (--px-per-mm).\n\n"
                "## 3. Antialiasing and quality presets\n\nnot measured.\n\n")
    line = None
    for raw in open(windows):
        raw = raw.split("#")[0].split()
        if raw:
            line = raw
            break
    args, frac, name, size = [], 1.0, "Window", None
    k = 0
    while k < len(line):
        a = line[k]
        if a == "--max-screen-px-frac":
            frac = float(line[k + 1]); k += 2; continue
        if a in ("--max-screen-px", "--px-per-mm", "--out", "--formats"):
            k += 2; continue
        if a == "--name":
            name = line[k + 1]
        if a == "--size":
            size = line[k + 1]
        args.append(a)
        k += 1
    wmm, hmm = (float(v) for v in (size or "600x900").split("x"))
    work = os.path.join(A.out, "work", "render")
    shutil.rmtree(work, ignore_errors=True)
    os.makedirs(work)
    rw, rh = (64, 48) if A.quick else (640, 480)
    P = max(1, round(frac * rw))
    ks = [2, 8] if A.quick else [0.5, 1, 2, 4, 8]  # QUICK: the default and one finer map, still a line per plot
    interps = [0] if A.quick else [0, 2, 3, 4]
    iname = {0: "none", 2: "2 bilinear", 3: "3 bicubic", 4: "4 normalized"}
    say("bench: map resolution: pane %dx%d, k = %s texels/px, interpolate %s" % (rw, rh, ks, interps))
    common = ["+W%d" % rw, "+H%d" % rh, "+WT2", "Declare=Quality=0"]
    beauty_aa = ["+A0.3", "+AM1"]

    def gen(k, d):
        os.makedirs(d, exist_ok=True)
        ppm = k * P / max(wmm, hmm)
        cells, tc, tt, wall, rss = glassgen_run(args + ["--formats", "png,inc,json", "--px-per-mm", "%.6g" % ppm], d)
        files = sum(os.path.getsize(os.path.join(d, f)) for f in os.listdir(d)
                    if f.startswith(name) and (f.endswith(".png") or f.endswith(".inc")))
        shutil.copy(os.path.join(d, name + ".inc"), os.path.join(d, name + ".inc.orig"))
        return ppm, tt, files

    def variant(d, interp, aa, out, idout):
        shutil.copy(os.path.join(d, name + ".inc.orig"), os.path.join(d, name + ".inc"))
        patch_include(os.path.join(d, name + ".inc"), name, interp)
        r = povray(pov, d, out, rw, rh, common + aa)
        with open(os.path.join(d, "idpass.pov"), "w") as f:
            f.write(ID_PASS % {"name": name, "interp": "interpolate %d" % interp if interp else "", "scene": pov})
        povray("idpass.pov", d, idout, rw, rh, ["+WT2", "Declare=Quality=0", "-A", "+FN16", "File_Gamma=1.0"])
        return r

    ref = os.path.join(work, "ref")
    say("bench: map resolution: reference (k = 16, every pixel 4x4)")
    _, ref_gen, ref_files = gen(16, ref)
    ref_r = variant(ref, 0, ["+A0.0", "+AM1", "+R4"], "ref.png", "ref_id.png")
    shutil.copy(os.path.join(ref, "ref.png"), os.path.join(A.out, "pane_reference.png"))
    rows, dat = [], []
    cd = os.path.join(A.build, "bin", "class_diff")
    for k in ks:
        d = os.path.join(work, "k%g" % k)
        ppm, tgen, files = gen(k, d)
        for interp in interps:
            out, idout = "b%d.png" % interp, "id%d.png" % interp
            parse, trace, wall, rss = variant(d, interp, beauty_aa, out, idout)
            rmse, over = idiff(os.path.join(d, out), os.path.join(ref, "ref.png"), run)
            _, cdo, _, _ = run([cd, os.path.join(d, idout), os.path.join(ref, "ref_id.png")], timeout=60)
            n, cls, cell, cls_s, cell_s = cdo.strip().split(",")
            rows.append(["%g%s" % (k, " (default)" if k == 2 else ""), "%.3g" % ppm, iname[interp], "%.2f" % tgen,
                         "%.2f" % parse, "%.2f" % trace, "%.0f" % rss, "%.2f" % (files / 1e6), "%.4f" % rmse,
                         "%.2f%%" % (100 * over), "%.2f%%" % (100 * float(cls_s)), "%.2f%%" % (100 * float(cell_s))])
            dat.append([k, interp, tgen, parse, trace, rss, files, rmse, float(cls_s), float(cell_s)])
            if k == 2 and interp == 0:
                H["render_default"] = (rmse, float(cls_s), float(cell_s), trace)
    # Plots: time against error, one line per interpolate; the default point labelled.
    plots = []
    for interp in interps:
        write_dat("map_i%d.dat" % interp, ["k", "interp", "gen", "parse", "trace", "rss", "files", "rmse", "cls", "cell"],
                  [r for r in dat if r[1] == interp])
    ddir = os.path.join(A.out, "data")
    lines = ", ".join("'%s/map_i%d.dat' u 8:($3+$4+$5) w lp lw 2 t 'interpolate %s'" % (ddir, i, iname[i]) for i in interps)
    labels = "'%s/map_i0.dat' u 8:($3+$4+$5):(sprintf('%%g', $1)) w labels offset 1.2,0.6 notitle" % ddir
    default = [r for r in dat if r[0] == 2 and r[1] == 0]
    mark = ""
    if default:
        mark = ("set label 1 '--max-screen-px default (k = 2)' at %g,%g point pt 7 ps 2 offset 1,-1\n"
                % (default[0][7], default[0][2] + default[0][3] + default[0][4]))
    plots.append(gnuplot("set logscale x\nset xlabel 'RMSE against the reference render'\n"
                         "set ylabel 'generate + parse + trace, s'\nset key right top\n"
                         "set title 'Image-map resolution k (texels per screen pixel): time against error'\n" + mark +
                         "plot " + lines + ", " + labels + "\n", "map_resolution"))
    lines = ", ".join("'%s/map_i%d.dat' u 1:10 w lp lw 2 t 'cell differs, interpolate %s'" % (ddir, i, iname[i])
                      for i in interps)
    lines += ", '%s/map_i0.dat' u 1:9 w lp dt 2 t 'lead/glass class differs, no interpolation'" % ddir
    plots.append(gnuplot("set logscale xy\nset xlabel 'k, texels per screen pixel'\nset ylabel 'share of window pixels'\n"
                         "set key right top\nset title 'Pixels whose cell or lead/glass class differs from the reference'\n"
                         "plot " + lines + "\n", "map_classes"))
    s = "## 2. Image-map resolution\n\n"
    s += ("The pane scene (scenes/pane.pov, the window of scenes/pane.windows) at %dx%d, draft lighting "
          "(Declare=Quality=0: one point light, so only the map changes), +A0.3 +AM1, 2 threads. k = texels per "
          "screen pixel: %s is regenerated with --px-per-mm = k P / %g mm, P = %d px (the --max-screen-px "
          "render.sh gives it), so the default pick is k = 2. Reference: k = 16, no interpolation, every pixel "
          "supersampled 4x4 (+A0.0 +AM1 +R4), generated in %.1f s, parse %.2f s, trace %.2f s, %.0f MB peak, "
          "files %.1f MB. RMSE and *over 0.1* from `idiff` on 8-bit encoded values; *class* and *cell* from id "
          "passes (glass shows its cell id, lead pure red): share of window pixels whose lead/glass class, or "
          "class or cell, differs from the reference's.\n\n"
          % (rw, rh, name, max(wmm, hmm), P, ref_gen, ref_r[0], ref_r[1], ref_r[3], ref_files / 1e6))
    s += table(["k", "px/mm", "interpolate", "generate s", "parse s", "trace s", "POV MB", "files MB", "RMSE",
                "over 0.1", "class differs", "cell differs"], rows)
    if default:
        others = {r[0]: r for r in dat if r[1] == 0}
        s += "\nThe default (k = 2, no interpolation): RMSE %.4f, cell differs on %.2f%% of window pixels" % (
            default[0][7], 100 * default[0][9])
        if 1 in others and 4 in others:
            s += ("; halving the map (k = 1) gives RMSE %.4f / %.2f%%, doubling it (k = 4) %.4f / %.2f%% for %.1fx the "
                  "parse time" % (others[1][7], 100 * others[1][9], others[4][7], 100 * others[4][9],
                                  others[4][3] / max(1e-3, default[0][3])))
        s += ".\n\n"
    s += ("With k large the error stops falling: what is left is the antialiasing difference (+A0.3 against "
          "the reference's 16 samples per pixel), not the map. When *cell differs* equals *class differs*, every "
          "changed pixel changed between lead and glass: cell borders lie under the lead, so a pixel cannot "
          "change cell without crossing it.\n\n")
    s += "![map resolution](%s) ![classes](%s)\n\n" % tuple(plots)
    # ------------------------------------------------------------ section 3
    s += section_quality(A, H, run, povray, glassgen_run, table, gnuplot, write_dat, say, args, name, work, pov)
    shutil.rmtree(work, ignore_errors=True)
    return s


def section_quality(A, H, run, povray, glassgen_run, table, gnuplot, write_dat, say, args, name, work, pov):
    qdir = os.path.join(A.root, "scenes", "quality")
    if not all(os.path.exists(os.path.join(qdir, q + ".ini")) for q in ("draft", "preview", "final")):
        return "## 3. Antialiasing and quality presets\n\nnot measured: scenes/quality/{draft,preview,final}.ini missing.\n\n"
    rw, rh = (48, 36) if A.quick else (320, 240)
    P = max(1, round(0.6 * rw))
    d = os.path.join(work, "quality")
    os.makedirs(d, exist_ok=True)
    # The window as render.sh makes it for this size (default resolution).
    glassgen_run(args + ["--formats", "png,inc,json", "--max-screen-px", str(P)], d)
    say("bench: quality presets and antialiasing at %dx%d" % (rw, rh))

    def render(label, extra, out):
        parse, trace, wall, rss = povray(pov, d, out, rw, rh, extra + ["+W%d" % rw, "+H%d" % rh, "+WT2"])
        return parse, trace, wall, rss

    ini = lambda q: os.path.join(qdir, q + ".ini")
    ref = render("final", [ini("final")], "final.png")
    rep = None if A.quick else render("final (repeat)", [ini("final")], "final2.png")
    rows, dat = [], []

    def add(label, r, out):
        rmse, over = idiff(os.path.join(d, out), os.path.join(d, "final.png"), run)
        rows.append([label, "%.2f" % r[0], "%.2f" % r[1], "%.1f" % r[2], "%.0f" % r[3], "%.4f" % rmse, "%.2f%%" % (100 * over)])
        dat.append([len(dat), r[1] + r[0], rmse, label])
    add("final preset (reference)", ref, "final.png")
    if rep:
        add("final preset, repeated (noise floor)", rep, "final2.png")
    for q in ("draft", "preview"):
        add("%s preset" % q, render(q, [ini(q)], q + ".png"), q + ".png")
    # Antialiasing with the final lighting (Quality=2): only the sampling changes.
    aa = [("-A", []), ("+A0.3 +AM1", ["+A0.3", "+AM1"]), ("+A0.1 +AM2 +R2", ["+A0.1", "+AM2", "+R2"]),
          ("+A0.02 +AM2 +R3", ["+A0.02", "+AM2", "+R3"])]
    if A.quick:
        aa = aa[:1]
    for label, flags in aa:
        out = "aa%d.png" % len(dat)
        extra = [ini("final")] + (["-A"] if flags == [] else ["+A"] + flags)
        add("final lighting, %s" % label, render(label, extra, out), out)
    shutil.copy(os.path.join(d, "final.png"), os.path.join(A.out, "pane_final_small.png"))
    shutil.copy(os.path.join(d, "draft.png"), os.path.join(A.out, "pane_draft_small.png"))
    path = write_dat("quality.dat", ["n", "time", "rmse"], [[r[0], r[1], max(r[2], 1e-5)] for r in dat])
    plot = gnuplot("set logscale x\nset xlabel 'RMSE against the final-quality render (0 drawn at 1e-5)'\nset ylabel 'parse + trace, s'\n"
                   "set title 'Quality presets and antialiasing (%dx%d): time against error'\nset key off\n"
                   "plot '%s' u 3:2 w p pt 7 ps 1.5, '' u 3:2:(sprintf('%%d', $1)) w labels offset 1,0.7\n" % (rw, rh, path),
                   "quality")
    s = "## 3. Antialiasing and quality presets\n\n"
    s += ("The pane scene at %dx%d (window maps as render.sh makes them for this size), 2 threads. Presets are "
          "scenes/quality/*.ini (draft: no AA, one point light; preview: +A0.3, area light; final: +A0.1 +AM2 +R3, "
          "area light, radiosity). AA rows keep the final lighting (Declare=Quality=2) and change only the "
          "sampling. Error: `idiff` RMSE against the final render; the repeated final shows the noise floor "
          "(radiosity and area-light sampling on 2 threads).\n\n" % (rw, rh))
    s += table(["#", "render", "parse s", "trace s", "wall s", "POV MB", "RMSE to final", "over 0.1"],
               [[i] + r for i, r in enumerate(rows)])
    s += "\n![quality](%s)\n\n" % plot
    H["quality"] = [(r[0], r[2], r[5]) for r in rows]
    return s
