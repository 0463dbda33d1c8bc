"""The studio's page in a real browser (Debian's headless Chromium, driven by
Selenium): a lattice window, a slider that changes it, a photo that makes a
photo pattern, one piece's glass changed and found in the downloaded SVG and
BOM, a render that shows a picture, and the shop zip checked file by file.
A failing test leaves a screenshot in STUDIO_SHOTS (default: the build's
studio-shots folder)."""
import csv
import io
import json
import os
import re
import subprocess
import tempfile
import time
import unittest
import xml.etree.ElementTree as ET
import zipfile

import ezdxf

from PIL import Image
from selenium import webdriver
from selenium.webdriver.chrome.service import Service
from selenium.webdriver.common.by import By
from selenium.webdriver.common.keys import Keys
from selenium.webdriver.support.ui import WebDriverWait

from studio_support import Studio, photo_png

SHOTS = os.environ.get("STUDIO_SHOTS", os.path.join(os.getcwd(), "studio-shots"))


def bom_counts(text):
    """Glass code -> pieces, from NAME_bom.csv."""
    return {r["item"]: int(r["pieces"]) for r in csv.DictReader(io.StringIO(text)) if r["section"] == "glass"}


class StudioPage(unittest.TestCase):
    @classmethod
    def setUpClass(cls):
        cls.studio = Studio()
        cls.downloads = tempfile.mkdtemp(prefix="glassgen-studio-downloads-")
        o = webdriver.ChromeOptions()
        for a in ["--headless=new", "--no-sandbox", "--disable-dev-shm-usage", "--window-size=1400,900",
                  "--disable-gpu"]:
            o.add_argument(a)
        o.add_experimental_option("prefs", {"download.default_directory": cls.downloads,
                                            "download.prompt_for_download": False})
        o.set_capability("goog:loggingPrefs", {"browser": "ALL"})
        cls.browser = webdriver.Chrome(service=Service("/usr/bin/chromedriver"), options=o)
        cls.browser.set_script_timeout(60)

    @classmethod
    def tearDownClass(cls):
        cls.browser.quit()
        cls.studio.stop()
        for f in os.listdir(cls.downloads):
            os.remove(os.path.join(cls.downloads, f))
        os.rmdir(cls.downloads)

    def setUp(self):
        self.browser.get(self.studio.url)
        self.wait_pattern(0)

    def tearDown(self):
        failed = any(e for _, e in (self._outcome.result.errors + self._outcome.result.failures)
                     if _ is self) if hasattr(self._outcome, "result") else False
        if failed:
            os.makedirs(SHOTS, exist_ok=True)
            path = os.path.join(SHOTS, self._testMethodName + ".png")
            self.browser.save_screenshot(path)
            print("screenshot kept:", path)
        errors = [e for e in self.browser.get_log("browser") if e["level"] == "SEVERE"]
        self.assertEqual(errors, [], "console errors")

    # ---- helpers

    def js(self, script, *args):
        return self.browser.execute_script(script, *args)

    def version(self):
        return int(self.js("return Number(document.getElementById('pattern').dataset.version || 0)"))

    def wait_pattern(self, after, timeout=60):
        """Waits until a pattern newer than request `after` is shown; returns its version."""
        WebDriverWait(self.browser, timeout).until(
            lambda b: self.version() > after and not self.js("return document.getElementById('pattern')"
                                                             ".classList.contains('stale')"))
        self.assertTrue(self.js("return document.getElementById('error').hidden"),
                        self.browser.find_element(By.ID, "error").text)
        return self.version()

    def pieces(self):
        return int(self.browser.find_element(By.ID, "summary").get_attribute("data-pieces"))

    def svg(self):
        return self.browser.find_element(By.CSS_SELECTOR, "#pattern svg")

    def download(self, button, suffix, timeout=120):
        before = set(os.listdir(self.downloads))
        self.browser.find_element(By.ID, button).click()

        def done():
            new = [f for f in set(os.listdir(self.downloads)) - before if f.endswith(suffix)]
            return new[0] if new else None

        name = WebDriverWait(self.browser, timeout).until(lambda b: done())
        time.sleep(0.2)
        with open(os.path.join(self.downloads, name), "rb") as f:
            return name, f.read()

    def upload_photo(self):
        path = os.path.join(self.downloads, "photo-upload.png")
        with open(path, "wb") as f:
            f.write(photo_png())
        v = self.version()
        self.browser.find_element(By.ID, "photo-file").send_keys(path)  # the page reads it later: keep it
        return self.wait_pattern(v, 120)

    # ---- tests

    def test_lattice_window_and_slider(self):
        self.assertEqual(self.js("return state.layout.lattice.cell"), [40, 40])
        first = self.pieces()
        self.assertGreater(first, 50)
        self.assertGreater(len(self.svg().find_elements(By.CSS_SELECTOR, "#cut path[id^='cut-']")), 50)
        cells_before = self.js("return JSON.stringify(state.layout.cells.map(c => c.polygon))")
        slider = self.browser.find_element(By.ID, "cell")
        v = self.version()
        for _ in range(15):
            slider.send_keys(Keys.ARROW_RIGHT)  # real key presses: input events, debounced
        self.wait_pattern(v)
        self.assertEqual(self.js("return state.layout.lattice.cell"), [55, 55])
        self.assertLess(self.pieces(), first)
        self.assertNotEqual(self.js("return JSON.stringify(state.layout.cells.map(c => c.polygon))"), cells_before)
        # Toggles hide layers.
        self.browser.find_element(By.ID, "show-numbers").click()
        self.assertFalse(self.svg().find_element(By.ID, "labels").is_displayed())

    def test_photo_gives_a_photo_pattern(self):
        self.upload_photo()
        self.assertEqual(self.js("return state.layout.lattice.mode"), "sites")
        self.assertEqual(self.js("return state.layout.args.includes('--sites')"), True)
        self.assertEqual(abs(self.pieces() - 300) < 60, True, self.pieces())
        self.assertTrue(self.svg().find_elements(By.ID, "photo-underlay"))
        # The photo's colours: its sky, grass and sun, not the palette's.
        colours = set(self.js("return state.layout.cells.filter(c => c.piece > 0).map(c => c.color)"))
        self.assertGreater(len(colours), 5)
        greens = [c for c in colours if int(c[3:5], 16) > int(c[1:3], 16) + 30 and int(c[3:5], 16) > int(c[5:7], 16)]
        self.assertTrue(greens, colours)
        # Dragging on the photo moves the crop.
        v = self.version()
        crop = self.browser.find_element(By.ID, "crop")
        webdriver.ActionChains(self.browser).move_to_element_with_offset(crop, 5, 0).click().perform()
        self.wait_pattern(v)
        self.assertIn("--focus", self.js("return state.layout.args"))
        if os.environ.get("STUDIO_KEEP_SHOTS"):  # the README's picture
            self.browser.save_screenshot(os.environ["STUDIO_KEEP_SHOTS"])

    def test_piece_glass_change_reaches_svg_bom_and_zip(self):
        v = self.version()
        piece = 5
        self.svg().find_element(By.ID, "cut-%d" % piece).click()
        self.assertEqual(self.browser.find_element(By.ID, "piece-number").text, str(piece))
        before = self.browser.find_element(By.ID, "piece-glass").text
        swatch = next(s for s in self.browser.find_elements(By.CSS_SELECTOR, "#swatches .swatch")
                      if s.get_attribute("data-code") != before)
        code = swatch.get_attribute("data-code")
        counts_before = bom_counts(self.js("return state.bom"))
        swatch.click()
        self.wait_pattern(v)
        self.assertEqual(self.browser.find_element(By.ID, "piece-glass").text, code + " (changed)")
        name, data = self.download("download-zip", ".zip")
        self.assertEqual(name, "Window.zip")
        z = zipfile.ZipFile(io.BytesIO(data))
        svg = z.read("Window.svg").decode()
        self.assertRegex(svg, r'font-weight="bold">%d</text><text[^>]*>%s</text>' % (piece, re.escape(code)))
        counts = bom_counts(z.read("Window_bom.csv").decode())
        self.assertEqual(counts[code], counts_before.get(code, 0) + 1)
        self.assertEqual(counts[before], counts_before[before] - 1)
        layout = json.loads(z.read("Window.json"))
        self.assertEqual(layout["overrides"], [{"piece": piece, "glass": code}])
        self.check_zip(z)

    def check_zip(self, z):
        names = set(z.namelist())
        expected = {"Window.json", "Window.svg", "Window.dxf", "Window_bom.csv", "Window_pattern.pdf", "Window.inc",
                    "Window_came.inc", "Window_glass.inc", "Window_color.png", "Window_filter.png", "Window_id.png",
                    "Window_lead.png"}
        self.assertTrue(expected <= names, expected - names)
        pages = sorted(n for n in names if re.fullmatch(r"Window_page_\d\d\.svg", n))
        self.assertTrue(pages, names)
        self.assertEqual(names - expected - set(pages), set())
        self.assertEqual(z.testzip(), None)
        with tempfile.TemporaryDirectory() as d:
            z.extractall(d)
            for n in ["Window.svg"] + pages:
                root = ET.parse(os.path.join(d, n)).getroot()
                self.assertTrue(root.tag.endswith("svg"), n)
                r = subprocess.run(["rsvg-convert", "-o", os.path.join(d, "check.png"), os.path.join(d, n)], capture_output=True)
                self.assertEqual(r.returncode, 0, (n, r.stderr))
            info = subprocess.run(["pdfinfo", os.path.join(d, "Window_pattern.pdf")], capture_output=True, text=True)
            self.assertEqual(info.returncode, 0, info.stderr)
            self.assertEqual(int(re.search(r"Pages:\s+(\d+)", info.stdout).group(1)), len(pages))
            self.assertIn("595", info.stdout)  # A4 width, points
            # ezdxf reads the DXF: one closed template per piece that has glass.
            doc = ezdxf.readfile(os.path.join(d, "Window.dxf"))
            templates = [e for e in doc.modelspace() if e.dxftype() == "LWPOLYLINE" and e.closed]
            pieces = json.loads(z.read("Window.json"))["cells"]
            self.assertEqual(len(templates), len({c["piece"] for c in pieces if c["piece"] > 0}))
            for n in ["Window_color.png", "Window_filter.png", "Window_id.png", "Window_lead.png"]:
                with Image.open(os.path.join(d, n)) as im:
                    im.load()
                    self.assertGreater(im.size[0], 100, n)
            inc = z.read("Window.inc").decode()
            self.assertIn("#declare Window_Width", inc)
            self.assertIn('"Window_color.png"', inc)
            # POV-Ray itself parses NAME.inc with the library.
            pov = os.path.join(d, "check.pov")
            with open(pov, "w") as f:
                f.write('#version 3.7;\n#include "stainedglass.inc"\n#include "Window.inc"\n'
                        "camera { location <0, 0, -1> look_at 0 } object { Window scale 0.001 }\n")
            lib = os.path.join(os.environ.get("GLASSGEN_SOURCE_DIR", "."), "pov")
            r = subprocess.run(["povray", "+I" + pov, "+O" + os.path.join(d, "c.png"), "+W16", "+H12", "-D",
                                "+L" + d, "+L" + lib, "+L/usr/share/povray-3.7/include"], capture_output=True,
                               text=True, cwd=d, timeout=300)
            self.assertEqual(r.returncode, 0, r.stderr[-2000:])

    def test_render_shows_a_picture(self):
        """The draft's picture, then Cancel stops the preview."""
        self.browser.find_element(By.ID, "render").click()
        WebDriverWait(self.browser, 400).until(
            lambda b: self.js("const i = document.getElementById('render-img');"
                              "return !i.hidden && i.complete && i.naturalWidth > 0 && Number(i.dataset.pictures) >= 1"))
        stats = self.js("""
            const i = document.getElementById('render-img'), c = document.createElement('canvas');
            c.width = i.naturalWidth; c.height = i.naturalHeight;
            const g = c.getContext('2d'); g.drawImage(i, 0, 0);
            const d = g.getImageData(0, 0, c.width, c.height).data, seen = new Set();
            let sum = 0, sum2 = 0, n = 0;
            for (let k = 0; k < d.length; k += 4) {
              const y = 0.3 * d[k] + 0.59 * d[k + 1] + 0.11 * d[k + 2];
              sum += y; sum2 += y * y; ++n; seen.add((d[k] >> 4) * 256 + (d[k + 1] >> 4) * 16 + (d[k + 2] >> 4));
            }
            return [c.width, c.height, sum / n, Math.sqrt(sum2 / n - (sum / n) ** 2), seen.size];""")
        width, height, mean, sd, colours = stats
        self.assertIn((width, height), [(320, 240), (640, 480)])
        self.assertGreater(mean, 20)  # not black
        self.assertGreater(sd, 20)    # not flat
        self.assertGreater(colours, 50)
        state = self.browser.find_element(By.ID, "render-state").text
        if "done" not in state:
            self.browser.find_element(By.ID, "render-cancel").click()
            WebDriverWait(self.browser, 60).until(
                lambda b: self.browser.find_element(By.ID, "render-state").text in ("cancelled", "done (preview quality)"))
        self.assertFalse(self.studio.children(), "POV-Ray still running")

    def test_save_and_reopen_a_design(self):
        v = self.version()
        self.svg().find_element(By.ID, "cut-3").click()
        self.browser.find_elements(By.CSS_SELECTOR, "#swatches .swatch")[0].click()
        v = self.wait_pattern(v)
        seed = self.browser.find_element(By.ID, "seed")
        seed.clear()
        seed.send_keys("77")
        v = self.wait_pattern(v)
        svg = self.js("return document.querySelector('#pattern svg').outerHTML").replace(' class="selected"', "")
        name, data = self.download("save-design", ".json")
        self.browser.get(self.studio.url)
        v = self.wait_pattern(0)
        path = os.path.join(self.downloads, "reopen.json")
        with open(path, "wb") as f:
            f.write(data)
        self.browser.find_element(By.ID, "open-design").send_keys(path)
        self.wait_pattern(v)
        self.assertEqual(self.browser.find_element(By.ID, "seed").get_attribute("value"), "77")
        self.assertEqual(self.js("return document.querySelector('#pattern svg').outerHTML"), svg)
        self.assertEqual(self.js("return state.layout.overrides[0].piece"), 3)


if __name__ == "__main__":
    unittest.main(verbosity=2)
