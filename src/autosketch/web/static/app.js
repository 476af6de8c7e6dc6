// AutoSketch's drawing page: capture strokes, keep the drawing and its undo history (localStorage),
// send it as SVG text to the job API and show the new strokes as they arrive (SSE).
// All geometry and validation happen in Python; this file only records and displays.
"use strict";

const SVG_NS = "http://www.w3.org/2000/svg";
const STORE_KEY = "autosketch.drawing.v1";
const HISTORY_KEY = "autosketch.history.v1";
const MAX_UNDO = 100; // undo steps kept; the oldest go first
// Characters of undo history saved for a reload: with the drawing (at most the server's 2 MB
// body), well inside the ~5 million characters a browser's localStorage holds for a site.
const HISTORY_CHARS = 2_000_000;
const MIN_STEP = 1.5; // user units between recorded pointer samples (fewer, cleaner points)
const $ = (id) => document.getElementById(id);
const surface = $("surface"), drawingLayer = $("drawing"), pendingLayer = $("pending"), regionBox = $("region");

// The drawing: a viewBox and its items in order, each an element's markup: the user's
// strokes ("stroke") and the generated groups accepted from the server, verbatim ("generated").
// A loaded file keeps its own text in `source` (split by the server where additions go): its
// items are shown ("loaded": true) and the text is what is sent and saved, with the items
// added since inserted where the CLI's writer puts its group. Erasing one of its strokes
// drops the text, and the drawing goes on as the shown items.
let doc = { viewBox: [0, 0, 512, 512], items: [], source: null };
let undoStack = [], redoStack = [];
let tool = "pen", region = null, seed = 0, job = null, result = null, lastJobId = null;

function shown(d = doc) {
  const [x, y, w, h] = d.viewBox;
  const body = d.items.map((item) => item.markup + "\n").join("");
  return `<svg xmlns="${SVG_NS}" viewBox="${x} ${y} ${w} ${h}" width="${w}" height="${h}">\n${body}</svg>\n`;
}

function serialize(d = doc) {
  if (!d.source) return shown(d);
  const added = d.items.filter((item) => !item.loaded).map((item) => item.markup + "\n").join("");
  return d.source.before + added + d.source.after;
}

function parseSvg(svgText) {
  return new DOMParser().parseFromString(svgText, "image/svg+xml").documentElement;
}

function save() {
  localStorage.setItem(STORE_KEY, JSON.stringify({ doc, prompt: $("prompt").value, seed }));
}

// The undo and redo stacks, beside the drawing: the steps nearest the present that fit in
// HISTORY_CHARS (a loaded file is in every step), so a reload keeps the recent history and
// the drawing itself always has room.
function saveHistory() {
  const undo = newest(undoStack, HISTORY_CHARS);
  const redo = newest(redoStack, HISTORY_CHARS - undo.reduce((n, step) => n + step.length, 0));
  try {
    localStorage.setItem(HISTORY_KEY, JSON.stringify({ undo, redo }));
  } catch (err) {
    if (err.name !== "QuotaExceededError") throw err;
    localStorage.removeItem(HISTORY_KEY); // the browser's store is full: the drawing comes first
  }
}

// The last steps of `stack` (the nearest to the present) whose characters fit in `budget`.
function newest(stack, budget) {
  let start = stack.length;
  while (start > 0 && stack[start - 1].length <= budget) budget -= stack[--start].length;
  return stack.slice(start);
}

function render() {
  const [x, y, w, h] = doc.viewBox;
  surface.setAttribute("viewBox", `${x} ${y} ${w} ${h}`);
  const paper = surface.querySelector(".paper");
  paper.setAttribute("x", x); paper.setAttribute("y", y); paper.setAttribute("width", w); paper.setAttribute("height", h);
  const root = parseSvg(shown());
  drawingLayer.replaceChildren(...[...root.children].map((node, index) => {
    const copy = document.importNode(node, true);
    copy.dataset.item = index;
    return copy;
  }));
  save();
  saveHistory();
  $("undo").disabled = !undoStack.length;
  $("redo").disabled = !redoStack.length;
}

function change(update) {
  undoStack.push(JSON.stringify(doc));
  if (undoStack.length > MAX_UNDO) undoStack.shift();
  redoStack = [];
  update();
  render();
}

function undo() {
  if (!undoStack.length) return;
  redoStack.push(JSON.stringify(doc));
  doc = JSON.parse(undoStack.pop());
  render();
}

function redo() {
  if (!redoStack.length) return;
  undoStack.push(JSON.stringify(doc));
  doc = JSON.parse(redoStack.pop());
  render();
}

function userPoint(event) {
  const point = new DOMPoint(event.clientX, event.clientY).matrixTransform(surface.getScreenCTM().inverse());
  return [Math.round(point.x * 10) / 10, Math.round(point.y * 10) / 10];
}

// --- pointer input: pen, eraser, region -------------------------------------------------
let live = null; // the stroke or box being drawn

function eraseAt(event) {
  const hit = document.elementsFromPoint(event.clientX, event.clientY).find((el) => drawingLayer.contains(el) && el.tagName === "path");
  if (!hit) return;
  const top = hit.closest("#drawing > *");
  const index = Number(top.dataset.item);
  change(() => {
    if (doc.items[index].loaded) forgetSource();
    if (top === hit) { doc.items.splice(index, 1); return; }
    hit.remove(); // a generated stroke: its group loses it, the rest of the group stays
    const group = top.cloneNode(true);
    group.removeAttribute("data-item");
    if (group.querySelector("path")) doc.items[index].markup = new XMLSerializer().serializeToString(group);
    else doc.items.splice(index, 1);
  });
}

function forgetSource() {
  doc.source = null;
  doc.items.forEach((item) => { delete item.loaded; });
}

surface.addEventListener("pointerdown", (event) => {
  if (event.button !== 0) return;
  event.preventDefault();
  surface.setPointerCapture(event.pointerId);
  const p = userPoint(event);
  if (tool === "eraser") { live = { eraser: true }; eraseAt(event); return; }
  if (tool === "region") { live = { start: p }; showRegion([...p, ...p]); return; }
  const path = document.createElementNS(SVG_NS, "path");
  path.setAttribute("fill", "none");
  path.setAttribute("stroke", $("color").value);
  path.setAttribute("stroke-width", $("width").value);
  path.setAttribute("stroke-linecap", "round");
  path.setAttribute("stroke-linejoin", "round");
  drawingLayer.append(path);
  live = { path, points: [p] };
  path.setAttribute("d", pathData(live.points));
});

surface.addEventListener("pointermove", (event) => {
  if (!live) return;
  if (live.eraser) { eraseAt(event); return; }
  const p = userPoint(event);
  if (live.start) { showRegion([...live.start, ...p]); return; }
  const last = live.points[live.points.length - 1];
  if (Math.hypot(p[0] - last[0], p[1] - last[1]) < MIN_STEP) return;
  live.points.push(p);
  live.path.setAttribute("d", pathData(live.points));
});

function endPointer(event) {
  if (!live) return;
  const done = live;
  live = null;
  if (done.eraser) return;
  if (done.start) {
    const [x0, y0, x1, y1] = [...done.start, ...userPoint(event)];
    const box = [Math.min(x0, x1), Math.min(y0, y1), Math.max(x0, x1), Math.max(y0, y1)];
    setRegion(box[2] - box[0] > 2 && box[3] - box[1] > 2 ? box : null);
    return;
  }
  if (done.points.length === 1) done.points.push([done.points[0][0] + 0.1, done.points[0][1]]); // a dot
  done.path.setAttribute("d", pathData(done.points));
  const markup = new XMLSerializer().serializeToString(done.path).replace(` xmlns="${SVG_NS}"`, "");
  done.path.remove();
  change(() => doc.items.push({ type: "stroke", markup }));
}
surface.addEventListener("pointerup", endPointer);
surface.addEventListener("pointercancel", endPointer);

function pathData(points) {
  return points.map(([x, y], i) => `${i ? "L" : "M"}${x} ${y}`).join(" ");
}

function showRegion(box) {
  const [x0, y0, x1, y1] = box;
  regionBox.setAttribute("x", Math.min(x0, x1)); regionBox.setAttribute("y", Math.min(y0, y1));
  regionBox.setAttribute("width", Math.abs(x1 - x0)); regionBox.setAttribute("height", Math.abs(y1 - y0));
  regionBox.setAttribute("display", "inline");
}

function setRegion(box) {
  region = box;
  if (box) showRegion(box); else regionBox.setAttribute("display", "none");
  $("hint").textContent = box
    ? `Region: ${box.map((v) => Math.round(v)).join(", ")} (the new strokes go inside; press R and click to clear).`
    : "Region: none (the new strokes may go anywhere).";
}

function setTool(name) {
  tool = name;
  for (const t of ["pen", "eraser", "region"]) $(`tool-${t}`).setAttribute("aria-checked", String(t === name));
}

// --- completion jobs ------------------------------------------------------------------------
function say(text) { $("status").textContent = text; }
function fail(text) { $("error").textContent = text; $("error").hidden = !text; }

function showStrokes(strokes) {
  pendingLayer.replaceChildren(...strokes.map((s) => {
    const path = document.createElementNS(SVG_NS, "path");
    path.setAttribute("d", s.d);
    path.setAttribute("fill", "none");
    path.setAttribute("stroke-width", s.width);
    path.setAttribute("stroke-opacity", s.opacity);
    path.setAttribute("stroke-linecap", "round");
    return path;
  }));
}

// The plan's boxes (user units, as the drawing's viewBox): the first preview of where the
// new strokes go, each labelled with what goes there; the strokes' previews replace them.
function showPlan(items) {
  pendingLayer.replaceChildren(...items.filter((item) => item.box).map((item) => {
    const [x0, y0, x1, y1] = item.box;
    const group = document.createElementNS(SVG_NS, "g");
    group.setAttribute("class", "plan-box");
    const rect = document.createElementNS(SVG_NS, "rect");
    Object.entries({ x: x0, y: y0, width: x1 - x0, height: y1 - y0 }).forEach(([k, v]) => rect.setAttribute(k, v));
    const label = document.createElementNS(SVG_NS, "text");
    label.setAttribute("x", x0 + 4);
    label.setAttribute("y", y0 + 14);
    label.textContent = (item.count > 1 && item.kind !== "object" ? `${item.count} × ` : "") + item.what;
    group.append(rect, label);
    return group;
  }));
}

async function complete() {
  if (job) return;
  clearResult();
  fail("");
  const prompt = $("prompt").value;
  const body = { svg: serialize(), prompt, seed, region };
  say("Sending the drawing…");
  let response;
  try {
    response = await fetch("/api/jobs", { method: "POST", headers: { "Content-Type": "application/json" }, body: JSON.stringify(body) });
  } catch (err) { say(""); fail(`The server cannot be reached (${err.message}).`); return; }
  const answer = await response.json();
  if (!response.ok) { say(""); fail(answer.detail || `The server answered ${response.status}.`); return; }
  job = { id: answer.id, source: new EventSource(answer.events), frames: 0 };
  setBusy(true);
  const on = (kind, handler) => job.source.addEventListener(kind, (e) => handler(JSON.parse(e.data)));
  on("queued", (d) => say(`Waiting for a worker (position ${d.position})…`));
  on("started", () => say("Completing…"));
  on("style", (d) => { $("style").textContent = d.description; $("style-box").hidden = false; });
  on("progress", (d) => {
    $("progress").max = d.total || 1; $("progress").value = d.step;
    say({ guide: "Making the guidance image…", stage1: `Stage 1: fitting strokes, step ${d.step} of ${d.total}`,
          stage2: `Stage 2: restyling, round ${Math.min(d.step + 1, d.total)} of ${d.total}` }[d.stage] || d.stage);
  });
  on("plan", (d) => showPlan(d.items));
  on("preview", (d) => { job.frames += 1; pendingLayer.dataset.frames = job.frames; showStrokes(d.strokes); });
  on("done", (d) => {
    result = d;
    lastJobId = job.id;
    $("download-gif").disabled = false;
    showStrokes(d.strokes);
    const guide = (d.report && d.report.guide) || {};
    const note = guide.fallback ? ` Note: ${guide.fallback}.` : "";
    finishJob(`${d.strokes.length} new strokes in ${d.seconds.toFixed(1)} s: Accept, Reject or Try another.${note}`);
    $("result").hidden = false;
    $("accept").focus();
  });
  on("error", (d) => { finishJob(""); fail(d.message); });
  on("cancelled", () => { finishJob("Cancelled."); pendingLayer.replaceChildren(); });
  job.source.onerror = () => { if (job && job.source.readyState === EventSource.CLOSED) { finishJob(""); fail("The connection to the server was lost."); } };
}

function finishJob(text) {
  if (job) job.source.close();
  job = null;
  setBusy(false);
  say(text);
}

function setBusy(busy) {
  $("complete").disabled = busy;
  $("cancel").hidden = !busy;
  if (!busy) $("progress").value = 0;
}

function clearResult() {
  result = null;
  $("result").hidden = true;
  pendingLayer.replaceChildren();
  pendingLayer.dataset.frames = 0;
}

// After Accept or Reject the completion is over: its region box goes, and the pen is back.
function settle() {
  clearResult();
  setRegion(null);
  setTool("pen");
}

function accept() {
  if (!result) return;
  const group = result.group;
  settle();
  if (group) change(() => doc.items.push({ type: "generated", markup: group }));
  say("Accepted: keep drawing, or complete again.");
}

function reject() { settle(); say("Rejected."); }
function another() { seed += 1; clearResult(); complete(); }
async function cancel() { if (job) await fetch(`/api/jobs/${job.id}`, { method: "DELETE" }); }

// --- files -------------------------------------------------------------------------------
function download(blob, name) {
  const a = document.createElement("a");
  a.href = URL.createObjectURL(blob);
  a.download = name;
  document.body.append(a);
  a.click();
  a.remove();
  setTimeout(() => URL.revokeObjectURL(a.href), 1000);
}

async function loadFile(file) {
  fail("");
  const response = await fetch("/api/import", { method: "POST", headers: { "Content-Type": "application/json" },
                                                 body: JSON.stringify({ svg: await file.text() }) });
  const answer = await response.json();
  if (!response.ok) { fail(answer.detail); return; }
  const root = parseSvg(answer.svg);
  const box = root.getAttribute("viewBox").split(/[\s,]+/).map(Number);
  change(() => {
    doc = { viewBox: box, source: answer.source, items: [...root.children].map((node) => ({
      type: node.tagName === "g" ? "generated" : "stroke", loaded: Boolean(answer.source),
      markup: new XMLSerializer().serializeToString(node).replace(node.tagName === "g" ? "" : ` xmlns="${SVG_NS}"`, "") })) };
  });
  setRegion(null);
  say(`Loaded ${file.name}: ${answer.strokes} strokes.`);
}

async function downloadPng() {
  const response = await fetch("/api/render", { method: "POST", headers: { "Content-Type": "application/json" },
                                                body: JSON.stringify({ svg: serialize() }) });
  if (!response.ok) { fail((await response.json()).detail); return; }
  download(await response.blob(), "sketch.png");
}

// --- wiring -------------------------------------------------------------------------------
$("tool-pen").onclick = () => setTool("pen");
$("tool-eraser").onclick = () => setTool("eraser");
$("tool-region").onclick = () => { setTool("region"); setRegion(null); };
$("undo").onclick = undo;
$("redo").onclick = redo;
$("clear").onclick = () => { if (doc.items.length) change(() => { doc.items = []; doc.source = null; }); };
$("complete").onclick = complete;
$("cancel").onclick = cancel;
$("accept").onclick = accept;
$("reject").onclick = reject;
$("another").onclick = another;
$("download-svg").onclick = () => download(new Blob([serialize()], { type: "image/svg+xml" }), "sketch.svg");
$("download-png").onclick = downloadPng;
$("download-gif").onclick = async () => {
  const response = await fetch(`/api/jobs/${lastJobId}/progress.gif`);
  if (!response.ok) { fail((await response.json()).detail); return; }
  download(await response.blob(), "progress.gif");
};
$("load").onchange = (e) => { if (e.target.files[0]) loadFile(e.target.files[0]); e.target.value = ""; };
$("prompt").addEventListener("input", save);
surface.addEventListener("dragover", (e) => { e.preventDefault(); surface.classList.add("dropping"); });
surface.addEventListener("dragleave", () => surface.classList.remove("dropping"));
surface.addEventListener("drop", (e) => {
  e.preventDefault();
  surface.classList.remove("dropping");
  if (e.dataTransfer.files[0]) loadFile(e.dataTransfer.files[0]);
});

document.addEventListener("keydown", (e) => {
  const typing = e.target.tagName === "TEXTAREA" || e.target.tagName === "INPUT";
  const key = e.key.toLowerCase();
  if ((e.ctrlKey || e.metaKey) && key === "enter") { e.preventDefault(); complete(); return; }
  if ((e.ctrlKey || e.metaKey) && (key === "z" || key === "y") && !typing) {
    e.preventDefault();
    if (e.shiftKey || key === "y") redo(); else undo();
    return;
  }
  if (typing || e.ctrlKey || e.metaKey || e.altKey) return;
  if (key === "p") setTool("pen");
  else if (key === "e") setTool("eraser");
  else if (key === "r") { setTool("region"); setRegion(null); }
  else if (key === "a") accept();
  else if (key === "t" && result) another();
  else if (key === "escape") { if (job) cancel(); else if (result) reject(); else setRegion(null); }
});

(function restore() {
  try {
    const saved = JSON.parse(localStorage.getItem(STORE_KEY) || "null");
    if (saved && saved.doc && Array.isArray(saved.doc.items)) {
      doc = saved.doc;
      $("prompt").value = saved.prompt || "";
      seed = saved.seed || 0;
    }
  } catch (err) { localStorage.removeItem(STORE_KEY); }
  try {
    const history = JSON.parse(localStorage.getItem(HISTORY_KEY) || "null");
    const steps = (stack) => Array.isArray(stack) && stack.every((step) => typeof step === "string");
    if (history && steps(history.undo) && steps(history.redo)) { undoStack = history.undo; redoStack = history.redo; }
  } catch (err) { localStorage.removeItem(HISTORY_KEY); }
  render();
})();
