#!/usr/bin/env python3
"""Reads DXFs with ezdxf (a strict reader), audits each and prints, as JSON,
one line per file in the order given: the DXF version, $INSUNITS, audit
errors and fixes, reader warnings, and per layer the closed polylines (vertex
lists) and texts. Used by tests/dxf_test.cpp with Debian's python3-ezdxf and
with ezdxf 1.4 from PyPI (build/venv); several files per run because
importing ezdxf is most of a run's CPU time."""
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


def audit(path):
    """The JSON object for one file; `warnings` holds only this file's."""
    del warnings[:]
    doc = ezdxf.readfile(path)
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
    return {
        "ezdxf": ezdxf.__version__,
        "version": doc.dxfversion,
        "insunits": doc.header.get("$INSUNITS", None),
        "errors": [e.message for e in auditor.errors],
        "fixes": [f.message for f in auditor.fixes],
        "warnings": list(warnings),
        "layer_table": sorted(l.dxf.name for l in doc.layers),
        "layers": layers,
    }


for path in sys.argv[1:]:
    print(json.dumps(audit(path), default=float))
