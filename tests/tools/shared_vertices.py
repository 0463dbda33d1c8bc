#!/usr/bin/env python3
"""Shared vertices of a glassgen layout (NAME.json), read with Python's own
json parser (independent of glassgen's reader).

Checks: polygon[k] == vertices[ring[k]] bit for bit; the twin of every
interior edge runs between the same two vertex ids; and no position is split:
two polygon vertices closer than 1e-7 lattice units are one bit pattern.
Prints one summary line; exit 1 on a problem. With --count only the split
figures are printed (works on layouts without "vertices"/"ring" too).
"""
import json
import struct
import sys
from collections import defaultdict


def bits(p):
    return struct.pack("<dd", p[0], p[1])


def split_positions(j):
    """Positions (within 1e-7 lattice units) that appear with >1 bit pattern."""
    cw, ch = j["lattice"]["cell"]
    tol = 1e-7
    pts = {}
    users = defaultdict(set)
    for c in j["cells"]:
        for p in c["polygon"]:
            b = bits(p)
            pts[b] = (p[0] / cw, p[1] / ch)
            users[b].add(c["id"])
    grid = defaultdict(list)
    for b, (x, y) in pts.items():
        grid[(int(x // tol), int(y // tol))].append(b)
    split = set()
    for b, (x, y) in pts.items():
        gx, gy = int(x // tol), int(y // tol)
        for dx in (-1, 0, 1):
            for dy in (-1, 0, 1):
                for o in grid.get((gx + dx, gy + dy), ()):
                    if o != b and abs(pts[o][0] - x) <= tol and abs(pts[o][1] - y) <= tol:
                        split.add(b)
    shared = sum(1 for b in pts if len(users[b]) >= 2)
    points = len({(round(pts[b][0], 6), round(pts[b][1], 6)) for b in split})  # split points (approximate)
    return len(split), shared, len(pts), points


def check_rings(j):
    V = j["vertices"]
    cells = j["cells"]
    problems = []
    for c in cells:
        ring, poly = c["ring"], c["polygon"]
        if len(ring) != len(poly):
            problems.append(f"cell {c['id']}: ring and polygon lengths differ")
            continue
        for k, (v, p) in enumerate(zip(ring, poly)):
            if bits(V[v]) != bits(p):
                problems.append(f"cell {c['id']}: polygon[{k}] != vertices[ring[{k}]]")
    for c in cells:
        ring, en = c["ring"], c["edge_neighbors"]
        n = len(ring)
        for k in range(n):
            nb = en[k]
            if nb < 0:
                continue
            a, b = ring[k], ring[(k + 1) % n]
            d = cells[nb]
            m = len(d["ring"])
            ok = any(d["ring"][t] == b and d["ring"][(t + 1) % m] == a and d["edge_neighbors"][t] == c["id"]
                     for t in range(m))
            if not ok:
                problems.append(f"cell {c['id']} edge {k}: cell {nb} has no twin between vertices {b} and {a}")
    return problems


def main():
    args = [a for a in sys.argv[1:] if not a.startswith("--")]
    with open(args[0]) as f:
        j = json.load(f)
    split, shared, total, points = split_positions(j)
    if "--count" in sys.argv:
        print(f"{args[0]}: {len(j['cells'])} cells, {total} distinct positions, {shared} shared by 2+ cells, "
              f"{split} bit patterns at {points} points split (same point, other bits)")
        return 0
    problems = check_rings(j) if "vertices" in j else ["no top-level \"vertices\""]
    if split:
        problems.append(f"{split} positions split into different bit patterns")
    print(f"{args[0]}: {len(j['cells'])} cells, {len(j.get('vertices', []))} vertices, {shared} shared, "
          f"{len(problems)} problems" + ("; first: " + problems[0] if problems else ""))
    return 1 if problems else 0


if __name__ == "__main__":
    sys.exit(main())
