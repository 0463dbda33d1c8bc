"""What the studio's tests share: a `glassgen studio` of their own on a free
loopback port, requests to it, and a test photo made here."""
import http.client
import io
import json
import os
import re
import signal
import subprocess
import time

from PIL import Image, ImageDraw

GLASSGEN = os.environ.get("GLASSGEN_BIN", "glassgen")


class Studio:
    """`glassgen studio --port 0 ARGS` until stop(); its URL from its first line."""

    def __init__(self, *args):
        self.proc = subprocess.Popen([GLASSGEN, "studio", "--port", "0", *args], stdout=subprocess.PIPE,
                                     stderr=subprocess.PIPE, text=True)
        line = self.proc.stdout.readline()
        m = re.search(r"http://([^/:]+|\[[^\]]+\]):(\d+)/", line)
        if not m:
            self.proc.kill()
            raise RuntimeError("glassgen studio printed no URL: %r %r" % (line, self.proc.stderr.read()))
        self.host, self.port = m.group(1), int(m.group(2))
        self.url = "http://%s:%d/" % (self.host, self.port)

    def stop(self):
        if self.proc.poll() is None:
            self.proc.send_signal(signal.SIGTERM)
            try:
                self.proc.wait(20)
            except subprocess.TimeoutExpired:
                self.proc.kill()
                self.proc.wait()
        self.proc.stdout.close()
        self.proc.stderr.close()
        return self.proc.returncode

    def request(self, method, path, body=None, headers=None, timeout=120):
        """(status, headers, body bytes); Host is this server's unless given."""
        c = http.client.HTTPConnection(self.host.strip("[]"), self.port, timeout=timeout)
        h = {"Host": "%s:%d" % (self.host, self.port)}
        h.update(headers or {})
        if isinstance(body, (dict, list)):
            body = json.dumps(body)
        if isinstance(body, str):
            body = body.encode()
        if method == "POST" and body is None:
            body = b""
        c.request(method, path, body=body, headers=h)
        r = c.getresponse()
        out = (r.status, dict(r.getheaders()), r.read())
        c.close()
        return out

    def tab(self):
        status, _, body = self.request("POST", "/api/tab")
        assert status == 200, body
        return json.loads(body)["tab"]

    def children(self):
        """Process ids whose parent is the server (POV-Ray renders)."""
        kids = []
        for pid in os.listdir("/proc"):
            if not pid.isdigit():
                continue
            try:
                with open("/proc/%s/stat" % pid) as f:
                    fields = f.read().rsplit(")", 1)[1].split()
            except OSError:
                continue
            if int(fields[1]) == self.proc.pid and fields[0] != "Z":
                kids.append(int(pid))
        return kids


def photo_png(width=320, height=240):
    """A photo-like test picture: a sky gradient, a sun, hills and a house."""
    img = Image.new("RGB", (width, height))
    d = ImageDraw.Draw(img)
    for y in range(height):
        t = y / height
        d.line([(0, y), (width, y)], fill=(int(70 + 120 * t), int(130 + 80 * t), int(220 - 60 * t)))
    d.ellipse([width * 0.65, height * 0.1, width * 0.85, height * 0.35], fill=(250, 210, 60))
    d.polygon([(0, height * 0.7), (width * 0.4, height * 0.45), (width * 0.8, height * 0.7), (width, height * 0.6),
               (width, height), (0, height)], fill=(50, 130, 50))
    d.rectangle([width * 0.15, height * 0.55, width * 0.35, height * 0.8], fill=(170, 60, 40))
    d.polygon([(width * 0.12, height * 0.55), (width * 0.25, height * 0.42), (width * 0.38, height * 0.55)],
              fill=(90, 40, 30))
    out = io.BytesIO()
    img.save(out, "PNG")
    return out.getvalue()


def cli_error(args):
    """The one line `glassgen window ARGS` prints on stderr (and its code)."""
    r = subprocess.run([GLASSGEN, "window", "--formats", "none", *args], capture_output=True, text=True)
    return r.returncode, r.stderr.strip()


def wait_for(predicate, timeout=60, every=0.2):
    t0 = time.monotonic()
    while time.monotonic() - t0 < timeout:
        v = predicate()
        if v:
            return v
        time.sleep(every)
    return None
