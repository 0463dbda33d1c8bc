#!/usr/bin/python3
"""generator/bench/photo_bench.py: pieces that follow a photo, against a grid and SLIC.

Run by report.py (section "photo") with Debian's python3 (python3-skimage).
On scikit-image's sample photos, at 300, 1000 and 3000 pieces, for
`--sites photo`, the jittered grid (`--cell 50`, the default) and SLIC
(skimage.segmentation.slic, compactness 10, n_segments tuned until it returns
N regions within 2%):
  - Delta E: mean CIE76 distance (skimage rgb2lab) between the photo and the
    flat picture that gives every region its mean CIELAB colour;
  - edge recall: share of Canny edges (sigma 2, grey photo) within 2 px of a
    region boundary (find_boundaries "thick", dilated twice);
  - cuttability flags per 1000 pieces (glassgen's NAME.json "cuttability":
    small + narrow + acute + short edges; SLIC regions are not convex, so
    none);
  - seconds: glassgen's own "s cells" (photo read, placement, nudging, exact
    cells) and the process CPU time; SLIC's CPU time.
The window is the photo's aspect with N x 50 mm x 50 mm of area (the grid's
default cell), cover framing, so photo pixel (u, v) lies at
((u + 0.5) W / w, H - (v + 0.5) H / h) mm; each pixel centre takes the region
of its nearest site (exact: the cells are the sites' Voronoi cells).
Writes OUT/photo.md (the section), OUT/data/photo.csv, OUT/photo.png.
"""
import argparse
import json
import os
import re
import resource
import shutil
import subprocess
import sys
import time

import numpy as np
from scipy import ndimage as ndi
from scipy.spatial import cKDTree
from skimage import color, data, feature, segmentation

PHOTOS = {"astronaut": data.astronaut, "coffee": data.coffee, "chelsea": data.chelsea, "rocket": data.rocket}


def measure(photo, labels):
    lab = color.rgb2lab(photo)
    ids = labels.ravel()
    n = ids.max() + 1
    cnt = np.maximum(np.bincount(ids, minlength=n), 1).astype(float)
    means = np.stack([np.bincount(ids, lab[..., k].ravel(), minlength=n) / cnt for k in range(3)], 1)
    de = float(np.sqrt(((means[ids].reshape(lab.shape) - lab) ** 2).sum(-1)).mean())
    edges = feature.canny(color.rgb2gray(photo), sigma=2)
    near = ndi.binary_dilation(segmentation.find_boundaries(labels, mode="thick"), iterations=2)
    recall = float((edges & near).sum() / max(1, edges.sum()))
    return de, recall


def labels_from_layout(layout, w, h):
    W, H = layout["window"]["width"], layout["window"]["height"]
    sites = np.array([c["site"] for c in layout["cells"]])
    u, v = np.meshgrid(np.arange(w) + 0.5, np.arange(h) + 0.5)
    pts = np.stack([u.ravel() * W / w, H - v.ravel() * H / h], 1)
    _, nearest = cKDTree(sites).query(pts)
    return nearest.reshape(h, w)


def cpu_children():
    r = resource.getrusage(resource.RUSAGE_CHILDREN)
    return r.ru_utime + r.ru_stime


def glassgen(bin_, photo_path, n, size, work, sites):
    shutil.rmtree(work, ignore_errors=True)
    os.makedirs(work)
    args = [bin_, "window", "--size", "%.3fx%.3f" % size, "--formats", "json,bom", "--threads", "1",
            "--out", work, "--name", "Bench"]
    if sites == "photo":
        args += ["--sites", "photo", "--photo", photo_path, "--pieces", str(n)]
    else:
        args += ["--cell", "50"]
    c0 = cpu_children()
    p = subprocess.run(args, capture_output=True, text=True, timeout=1800)
    cpu = cpu_children() - c0
    if p.returncode != 0:
        raise RuntimeError(" ".join(args[:8]) + ": " + p.stderr.strip()[-400:])
    cells_s = float(re.search(r"\(([\d.]+) s cells", p.stdout).group(1))
    with open(os.path.join(work, "Bench.json")) as f:
        layout = json.load(f)
    c = layout["cuttability"]
    flags = c["small"] + c["narrow"] + c["acute"] + c["short_edges"]
    return layout, flags, cells_s, cpu


def slic(photo, n):
    """SLIC with n_segments tuned until it returns n regions within 2% (it gives 72-93% of n_segments)."""
    ns, best = n, None
    t = 0.0
    for _ in range(8):
        t0 = time.process_time()
        lab = segmentation.slic(photo, n_segments=ns, compactness=10, start_label=0)
        t = time.process_time() - t0
        k = len(np.unique(lab))
        if best is None or abs(k - n) < abs(best[1] - n):
            best = (lab, k, t)
        if abs(k - n) <= 0.02 * n:
            break
        ns = max(1, int(round(ns * n / k)))
    return best


def run(args):
    os.makedirs(os.path.join(args.out, "data"), exist_ok=True)
    work = os.path.join(args.out, "work", "photo")
    bin_ = os.path.join(args.build, "bin", "glassgen")
    photos = ["astronaut"] if args.quick else list(PHOTOS)
    counts = [150] if args.quick else [300, 1000, 3000]
    rows = []
    for name in photos:
        img = PHOTOS[name]()[..., :3]
        h, w = img.shape[:2]
        path = os.path.join(args.out, "data", name + ".png")
        from skimage import io
        io.imsave(path, img, check_contrast=False)
        for n in counts:
            area = n * 2500.0
            size = ((area * w / h) ** 0.5, (area * h / w) ** 0.5)
            for method in ("photo", "grid"):
                layout, flags, cells_s, cpu = glassgen(bin_, path, n, size, work, method)
                de, rec = measure(img, labels_from_layout(layout, w, h))
                k = len(layout["cells"])
                rows.append((name, n, method, k, de, rec, 1000.0 * flags / k, cells_s, cpu))
                print("photo bench: %s N=%d %s: %d pieces, dE %.2f, recall %.3f, flags %d, %.2f s (cpu %.2f)"
                      % (name, n, method, k, de, rec, flags, cells_s, cpu), flush=True)
            lab, k, t = slic(img, n)
            de, rec = measure(img, lab)
            rows.append((name, n, "slic", k, de, rec, float("nan"), t, t))
            print("photo bench: %s N=%d slic: %d regions, dE %.2f, recall %.3f, %.2f s" % (name, n, k, de, rec, t),
                  flush=True)
    with open(os.path.join(args.out, "data", "photo.csv"), "w") as f:
        f.write("photo,n,method,regions,delta_e,edge_recall,flags_per_1000,seconds,cpu_seconds\n")
        for r in rows:
            f.write("%s,%d,%s,%d,%.4f,%.4f,%.2f,%.4f,%.4f\n" % r)
    return rows


def mean_by(rows, n, method, col):
    vals = [r[col] for r in rows if r[1] == n and r[2] == method]
    return sum(vals) / len(vals) if vals else float("nan")


def plot(args, rows, counts):
    dat = os.path.join(args.out, "data", "photo.dat")
    with open(dat, "w") as f:
        f.write("# n  dE(photo grid slic)  recall(photo grid slic)\n")
        for n in counts:
            f.write("%d %s %s\n" % (n, " ".join("%.4f" % mean_by(rows, n, m, 4) for m in ("photo", "grid", "slic")),
                                    " ".join("%.4f" % mean_by(rows, n, m, 5) for m in ("photo", "grid", "slic"))))
    png = os.path.join(args.out, "photo.png")
    script = """set terminal pngcairo size 1000,420 font ",11"
set output '%s'
set multiplot layout 1,2
set logscale x
set xtics (300, 1000, 3000)
set xlabel 'pieces'
set key top right
set title 'mean Delta E (CIE76), lower is better'
plot '%s' u 1:2 w lp lw 2 t '--sites photo', '' u 1:3 w lp lw 2 t 'jittered grid', '' u 1:4 w lp lw 2 t 'SLIC'
set key bottom right
set title 'Canny edges within 2 px of a boundary'
plot '%s' u 1:5 w lp lw 2 t '--sites photo', '' u 1:6 w lp lw 2 t 'jittered grid', '' u 1:7 w lp lw 2 t 'SLIC'
unset multiplot
""" % (png, dat, dat)
    try:
        subprocess.run(["gnuplot"], input=script, text=True, check=True, capture_output=True)
        return True
    except (OSError, subprocess.CalledProcessError):
        return False


def section(args, rows):
    counts = sorted({r[1] for r in rows})
    photos = sorted({r[0] for r in rows}, key=list(PHOTOS).index)
    s = "## Photo windows: pieces that follow a picture\n\n"
    s += ("scikit-image's %s; window of the photo's aspect with N x 50 mm x 50 mm of area, cover framing; "
          "each region flat in its mean CIELAB colour. Delta E: mean CIE76 against the photo. Recall: Canny "
          "edges (sigma 2) within 2 px of a region boundary. Flags: cuttability flags per 1000 pieces (default "
          "limits: 200 mm2, 12 mm, 30 deg, 6.35 mm edges). Seconds: glassgen's time to its cells (photo read, "
          "placement, nudging, exact cells; --threads 1) and its process CPU time / SLIC's CPU time. SLIC: "
          "compactness 10, n_segments tuned to N regions within 2%%.\n\n" % ", ".join(photos))
    s += "Mean over the photos:\n\n| pieces | method | Delta E | edge recall | flags / 1000 | s to cells (CPU) |\n|---|---|---|---|---|---|\n"
    label = {"photo": "`--sites photo`", "grid": "jittered grid", "slic": "SLIC"}
    for n in counts:
        for m in ("photo", "grid", "slic"):
            fl = mean_by(rows, n, m, 6)
            s += "| %d | %s | %.2f | %.3f | %s | %.2f (%.2f) |\n" % (
                n, label[m], mean_by(rows, n, m, 4), mean_by(rows, n, m, 5), "-" if fl != fl else "%.1f" % fl,
                mean_by(rows, n, m, 7), mean_by(rows, n, m, 8))
    s += "\nPer photo:\n\n| photo | pieces | method | regions | Delta E | recall | flags / 1000 | s (CPU) |\n|---|---|---|---|---|---|---|---|\n"
    for r in rows:
        s += "| %s | %d | %s | %d | %.2f | %.3f | %s | %.2f (%.2f) |\n" % (
            r[0], r[1], label[r[2]], r[3], r[4], r[5], "-" if r[6] != r[6] else "%.1f" % r[6], r[7], r[8])
    if plot(args, rows, counts):
        s += "\n![Delta E and edge recall against pieces](photo.png)\n"
    return s + "\n"


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("--build", required=True)
    ap.add_argument("--out", required=True)
    ap.add_argument("--quick", action="store_true")
    args = ap.parse_args()
    rows = run(args)
    with open(os.path.join(args.out, "photo.md"), "w") as f:
        f.write(section(args, rows))


if __name__ == "__main__":
    sys.exit(main())
