#!/usr/bin/env python3
"""Reads a DXF with ezdxf (a strict reader), audits it and prints, as JSON:
the DXF version, $INSUNITS, audit errors and fixes, reader warnings, and per
layer the closed polylines (vertex lists) and texts. Used by tests/dxf_test.cpp
with Debian's python3-ezdxf and with ezdxf 1.4 from PyPI (build/venv)."""
import json
import logging
import sys

import ezdxf

warnings = []


class Collect(logging.Handler):
    def emit(self, record):
        if record.levelno >= logging.WARNING:
            warnings.append(record.getMessage())


logging.getLogger("ezdxf").addHandler(Collect())
doc = ezdxf.readfile(sys.argv[1])
auditor = doc.audit()
layers = {}
for e in doc.modelspace():
    layer = layers.setdefault(e.dxf.layer, {"polylines": [], "open": 0, "texts": []})
    kind = e.dxftype()
    if kind == "LWPOLYLINE":
        pts = [[p[0], p[1]] for p in e.get_points("xy")]
        closed = e.closed
    elif kind == "POLYLINE":
        pts = [[v.dxf.location[0], v.dxf.location[1]] for v in e.vertices]
        closed = e.is_closed
    elif kind == "TEXT":
        layer["texts"].append(e.dxf.text)
        continue
    else:
        continue
    layer["polylines"].append(pts)
    layer["open"] += 0 if closed else 1
print(json.dumps({
    "ezdxf": ezdxf.__version__,
    "version": doc.dxfversion,
    "insunits": doc.header.get("$INSUNITS", None),
    "errors": [e.message for e in auditor.errors],
    "fixes": [f.message for f in auditor.fixes],
    "warnings": warnings,
    "layer_table": sorted(l.dxf.name for l in doc.layers),
    "layers": layers,
}, default=float))
