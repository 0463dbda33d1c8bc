"""generator/bench/studio_bench.py: the studio's preview latency.

A `glassgen studio` on a free loopback port; one tab; the time from sending
a design to having the pattern (SVG, NAME.json, BOM) back, as the page waits
for it, over 10 requests after 2 warm-ups, each with another seed (a slider
move: nothing is cached). Lattice: a 420x600 mm window of 29 mm cells (~300
pieces); photo: a 320x240 test picture as 300 photo pieces with 12 glasses.
Aims: <= 200 ms (lattice) and <= 500 ms (photo) on 2 cores.
"""
import http.client
import json
import os
import re
import signal
import statistics
import struct
import subprocess
import time
import zlib

LATTICE = {"size": "420x600", "cell": "29", "jitter": "0.85"}
PHOTO = {"size": "420x600", "cell": "29", "photo": True, "sites": "photo", "colors": "photo", "pieces": "300",
         "glasses": "12"}
AIMS_MS = {"lattice": 200, "photo": 500}


def photo_png(w=320, h=240):
    """A sky, a sun and hills, as a PNG written here (no imaging library)."""
    rows = []
    for y in range(h):
        row = bytearray([0])
        for x in range(w):
            if (x - 0.75 * w) ** 2 + (y - 0.22 * h) ** 2 < (0.1 * w) ** 2:
                px = (250, 210, 60)
            elif y > h * (0.7 - 0.25 * max(0.0, 1 - abs(x / w - 0.4) / 0.4)):
                px = (50, 130 + (x * 7 % 40), 50)
            else:
                px = (70 + 120 * y // h, 130 + 80 * y // h, 220 - 60 * y // h)
            row += bytes(px)
        rows.append(bytes(row))

    def chunk(kind, data):
        return struct.pack(">I", len(data)) + kind + data + struct.pack(">I", zlib.crc32(kind + data))

    return (b"\x89PNG\r\n\x1a\n" + chunk(b"IHDR", struct.pack(">IIBBBBB", w, h, 8, 2, 0, 0, 0)) +
            chunk(b"IDAT", zlib.compress(b"".join(rows), 6)) + chunk(b"IEND", b""))


class _Studio:
    def __init__(self, glassgen):
        self.proc = subprocess.Popen([glassgen, "studio", "--port", "0"], stdout=subprocess.PIPE, text=True)
        m = re.search(r"http://127\.0\.0\.1:(\d+)/", self.proc.stdout.readline())
        if not m:
            self.proc.kill()
            raise RuntimeError("glassgen studio printed no URL")
        self.port = int(m.group(1))

    def post(self, path, body):
        c = http.client.HTTPConnection("127.0.0.1", self.port, timeout=300)
        c.request("POST", path, body=body, headers={"Host": "127.0.0.1:%d" % self.port})
        r = c.getresponse()
        data = r.read()
        c.close()
        if r.status != 200:
            raise RuntimeError("studio bench: %s: %d %s" % (path, r.status, data[:300]))
        return data

    def stop(self):
        self.proc.send_signal(signal.SIGTERM)
        self.proc.wait(30)
        self.proc.stdout.close()


def measure(studio, tab, design, runs):
    """Wall ms per request (client side), server ms, pieces."""
    wall, server, pieces = [], [], 0
    for k in range(runs + 2):
        body = json.dumps(dict(design, seed=str(100 + k))).encode()
        t0 = time.perf_counter()
        answer = json.loads(studio.post("/api/pattern?tab=" + tab, body))
        dt = (time.perf_counter() - t0) * 1000
        if k >= 2:
            wall.append(dt)
            server.append(answer["ms"])
        pieces = len({c["piece"] for c in answer["layout"]["cells"] if c["piece"] > 0})
    return wall, server, pieces


def section(ARGS, H, ctx):
    runs = 3 if ARGS.quick else 10
    studio = _Studio(os.path.join(ctx["build"], "bin", "glassgen"))
    rows = []
    try:
        tab = json.loads(studio.post("/api/tab", b""))["tab"]
        studio.post("/api/photo?tab=" + tab, photo_png())
        for kind, design in (("lattice", LATTICE), ("photo", PHOTO)):
            wall, server, pieces = measure(studio, tab, design, runs)
            med = statistics.median(wall)
            rows.append([kind, str(pieces), "%.0f" % med, "%.0f" % max(wall), "%.0f" % statistics.median(server),
                         "%d" % AIMS_MS[kind], "yes" if med <= AIMS_MS[kind] else "no"])
            ctx["say"]("studio bench: %s %d pieces: median %.0f ms (aim %d)" % (kind, pieces, med, AIMS_MS[kind]))
    finally:
        studio.stop()
    H["studio"] = rows
    load = os.getloadavg()[0]
    return ("## Studio preview latency\n\n"
            "`glassgen studio` (generator/bench/studio_bench.py): from sending a design to having its pattern back "
            "(SVG, NAME.json, BOM), %d requests after 2 warm-ups, a new seed each; load average %.1f at the end.\n\n"
            % (runs, load) +
            ctx["table"](["window", "pieces", "median ms", "max ms", "server ms (median)", "aim ms", "within aim"],
                         rows) + "\n")
