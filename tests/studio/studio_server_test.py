"""The studio's server on its own: Host/Origin checks, upload limits, bad
designs answered with the command line's message, a bounded fuzz loop on
loopback, concurrent tabs, and renders killed when cancelled or when their
tab goes."""
import json
import random
import threading
import time
import unittest

from studio_support import Studio, cli_error, photo_png, wait_for

DESIGN = {"size": "300x400", "cell": "45", "jitter": "0.8", "seed": "5"}


class StudioServer(unittest.TestCase):
    @classmethod
    def setUpClass(cls):
        cls.studio = Studio("--max-upload-mb", "1")

    @classmethod
    def tearDownClass(cls):
        cls.assertEqual(unittest.TestCase(), cls.studio.stop(), 0)

    def pattern(self, tab, design):
        return self.studio.request("POST", "/api/pattern?tab=" + tab, design)

    def test_serves_the_page_and_its_assets_only(self):
        for path, kind in [("/", "text/html"), ("/studio.js", "text/javascript"), ("/studio.css", "text/css")]:
            status, headers, body = self.studio.request("GET", path)
            self.assertEqual(status, 200, path)
            self.assertTrue(headers["Content-Type"].startswith(kind), headers)
            self.assertGreater(len(body), 1000)
        page = self.studio.request("GET", "/")[2].decode()
        self.assertNotIn("//cdn", page)
        self.assertNotRegex(page, r'(src|href)="https?://')
        for path in ["/../../etc/passwd", "/studio.pov", "/api/../studio.js/..", "/stainedglass.inc"]:
            self.assertEqual(self.studio.request("GET", path)[0], 404, path)

    def test_refuses_other_hosts_and_origins(self):
        own = "%s:%d" % (self.studio.host, self.studio.port)
        for headers in [{"Host": "evil.example"}, {"Host": "evil.example:%d" % self.studio.port},
                        {"Host": "127.0.0.1:1"}, {"Origin": "http://evil.example"},
                        {"Origin": "https://" + own}, {"Origin": "null"}]:
            status, _, body = self.studio.request("POST", "/api/tab", headers=headers)
            self.assertEqual(status, 403, headers)
            self.assertRegex(body.decode(), r"^glassgen: studio: (Host|Origin) '.*' is not this server", headers)
        for host in [own, "localhost:%d" % self.studio.port]:
            status, _, _ = self.studio.request("POST", "/api/tab", headers={"Host": host, "Origin": "http://" + host})
            self.assertEqual(status, 200, host)

    def test_bad_designs_get_the_command_lines_message(self):
        tab = self.studio.tab()
        for flag, value in [("cell", "-4"), ("jitter", "2"), ("size", "axb"), ("outline", "hexagon"),
                            ("seed", "x"), ("came", "-1")]:
            code, line = cli_error(["--" + flag, value])
            self.assertEqual(code, 2, line)
            status, _, body = self.pattern(tab, dict(DESIGN, **{flag: value}))
            self.assertEqual(status, 400, flag)
            self.assertEqual(body.decode().strip(), line, flag)
        for design, message in [("{", "design: not valid JSON"), ("[1, 2]", "design: expected a JSON object"),
                                ({"size": [3]}, "--size: expected a number or text"),
                                ({"out": "/tmp"}, "design: unknown field 'out'"),
                                ({"palette": "/etc/passwd"}, "--palette: the studio takes a built-in palette"),
                                ({"photo": True}, "--photo: this tab has no photo"),
                                ({"overrides": [{"piece": 1, "glass": "NOPE"}]}, "--override: piece 1"),
                                ({"cell": "0.5", "size": "5000x5000"}, "cells exceed the budget")]:
            status, _, body = self.pattern(tab, design)
            self.assertEqual(status, 400, design)
            self.assertIn(message, body.decode(), design)
            self.assertEqual(body.decode().count("\n"), 1, body)
        self.assertEqual(self.pattern("nope", DESIGN)[0], 404)
        self.assertEqual(self.pattern(tab, DESIGN)[0], 200)  # still up

    def test_upload_limits(self):
        tab = self.studio.tab()
        png = photo_png()
        cases = [(b"not a picture at all", 400, "--photo: not a picture"),
                 (png[: len(png) // 2], 400, "--photo"),  # truncated
                 (b"\x89PNG\r\n\x1a\n" + bytes(5000), 400, "--photo"),
                 (png + bytes(1024 * 1024), 413, "--max-upload-mb")]
        for body, status, message in cases:
            got, _, text = self.studio.request("POST", "/api/photo?tab=" + tab, body)
            self.assertEqual(got, status, message)
            self.assertIn(message, text.decode())
        self.assertEqual(self.studio.request("POST", "/api/photo?tab=" + tab, png)[0], 200)
        status, _, body = self.pattern(tab, dict(DESIGN, photo=True, sites="photo", colors="photo", pieces="60"))
        self.assertEqual(status, 200, body)
        self.assertEqual(json.loads(body)["layout"]["lattice"]["mode"], "sites")

    def test_fuzz_loop_on_loopback(self):
        """300 mutated or random requests: every answer is 200 or a 4xx line, and the server stays up."""
        rng = random.Random(25)
        tab = self.studio.tab()
        keys = list(DESIGN) + ["outline", "palette", "joining", "came", "pieces", "glasses", "overrides", "photo",
                               "distinct-neighbors", "focus", "bogus"]
        values = ["", "0", "-1", "1e308", "nan", "abc", "\u00e9\u0000", 3, -7, 0.5, True, None, [], {}, "x" * 300,
                  [{"piece": 2, "glass": "R1"}], [{"piece": "a"}], "40x40", "medieval"]
        paths = ["/api/pattern", "/api/photo", "/api/open", "/api/render/cancel", "/api/ping", "/api/zip?paper=b5"]
        t0 = time.monotonic()
        for k in range(300):
            if time.monotonic() - t0 > 120:
                break
            design = dict(DESIGN)
            for _ in range(rng.randint(1, 3)):
                design[rng.choice(keys)] = rng.choice(values)
            body = rng.choice([json.dumps(design), bytes(rng.randrange(256) for _ in range(rng.randint(0, 64))),
                               json.dumps(design)[: rng.randint(0, 40)]])
            path = rng.choice(paths)
            status, _, text = self.studio.request("POST", path + ("&" if "?" in path else "?") + "tab=" + tab, body)
            self.assertIn(status, (200, 400, 404, 413), (path, body, text))
            if status != 200:
                self.assertTrue(text.decode(errors="replace").startswith("glassgen: "), text)
        self.assertEqual(self.pattern(tab, DESIGN)[0], 200)

    def test_tabs_have_their_own_designs(self):
        tabs = [self.studio.tab() for _ in range(4)]
        answers = {}

        def run(k):
            answers[k] = self.pattern(tabs[k], dict(DESIGN, seed=str(k + 1), name="Tab%d" % k))

        threads = [threading.Thread(target=run, args=(k,)) for k in range(4)]
        for t in threads:
            t.start()
        for t in threads:
            t.join()
        alone = {}
        for k in range(4):
            status, _, body = answers[k]
            self.assertEqual(status, 200, body)
            a = json.loads(body)
            self.assertEqual(a["name"], "Tab%d" % k)
            self.assertEqual(a["layout"]["lattice"]["seed"], k + 1)
            alone[k] = json.loads(self.pattern(tabs[k], dict(DESIGN, seed=str(k + 1), name="Tab%d" % k))[2])
            self.assertEqual(a["svg"], alone[k]["svg"], "a tab's pattern does not depend on the others")
        # One tab's photo is not another's.
        self.assertEqual(self.studio.request("POST", "/api/photo?tab=" + tabs[0], photo_png())[0], 200)
        self.assertEqual(self.pattern(tabs[1], dict(DESIGN, photo=True))[0], 400)

    def test_a_burst_in_one_tab_runs_the_newest(self):
        """Six designs at once in one tab (a slider dragged): every answer is 200, the waiting ones are skipped."""
        tab = self.studio.tab()
        answers = []

        def run(k):
            answers.append(json.loads(self.pattern(tab, dict(DESIGN, seed=str(k)))[2]))

        threads = [threading.Thread(target=run, args=(k,)) for k in range(6)]
        for t in threads:
            t.start()
        for t in threads:
            t.join()
        made = [a for a in answers if not a.get("superseded")]
        self.assertGreaterEqual(len(made), 1)
        self.assertGreaterEqual(len(answers) - len(made), 1, "none skipped")
        self.assertEqual(len(answers), 6)

    def test_render_is_cancelled_and_killed_with_its_tab(self):
        tab = self.studio.tab()
        self.assertEqual(self.studio.request("POST", "/api/render?tab=" + tab, DESIGN)[0], 202)
        self.assertTrue(wait_for(lambda: self.studio.children(), 30), "POV-Ray started")
        self.studio.request("POST", "/api/render/cancel?tab=" + tab)
        state = wait_for(lambda: json.loads(self.studio.request("GET", "/api/render?tab=" + tab)[2])["state"]
                         if json.loads(self.studio.request("GET", "/api/render?tab=" + tab)[2])["state"] != "running"
                         else None, 30)
        self.assertEqual(state, "cancelled")
        self.assertTrue(wait_for(lambda: not self.studio.children(), 10), "POV-Ray killed")
        # Again, and close the tab this time.
        self.assertEqual(self.studio.request("POST", "/api/render?tab=" + tab, DESIGN)[0], 202)
        self.assertTrue(wait_for(lambda: self.studio.children(), 30))
        self.studio.request("POST", "/api/close?tab=" + tab)
        self.assertTrue(wait_for(lambda: not self.studio.children(), 10), "POV-Ray killed with its tab")
        self.assertEqual(self.studio.request("GET", "/api/render?tab=" + tab)[0], 404)


class StudioOptions(unittest.TestCase):
    def test_listen_binds_the_address_given_only(self):
        s = Studio("--listen", "127.0.0.2")
        try:
            self.assertEqual(s.host, "127.0.0.2")
            self.assertEqual(s.request("POST", "/api/tab")[0], 200)
            import socket
            with self.assertRaises(OSError):
                socket.create_connection(("127.0.0.1", s.port), timeout=2).close()
        finally:
            self.assertEqual(s.stop(), 0)

    def test_bad_options_name_the_flag(self):
        import subprocess
        from studio_support import GLASSGEN
        for args, message in [(["--port", "70000"], "--port: must be in [0, 65535]"),
                              (["--max-upload-mb", "0"], "--max-upload-mb: must be in [1, 4096]"),
                              (["--port"], "--port: needs a value"), (["--bogus"], "unknown option '--bogus'")]:
            r = subprocess.run([GLASSGEN, "studio", *args], capture_output=True, text=True, timeout=20)
            self.assertEqual(r.returncode, 2, args)
            self.assertIn(message, r.stderr)
            self.assertEqual(r.stderr.count("\n"), 1)


if __name__ == "__main__":
    unittest.main(verbosity=2)
