#!/usr/bin/env python3
"""Reads a --lines curved window's files with independent readers and prints
one JSON object of what they say against the shared curves of NAME.json:
  json  Python's json; each cell's curved area recomputed from the arcs
  svg   svgelements (the cut paths sampled as it draws them)
  dxf   ezdxf (readfile + audit, the polylines' bulges)
  pdf   poppler (pdftocairo -svg: the page's curve commands)
  bom   the CSV's glass area against the templates' areas
Usage: curves_check.py DIR NAME [JOINT BORDER] (the template's allowances
at interior edges and at the outline, mm; default lead's 0.8 and 7.15). Arc convention: bulge = tan(sweep / 4),
counter-clockwise positive, as DXF."""
import csv
import json
import math
import os
import subprocess
import sys


def arc_centre(a, b, bulge):
    k = (1 - bulge * bulge) / (4 * bulge)
    dx, dy = b[0] - a[0], b[1] - a[1]
    return (0.5 * (a[0] + b[0]) - k * dy, 0.5 * (a[1] + b[1]) + k * dx)


def arc_radius(a, b, bulge):
    return math.dist(a, b) * (1 + bulge * bulge) / (4 * abs(bulge))


def seg_area(a, b, bulge):
    if bulge == 0:
        return 0.0
    t = 4 * math.atan(bulge)
    r = arc_radius(a, b, bulge)
    return 0.5 * r * r * (t - math.sin(t))


def ring_area(pts, bulges):
    n = len(pts)
    s = 0.0
    for k in range(n):
        a, b = pts[k], pts[(k + 1) % n]
        s += 0.5 * (a[0] * b[1] - a[1] * b[0]) + seg_area(a, b, bulges[k])
    return s


def arc_point(a, b, bulge, t):
    if bulge == 0:
        return (a[0] + t * (b[0] - a[0]), a[1] + t * (b[1] - a[1]))
    c = arc_centre(a, b, bulge)
    phi = t * 4 * math.atan(bulge)
    ux, uy = a[0] - c[0], a[1] - c[1]
    return (c[0] + math.cos(phi) * ux - math.sin(phi) * uy, c[1] + math.sin(phi) * ux + math.cos(phi) * uy)


def arc_distance(a, b, bulge, p):
    if bulge == 0:
        ex, ey = b[0] - a[0], b[1] - a[1]
        l2 = ex * ex + ey * ey
        t = max(0.0, min(1.0, ((p[0] - a[0]) * ex + (p[1] - a[1]) * ey) / l2)) if l2 else 0.0
        return math.dist(p, (a[0] + t * ex, a[1] + t * ey))
    c = arc_centre(a, b, bulge)
    sweep = 4 * math.atan(bulge)
    ua = math.atan2(a[1] - c[1], a[0] - c[0])
    up = math.atan2(p[1] - c[1], p[0] - c[0])
    phi = up - ua
    while phi <= -math.pi:
        phi += 2 * math.pi
    while phi > math.pi:
        phi -= 2 * math.pi
    if sweep > 0 and phi < 0:
        phi += 2 * math.pi
    if sweep < 0 and phi > 0:
        phi -= 2 * math.pi
    if 0 <= phi / sweep <= 1:
        return abs(math.dist(p, c) - arc_radius(a, b, bulge))
    return min(math.dist(p, a), math.dist(p, b))


def cell_edges(j, cell):
    """Cell's edges as lists of (a, b, bulge), with the cell across."""
    V, curves = j["vertices"], j.get("curves", [])
    ring, ec = cell["ring"], cell.get("edge_curves", [-1] * len(cell["ring"]))
    out = []
    for k in range(len(ring)):
        a, b = V[ring[k]], V[ring[(k + 1) % len(ring)]]
        if ec[k] < 0:
            out.append(([(a, b, 0.0)], cell["edge_neighbors"][k]))
            continue
        cv = curves[ec[k]]
        pts = [a] + cv["joints"] + [b]
        bul = cv["bulges"]
        if cv["cells"][0] != cell["id"]:  # stored the other way round
            pts = [a] + cv["joints"][::-1] + [b]
            bul = [-x for x in bul[::-1]]
        out.append(([(pts[i], pts[i + 1], bul[i]) for i in range(len(bul))], cell["edge_neighbors"][k]))
    return out


def check_json(j, r):
    cells = j["cells"]
    users = {}
    worst = 0.0
    total = 0.0
    for c in cells:
        for k, cid in enumerate(c["edge_curves"]):
            if cid >= 0:
                users.setdefault(cid, []).append(c["id"])
        pts, bul = [], []
        for arcs, _ in cell_edges(j, c):
            for a, b, bl in arcs:
                pts.append(a)
                bul.append(bl)
        area = ring_area(pts, bul)
        total += area
        worst = max(worst, abs(area - c["curved_area"]))
    r["curves"] = len(j["curves"])
    r["curves_with_two_cells"] = sum(1 for k, cv in enumerate(j["curves"])
                                     if sorted(users.get(k, [])) == sorted(cv["cells"]))
    r["max_bulge"] = max((abs(b) for cv in j["curves"] for b in cv["bulges"]), default=0)
    r["curved_area_diff_mm2"] = worst
    r["area_sum_rel_error"] = abs(total - j["window"]["area"]) / j["window"]["area"]


def templates(j):
    """Piece number -> (cell, cut points, cut bulges)."""
    out = {}
    for c in j["cells"]:
        if "cut" in c and c["piece"] > 0:
            out[c["piece"]] = (c, c["cut"], c.get("cut_bulges", [0.0] * len(c["cut"])))
    return out


def check_svg(path, j, r):
    import xml.etree.ElementTree as ET
    from svgelements import Path, Arc
    H = j["window"]["height"]
    joint, border = ALLOWANCES
    # The viewBox's user units are millimetres: each cut path's own "d" is
    # read (svgelements' document scaling to pixels would round them).
    cuts = {el.get("id"): el.get("d") for el in ET.parse(path).iter("{http://www.w3.org/2000/svg}path")
            if (el.get("id") or "").startswith("cut-")}
    tpl = templates(j)
    o = j["window"]["polygon"]
    worst_shape, worst_inset, arcs, segments, paths = 0.0, 0.0, 0, 0, 0
    for ident, d_attr in cuts.items():
        e = Path(d_attr)
        cell, cut, bul = tpl[int(ident[4:])]
        paths += 1
        edges = cell_edges(j, cell)
        for seg in e.segments():
            if isinstance(seg, Arc):
                arcs += 1
            segments += 1
        for k in range(64):
            q = e.point(k / 64)
            p = (q.x, H - q.y)
            # On the JSON template ...
            d = min(arc_distance(cut[i], cut[(i + 1) % len(cut)], bul[i], p) for i in range(len(cut)))
            worst_shape = max(worst_shape, d)
            # ... and exactly its allowance from the nearest lead: the cell's
            # interior edges (heart / 2) or the outline (the border came's).
            e_min = min(arc_distance(o[i], o[(i + 1) % len(o)], 0, p) for i in range(len(o))) - border
            for arcs_, nb in edges:
                if nb >= 0:
                    e_min = min(e_min, min(arc_distance(a, b, bl, p) for a, b, bl in arcs_) - joint)
            if abs(e_min) > worst_inset:
                worst_inset = abs(e_min)
                r["svg_worst_inset_at"] = [int(ident[4:]), p[0], p[1]]
    r["svg_cut_paths"] = paths
    r["svg_arc_commands"] = arcs
    r["svg_segments"] = segments
    r["svg_off_template_mm"] = worst_shape
    r["svg_inset_error_mm"] = worst_inset


def check_dxf(path, j, r):
    import ezdxf
    doc = ezdxf.readfile(path)
    aud = doc.audit()
    tpl = templates(j)
    ordered = [tpl[n] for n in sorted(tpl)]
    polys = [e for e in doc.modelspace() if e.dxftype() in ("LWPOLYLINE", "POLYLINE")]
    same = 0
    for e, (_, cut, bul) in zip(polys, ordered):
        if e.dxftype() == "LWPOLYLINE":
            got = [(p[0], p[1], p[2]) for p in e.get_points("xyb")]
        else:
            got = [(v.dxf.location[0], v.dxf.location[1], v.dxf.bulge) for v in e.vertices]
        want = [(p[0], p[1], b) for p, b in zip(cut, bul)]
        same += got == want
    r["dxf_errors"] = len(aud.errors)
    r["dxf_fixes"] = len(aud.fixes)
    r["dxf_polylines"] = len(polys)
    r["dxf_bulged_polylines_equal"] = same
    r["dxf_nonzero_bulges"] = sum(1 for e in polys for p in
                                  (e.get_points("xyb") if e.dxftype() == "LWPOLYLINE" else
                                   [(0, 0, v.dxf.bulge) for v in e.vertices]) if p[2] != 0)


def check_pdf(path, r):
    out = subprocess.run(["pdftocairo", "-svg", path, "-"], capture_output=True, text=True, check=True).stdout
    r["pdf_curve_commands"] = out.count(" C ")


def check_bom(path, j, r):
    area = 0.0
    with open(path) as f:
        for row in csv.DictReader(f):
            if row["section"] == "glass" and row["item"] == "total":
                area = float(row["area_m2"]) * 1e6
    tpl = templates(j)
    want = sum(ring_area(cut, bul) for _, cut, bul in tpl.values())
    r["bom_glass_rel_diff"] = abs(area - want) / want


ALLOWANCES = (0.8, 7.15)


def main():
    global ALLOWANCES
    d, name = sys.argv[1], sys.argv[2]
    if len(sys.argv) > 4:
        ALLOWANCES = (float(sys.argv[3]), float(sys.argv[4]))
    j = json.load(open(f"{d}/{name}.json"))
    r = {}
    check_json(j, r)
    for kind, path, fn in (("svg", f"{d}/{name}.svg", lambda p: check_svg(p, j, r)),
                           ("dxf", f"{d}/{name}.dxf", lambda p: check_dxf(p, j, r)),
                           ("pdf", f"{d}/{name}_pattern.pdf", lambda p: check_pdf(p, r)),
                           ("bom", f"{d}/{name}_bom.csv", lambda p: check_bom(p, j, r))):
        if os.path.exists(path):
            fn(path)
        else:
            r[kind + "_missing"] = True
    print(json.dumps(r))


main()
