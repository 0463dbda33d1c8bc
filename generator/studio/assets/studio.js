// glassgen studio: the page. Every pattern, render and file comes from the
// server, which runs `glassgen window` on the design this page sends; the
// page only draws what comes back and keeps the design (with its overrides).
"use strict";

const $ = (id) => document.getElementById(id);
const MM_PER_IN = 25.4;

const state = {
  tab: null,
  photo: null,        // {url, width, height} of the uploaded photo
  focus: [0.5, 0.5],  // the photo's point kept in view (--focus)
  overrides: new Map(), // piece number -> glass code
  palette: [],        // [{code, color, name}] of the current palette
  layout: null,       // NAME.json of the last pattern
  selected: 0,        // piece number
  request: 0,         // the last pattern request sent; older answers are dropped
  name: "Window",
  renderPoll: null,
};

// ---- The design: what the server is asked to make (flags without dashes).

function sizeMm() {
  const k = $("units").value === "in" ? MM_PER_IN : 1;
  return [Number($("width").value) * k, Number($("height").value) * k];
}

function fmt(v) { return String(Math.round(v * 100) / 100); }

function design() {
  const [w, h] = sizeMm();
  const d = {
    name: $("name").value,
    outline: $("outline").value,
    size: $("outline").value === "rose" ? fmt(w) : fmt(w) + "x" + fmt(h),
    cell: $("cell").value,
    jitter: $("jitter").value,
    seed: $("seed").value,
    palette: $("palette").value || "medieval",
    joining: $("joining").value,
    came: $("came").value,
    "distinct-neighbors": $("distinct").checked,
    "fix-small": $("fix-small").value,
  };
  if (state.photo && $("use-photo").checked) {
    d.photo = true;
    d.sites = "photo";
    d.colors = "photo";
    d.pieces = $("pieces").value;
    // K glasses found in the photo, or (0) each piece snapped to the palette.
    d.glasses = $("glasses").value;
    if (Number(d.glasses) > 0) delete d.palette;
    d.focus = fmt(state.focus[0]) + "," + fmt(state.focus[1]);
    delete d["distinct-neighbors"];
  }
  if (state.overrides.size)
    d.overrides = [...state.overrides].sort((a, b) => a[0] - b[0]).map(([piece, glass]) => ({piece, glass}));
  return d;
}

// The page's controls from a design (opening a saved NAME.json).
function applyDesign(d) {
  const set = (id, v) => { if (v !== undefined) $(id).value = v; };
  set("name", d.name);
  set("outline", d.outline);
  if (d.size) {
    const [w, h] = String(d.size).split("x");
    $("units").value = "mm";
    $("width").value = w;
    $("height").value = h || w;
  }
  set("cell", d.cell); set("jitter", d.jitter); set("seed", d.seed); set("palette", d.palette);
  set("joining", d.joining); set("fix-small", d["fix-small"]); set("came", d.came); set("pieces", d.pieces); set("glasses", d.glasses);
  $("distinct").checked = !!d["distinct-neighbors"];
  if (d.focus) state.focus = d.focus.split(",").map(Number);
  state.overrides = new Map((d.overrides || []).map((o) => [Number(o.piece), String(o.glass)]));
  if (d.photo && !state.photo) showError("This design follows a photo: drop the same photo to see it.");
}

// ---- Talking to the server.

async function api(path, options = {}) {
  const sep = path.includes("?") ? "&" : "?";
  const res = await fetch(path + sep + "tab=" + state.tab, options);
  if (!res.ok) throw new Error((await res.text()).trim() || res.statusText);
  return res;
}

function postDesign(path, extra = "") {
  return api(path + extra, {method: "POST", headers: {"Content-Type": "application/json"},
                            body: JSON.stringify(design())});
}

function showError(text) {
  $("error").textContent = text;
  $("error").hidden = !text;
}

function setStatus(text) { $("status").textContent = text; }

// ---- The live pattern.

let timer = null;
function schedule(delay = 120) {
  clearTimeout(timer);
  $("pattern").classList.add("stale");
  timer = setTimeout(refresh, delay);
}

async function refresh() {
  const id = ++state.request;
  const t0 = performance.now();
  try {
    const res = await postDesign("/api/pattern");
    const answer = await res.json();
    if (id !== state.request || answer.superseded) return;  // a newer design is on its way
    showPattern(answer, performance.now() - t0);
    showError("");
  } catch (e) {
    if (id !== state.request) return;
    showError(e.message);
  }
  $("pattern").classList.remove("stale");
}

function showPattern(answer, ms) {
  state.layout = answer.layout;
  state.bom = answer.bom;
  state.name = answer.name;
  const box = $("pattern");
  box.innerHTML = answer.svg.replace(/^<\?xml[^>]*>\s*/, "");
  const svg = box.querySelector("svg");
  svg.removeAttribute("width");
  svg.removeAttribute("height");
  svg.id = "pattern-svg";
  addPhotoUnderlay(svg);
  for (const p of svg.querySelectorAll("#cut path[id^='cut-']"))
    p.addEventListener("click", () => selectPiece(Number(p.id.slice(4))));
  const cells = answer.layout.cells;
  const pieces = cells.filter((c) => c.piece > 0).length;
  const flagged = cells.filter((c) => c.piece > 0 && c.cut_flags).length;
  $("summary").textContent = `${pieces} pieces · ${flagged} flagged · ${Math.round(ms)} ms`;
  $("summary").dataset.pieces = pieces;
  $("summary").dataset.ms = Math.round(ms);
  box.dataset.version = String(state.request);
  if (answer.warnings) showError(answer.warnings.trim());
  selectPiece(state.selected && state.selected <= pieces ? state.selected : 0);
  setStatus("ready");
}

// The photo as the window shows it: scaled to cover, placed by the focus
// (the same framing as --fit cover), under the pieces' colours.
function addPhotoUnderlay(svg) {
  const on = !!(state.photo && $("use-photo").checked);
  $("show-photo").disabled = !on;
  $("pattern").classList.toggle("with-photo", on && $("show-photo").checked);
  if (!on) return;
  const outline = svg.querySelector("#cartoon path[stroke-width='0.25']");
  const colours = svg.querySelector("#colours");
  if (!outline || !colours) return;
  const b = outline.getBBox();
  const s = Math.max(b.width / state.photo.width, b.height / state.photo.height);
  const w = state.photo.width * s, h = state.photo.height * s;
  const ns = "http://www.w3.org/2000/svg";
  const clip = document.createElementNS(ns, "clipPath");
  clip.id = "photo-clip";
  clip.appendChild(outline.cloneNode());
  const img = document.createElementNS(ns, "image");
  img.id = "photo-underlay";
  img.setAttribute("href", state.photo.url);
  img.setAttribute("x", b.x - (w - b.width) * state.focus[0]);
  img.setAttribute("y", b.y - (h - b.height) * state.focus[1]);
  img.setAttribute("width", w);
  img.setAttribute("height", h);
  img.setAttribute("clip-path", "url(#photo-clip)");
  img.setAttribute("preserveAspectRatio", "none");
  svg.insertBefore(clip, colours);
  svg.insertBefore(img, colours);
}

// ---- Pieces: click to see one and change its glass.

function pieceCells(n) { return n > 0 && state.layout ? state.layout.cells.filter((c) => c.piece === n) : []; }

function polygonArea(p) {
  let a = 0;
  for (let k = 0; k < p.length; ++k) {
    const [x0, y0] = p[k], [x1, y1] = p[(k + 1) % p.length];
    a += x0 * y1 - x1 * y0;
  }
  return Math.abs(a) / 2;
}

function selectPiece(n) {
  state.selected = n;
  for (const p of document.querySelectorAll("#cut path.selected")) p.classList.remove("selected");
  const cells = pieceCells(n);
  $("piece-info").hidden = !cells.length;
  $("piece-none").hidden = !!cells.length;
  showOverrides();
  if (!cells.length) return;
  const path = document.getElementById("cut-" + n);
  if (path) path.classList.add("selected");
  const first = cells.find((c) => c.cut && c.cut.length) || cells[0];
  const cut = first.cut || [];
  const xs = cut.map((p) => p[0]), ys = cut.map((p) => p[1]);
  const units = $("units").value === "in";
  const len = (mm) => units ? (mm / MM_PER_IN).toFixed(2) + " in" : Math.round(mm) + " mm";
  $("piece-number").textContent = n;
  $("piece-glass").textContent = first.code + (state.overrides.has(n) ? " (changed)" : "");
  $("piece-swatch").style.background = first.color;
  $("piece-size").textContent = cut.length
    ? `cut ${len(Math.max(...xs) - Math.min(...xs))} × ${len(Math.max(...ys) - Math.min(...ys))}, ` +
      `${(polygonArea(cut) / 100).toFixed(1)} cm²` : "";
  $("piece-flags").textContent = first.cut_flags ? "flagged: " + first.cut_flags.replace(/,/g, ", ") : "";
  for (const s of $("swatches").children) s.classList.toggle("current", s.dataset.code === first.code);
}

function showOverrides() {
  const list = [...state.overrides].sort((a, b) => a[0] - b[0]).map(([p, g]) => `${p} → ${g}`);
  $("overrides").textContent = list.length ? "Changed pieces: " + list.join(", ") : "";
}

function setGlass(code) {
  if (!state.selected) return;
  if (code === null) state.overrides.delete(state.selected);
  else state.overrides.set(state.selected, code);
  showOverrides();
  schedule(0);
}

async function loadPalette() {
  const name = $("palette").value || "medieval";
  const res = await fetch("/api/palette?name=" + encodeURIComponent(name));
  const p = await res.json();
  state.palette = p.glasses;
  const box = $("swatches");
  box.innerHTML = "";
  for (const g of p.glasses) {
    const s = document.createElement("button");
    s.type = "button";
    s.className = "swatch";
    s.style.background = g.color;
    s.title = `${g.code}${g.name ? " " + g.name : ""}`;
    s.dataset.code = g.code;
    s.addEventListener("click", () => setGlass(g.code));
    box.appendChild(s);
  }
}

// ---- The photo: upload, then drag on it to choose the crop.

async function uploadPhoto(file) {
  if (!file) return;
  setStatus("uploading the photo…");
  try {
    await api("/api/photo", {method: "POST", body: file});
  } catch (e) {
    showError(e.message);
    setStatus("ready");
    return;
  }
  if (state.photo) URL.revokeObjectURL(state.photo.url);
  const url = URL.createObjectURL(file);
  const img = $("photo-img");
  img.src = url;
  await img.decode();
  state.photo = {url, width: img.naturalWidth, height: img.naturalHeight};
  state.overrides.clear();
  $("photo-panel").hidden = false;
  $("drop").hidden = true;
  $("show-photo").disabled = false;
  drawCropBox();
  schedule(0);
}

// The part of the photo the window shows (cover framing) as a box on it.
function drawCropBox() {
  if (!state.photo) return;
  const [w, h] = sizeMm();
  const pw = state.photo.width, ph = state.photo.height;
  const s = Math.max(w / pw, h / ph);
  const cw = w / s / pw, ch = h / s / ph;  // fractions of the photo
  const box = $("crop-box");
  box.style.width = cw * 100 + "%";
  box.style.height = ch * 100 + "%";
  box.style.left = (1 - cw) * state.focus[0] * 100 + "%";
  box.style.top = (1 - ch) * state.focus[1] * 100 + "%";
}

function dragCrop(event) {
  const r = $("crop").getBoundingClientRect();
  const clamp = (v) => Math.min(1, Math.max(0, v));
  state.focus = [clamp((event.clientX - r.left) / r.width), clamp((event.clientY - r.top) / r.height)];
  drawCropBox();
  schedule();
}

// ---- Render: POV-Ray in the server, draft then preview.

async function startRender() {
  $("render").disabled = true;
  $("render-cancel").disabled = false;
  $("render-state").textContent = "writing the window…";
  try {
    await postDesign("/api/render");
  } catch (e) {
    $("render-state").textContent = e.message;
    $("render").disabled = false;
    $("render-cancel").disabled = true;
    return;
  }
  let pictures = 0;
  clearInterval(state.renderPoll);
  state.renderPoll = setInterval(async () => {
    let s;
    try {
      s = await (await api("/api/render")).json();
    } catch (e) {
      return;
    }
    $("render-progress").value = s.progress;
    $("render-state").textContent = s.state === "running" ? `rendering ${s.stage}… ${Math.round(s.progress * 100)}%`
      : s.state === "done" ? "done (preview quality)" : s.state === "failed" ? s.message : s.state;
    if (s.pictures !== pictures) {
      pictures = s.pictures;
      const img = $("render-img");
      img.src = "/api/render.png?tab=" + state.tab + "&n=" + pictures;
      img.hidden = false;
      img.dataset.pictures = pictures;
    }
    if (s.state !== "running") {
      clearInterval(state.renderPoll);
      $("render").disabled = false;
      $("render-cancel").disabled = true;
    }
  }, 400);
}

// ---- Files.

function saveBlob(blob, name) {
  const a = document.createElement("a");
  a.href = URL.createObjectURL(blob);
  a.download = name;
  document.body.appendChild(a);
  a.click();
  a.remove();
  setTimeout(() => URL.revokeObjectURL(a.href), 10000);
}

async function downloadZip() {
  setStatus("making the shop files…");
  try {
    const res = await postDesign("/api/zip", "?paper=" + $("paper").value);
    saveBlob(await res.blob(), state.name + ".zip");
    setStatus("zip downloaded");
  } catch (e) {
    showError(e.message);
    setStatus("ready");
  }
}

function saveDesign() {
  if (!state.layout) return;
  // NAME.json as glassgen wrote it: its "args" and "overrides" are the design.
  saveBlob(new Blob([JSON.stringify(state.layout)], {type: "application/json"}), state.name + ".json");
}

async function openDesign(file) {
  if (!file) return;
  try {
    const res = await api("/api/open", {method: "POST", body: await file.text()});
    const d = await res.json();
    applyDesign(d);
    updateOutputs();
    await loadPalette();
    schedule(0);
  } catch (e) {
    showError(e.message);
  }
}

// ---- Wiring.

function updateOutputs() {
  const inch = $("units").value === "in";
  const cell = Number($("cell").value);
  $("cell-out").textContent = inch ? (cell / MM_PER_IN).toFixed(2) + " in" : cell + " mm";
  $("jitter-out").textContent = $("jitter").value;
  $("came-out").textContent = Number($("came").value) === 0 ? "no lead" : $("came").value + " mm";
  $("pieces-out").textContent = $("pieces").value;
  $("glasses-out").textContent = Number($("glasses").value) === 0 ? "the palette's" : $("glasses").value;
  drawCropBox();
}

function wire() {
  for (const id of ["name", "outline", "width", "height", "cell", "jitter", "seed", "joining", "came", "distinct", "fix-small",
                    "pieces", "glasses", "use-photo"])
    $(id).addEventListener("input", () => { updateOutputs(); schedule(); });
  $("units").addEventListener("change", () => {
    const k = $("units").value === "in" ? 1 / MM_PER_IN : MM_PER_IN;
    for (const id of ["width", "height"]) $(id).value = fmt(Number($(id).value) * k);
    updateOutputs();
  });
  $("palette").addEventListener("change", async () => { state.overrides.clear(); await loadPalette(); schedule(0); });
  $("new-pattern").addEventListener("click", () => {
    $("seed").value = Math.floor(Math.random() * 100000);
    schedule(0);
  });
  $("show-numbers").addEventListener("change", (e) => $("pattern").classList.toggle("no-numbers", !e.target.checked));
  $("show-lead").addEventListener("change", (e) => $("pattern").classList.toggle("no-lead", !e.target.checked));
  $("show-flags").addEventListener("change", (e) => $("pattern").classList.toggle("no-flags", !e.target.checked));
  $("show-photo").addEventListener("change", (e) => $("pattern").classList.toggle("with-photo", e.target.checked));
  $("piece-reset").addEventListener("click", () => setGlass(null));
  $("photo-file").addEventListener("change", (e) => uploadPhoto(e.target.files[0]));
  const drop = $("drop");
  drop.addEventListener("dragover", (e) => { e.preventDefault(); drop.classList.add("over"); });
  drop.addEventListener("dragleave", () => drop.classList.remove("over"));
  drop.addEventListener("drop", (e) => {
    e.preventDefault();
    drop.classList.remove("over");
    uploadPhoto(e.dataTransfer.files[0]);
  });
  let dragging = false;
  $("crop").addEventListener("pointerdown", (e) => { dragging = true; dragCrop(e); });
  window.addEventListener("pointermove", (e) => { if (dragging) dragCrop(e); });
  window.addEventListener("pointerup", () => { dragging = false; });
  $("remove-photo").addEventListener("click", () => {
    state.photo = null;
    state.overrides.clear();
    $("photo-panel").hidden = true;
    $("drop").hidden = false;
    $("photo-file").value = "";
    schedule(0);
  });
  $("render").addEventListener("click", startRender);
  $("render-cancel").addEventListener("click", () => api("/api/render/cancel", {method: "POST"}));
  $("download-zip").addEventListener("click", downloadZip);
  $("save-design").addEventListener("click", saveDesign);
  $("open-design").addEventListener("change", (e) => openDesign(e.target.files[0]));
  // The server keeps this tab's design while it hears from it; when the tab
  // goes, its render is killed.
  setInterval(() => api("/api/ping", {method: "POST"}).catch(() => {}), 5000);
  window.addEventListener("pagehide", () => navigator.sendBeacon("/api/close?tab=" + state.tab));
}

async function start() {
  const res = await fetch("/api/tab", {method: "POST"});
  const t = await res.json();
  state.tab = t.tab;
  $("palette").innerHTML = t.palettes.map((p) => `<option value="${p}">${p}</option>`).join("");
  $("palette").value = "medieval";
  $("drop").querySelector(".hint").textContent += ` Up to ${t.max_upload_mb} MB.`;
  wire();
  updateOutputs();
  await loadPalette();
  await refresh();
}

start().catch((e) => showError(e.message));
