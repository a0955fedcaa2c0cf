// The page: load a part, set the sizing, place controls on the part, preview
// the boundary, mesh through the gateway, look at the quality, download,
// and edit a control to see only the faces it reaches meshed again.
import {
  buildRequest, describeError, discretize, isCancel, reportJson, requestJson, streamMesh,
} from "./api.js";
import { ControlList } from "./control_list.js";
import { planEdit, runEdit } from "./edit.js";
import { MeshView } from "./mesh_view.js";
import { showMarkers, showPreview } from "./overlays.js";
import { showFaceTable, showSummary } from "./panels.js";
import { formatOf, niceSize, partFromAccepted } from "./part.js";
import { drawColourBar, scaleOf } from "./quality.js";
import { Viewer } from "./viewer.js";
import { writeBdf, writeInp, writeMsh41, writeVtk, writeVtu } from "./writers.js";

const $ = (id) => document.getElementById(id);
const viewer = new Viewer($("view"));
const meshView = new MeshView(viewer);
const state = {
  part: null, // { name, bytes, format, ...partFromAccepted }
  preview: null, // Accepted of the last discretize_only
  baseline: null, // Accepted (edges, digests) the shown mesh was made on
  faces: new Map(), // face id → face arrays
  summary: null, // the server's Summary of the whole mesh, null after an edit
  seconds: 0,
  changed: new Set(),
  errorFace: -1,
  lastEdit: null, // { ms, changed, kept }
  run: null, // AbortController of the call in flight
  runs: 0, // calls finished (tests wait on it)
};
window.__bicameral = state; // read by the browser tests and the benchmark
window.__bicameralViewer = viewer;

const controlList = new ControlList($("controls"), $("undo"), {
  onChange: (controls, reason) => controlsChanged(reason),
  onSelect: (i) => drawMarkers(i),
});
window.__bicameralControls = controlList;

// With a mesh on screen the zones are drawn faintly, so the chambers show.
function drawMarkers(selected = -1) {
  showMarkers(viewer, controlList.controls, settings().element, selected, state.faces.size > 0);
}

function settings() {
  return {
    globalSize: Number($("global-size").value),
    element: $("element-type").value,
    beta: Number($("beta").value),
    featureAngle: Number($("feature-angle").value),
    curvatureSegments: Number($("curvature-segments").value),
    minSize: Number($("min-size").value || 0),
    smallFeatureTolerance: Number($("small-feature-tolerance").value || 0),
    smoothing: $("smoothing").checked,
  };
}

function setStatus(text) {
  $("status").textContent = text;
}

function clearErrors() {
  $("error").textContent = "";
  document.querySelectorAll(".field-error").forEach((el) => (el.textContent = ""));
  controlList.showErrors(new Map());
  state.errorFace = -1;
}

// An error where it belongs: beside the control or field it names, on the
// face it names, and in the run box.
function showError(err) {
  const e = describeError(err);
  const text = `${e.code}: ${e.message}`;
  $("error").textContent = text;
  if (e.control >= 0) controlList.showErrors(new Map([[e.control, text]]));
  const field = document.querySelector(`.field-error[data-field="${e.path}"]`);
  if (field) field.textContent = text;
  if (e.face >= 0) state.errorFace = e.face;
  refreshFaces();
  setStatus(e.code);
}

function enable() {
  const busy = state.run !== null, part = state.part !== null, mesh = state.faces.size > 0;
  $("preview").disabled = busy || !part;
  $("mesh").disabled = busy || !part;
  $("cancel").disabled = !busy;
  for (const id of ["dl-msh", "dl-vtk", "dl-vtu", "dl-inp", "dl-bdf", "dl-report", "worst"]) $(id).disabled = busy || !mesh;
  $("dl-request").disabled = !part;
}

// One call at a time: a new one cancels the one in flight.
async function exclusive(fn) {
  state.run?.abort();
  const run = new AbortController();
  state.run = run;
  enable();
  try {
    return await fn(run.signal);
  } catch (err) {
    if (isCancel(err) && run.signal.aborted && state.run !== run) return undefined; // superseded
    if (isCancel(err)) {
      $("error").textContent = "CANCELLED";
      setStatus("CANCELLED");
    } else showError(err);
    return undefined;
  } finally {
    if (state.run === run) state.run = null;
    state.runs += 1;
    enable();
  }
}

function defaults() {
  const s = settings().globalSize;
  return { size: niceSize(s / 8), radius: niceSize(s * 1.5) };
}

async function loadFile(file) {
  const format = formatOf(file.name);
  if (!format) {
    showError(new Error(`${file.name}: not a part the server reads (STL, OBJ, OFF, PLY, MSH 4.1)`));
    return;
  }
  const bytes = new Uint8Array(await file.arrayBuffer());
  state.part = { name: file.name, bytes, format };
  state.faces.clear();
  state.summary = state.baseline = null;
  meshView.clear();
  controlList.clearAll();
  $("part-name").textContent = `${file.name} (${(bytes.length / 1024).toFixed(0)} KiB)`;
  await readPart(true);
}

// Reads the part through the server (its readers, its topology); a new part
// gets a global size of about 1/25 of its diagonal.
async function readPart(fresh) {
  clearErrors();
  await exclusive(async (signal) => {
    const probe = { ...settings(), globalSize: fresh || !(settings().globalSize > 0) ? 1e9 : settings().globalSize, element: "tri" };
    const accepted = await discretize(state.part, probe, [], { withSurface: true, signal });
    Object.assign(state.part, partFromAccepted(accepted));
    if (fresh || !(settings().globalSize > 0)) $("global-size").value = String(niceSize(state.part.diagonal / 25));
    viewer.showPart(state.part);
    viewer.setPartVisible(true);
    const c = state.part.counts;
    $("part-info").textContent = `${c.faces} faces, ${c.edges} edges, ${c.vertices} vertices, ${state.part.triangles.length / 3} triangles`;
    $("drop-hint").classList.add("hidden");
    refreshFaces();
  });
  await preview();
}

async function preview() {
  if (!state.part) return;
  clearErrors();
  await exclusive(async (signal) => {
    const accepted = await discretize(state.part, settings(), controlList.controls, { signal });
    state.preview = accepted;
    $("estimate").textContent = Number(accepted.estimatedElements).toLocaleString("en");
    if ($("show-preview").checked) showPreview(viewer, accepted);
    setStatus("preview");
  });
}

function addFace(face) {
  state.faces.set(face.faceId, face);
  meshView.setFace(face);
}

async function meshAll() {
  if (!state.part) return;
  clearErrors();
  const start = performance.now();
  await exclusive(async (signal) => {
    const request = buildRequest(state.part, settings(), controlList.controls, { options: { includeEdgeDiscretization: true } });
    state.faces.clear();
    state.changed.clear();
    meshView.clear();
    viewer.clear("preview");
    $("progress").value = 0;
    setStatus("meshing…");
    const { accepted, summary } = await streamMesh(request, {
      signal,
      onAccepted: (a) => {
        $("run-info").textContent = `${a.faceCount} faces, about ${Number(a.estimatedElements).toLocaleString("en")} elements`;
        viewer.setPartVisible(false);
      },
      onFace: addFace,
      onProgress: (done, total) => ($("progress").value = total ? done / total : 1),
    });
    state.baseline = accepted;
    state.summary = summary;
    state.seconds = (performance.now() - start) / 1000;
    drawMarkers();
    $("progress").value = 1;
    setStatus(`meshed: ${summary.elements} elements in ${state.seconds.toFixed(2)} s`);
    refreshQuality();
  });
  if (state.faces.size === 0) viewer.setPartVisible(true);
}

// A control changed: preview, and with a mesh on screen, re-mesh the faces
// whose digest changed (the others stay node for node).
async function controlsChanged() {
  drawMarkers();
  if (!state.baseline || !$("auto-remesh").checked) return preview();
  clearErrors();
  const start = performance.now();
  const full = await exclusive(async (signal) => {
    const plan = await planEdit(state.baseline, state.faces, state.part, settings(), controlList.controls, signal);
    if (plan.full) return true;
    state.preview = plan.accepted;
    $("estimate").textContent = Number(plan.accepted.estimatedElements).toLocaleString("en");
    setStatus(`re-meshing ${plan.changed.length} of ${plan.accepted.faceCount} faces…`);
    for (const [id, face] of plan.kept) state.faces.set(id, face);
    const planned = performance.now();
    await runEdit(plan, state.part, settings(), controlList.controls, {
      signal,
      onFace: addFace,
      onProgress: (done, total) => ($("progress").value = total ? done / total : 1),
    });
    state.baseline = plan.accepted;
    state.summary = null;
    state.changed = new Set(plan.changed);
    const now = performance.now();
    state.lastEdit = { ms: now - start, planMs: planned - start, jobMs: now - planned, changed: plan.changed.length, kept: plan.kept.size };
    setStatus(`edit: ${plan.changed.length} faces re-meshed, ${plan.kept.size} kept, ${state.lastEdit.ms.toFixed(0)} ms`);
    refreshQuality();
    return false;
  });
  if (full) await meshAll(); // the topology changed: nothing to keep
}

function uniqueNodes() {
  const ids = new Set();
  for (const f of state.faces.values()) for (const id of f.nodeIds) ids.add(id);
  return ids.size;
}

function sortedFaces() {
  return [...state.faces.values()].sort((a, b) => a.faceId - b.faceId);
}

function refreshFaces() {
  const faces = state.faces.size ? sortedFaces() : (state.part?.faceIds ?? []).map((faceId) => ({ faceId }));
  showFaceTable($("faces").tBodies[0], faces, {
    hidden: meshView.hidden, changed: state.changed, errorFace: state.errorFace,
    onToggle: (id, hidden) => meshView.setHidden(id, hidden),
  });
}

function refreshQuality() {
  if (state.faces.size === 0) return;
  showSummary($("summary"), $("histogram"), {
    summary: state.summary, faces: sortedFaces(), nodes: uniqueNodes(), seconds: state.summary ? state.summary.wallSeconds : state.lastEdit.ms / 1000,
  });
  refreshFaces();
  if (meshView.colourBy === "quality") drawColourBar($("colour-bar"), scaleOf(sortedFaces()[0].quads));
}

function download(name, text, type = "text/plain") {
  const a = document.createElement("a");
  a.href = URL.createObjectURL(new Blob([text], { type }));
  a.download = name;
  document.body.appendChild(a);
  a.click();
  setTimeout(() => (URL.revokeObjectURL(a.href), a.remove()), 1000);
}

const baseName = () => (state.part?.name ?? "part").replace(/\.[^.]*$/, "");

// ---- wiring ---------------------------------------------------------------
$("file").addEventListener("change", (ev) => ev.target.files[0] && loadFile(ev.target.files[0]));
const wrap = $("view-wrap");
wrap.addEventListener("dragover", (ev) => (ev.preventDefault(), wrap.classList.add("dragging")));
wrap.addEventListener("dragleave", () => wrap.classList.remove("dragging"));
wrap.addEventListener("drop", (ev) => {
  ev.preventDefault();
  wrap.classList.remove("dragging");
  if (ev.dataTransfer.files[0]) loadFile(ev.dataTransfer.files[0]);
});

let down = null;
viewer.renderer.domElement.addEventListener("pointerdown", (ev) => (down = [ev.clientX, ev.clientY]));
viewer.renderer.domElement.addEventListener("pointerup", (ev) => {
  if (!down || ev.button !== 0 || Math.hypot(ev.clientX - down[0], ev.clientY - down[1]) > 4 || !state.part) return;
  const hit = viewer.pick(ev.clientX, ev.clientY);
  if (!hit) return;
  const t = hit.triangle, tri = state.part.triangles, p = state.part.coords;
  const corner = (k) => [0, 1, 2].map((d) => p[3 * tri[3 * t + k] + d]);
  const [a, b, c] = [corner(0), corner(1), corner(2)];
  const u = a.map((v, d) => b[d] - v), w = a.map((v, d) => c[d] - v);
  const normal = [u[1] * w[2] - u[2] * w[1], u[2] * w[0] - u[0] * w[2], u[0] * w[1] - u[1] * w[0]];
  controlList.place(viewer.snap(hit, ev.clientX, ev.clientY), normal, defaults());
});

for (const id of ["global-size", "element-type", "beta", "smoothing", "curvature-segments", "min-size"])
  $(id).addEventListener("change", () => {
    drawMarkers();
    preview();
  });
// Both change the part's faces (split at creases, narrow ones merged).
for (const id of ["feature-angle", "small-feature-tolerance"])
  $(id).addEventListener("change", () => state.part && readPart(false));
$("preview").addEventListener("click", preview);
$("mesh").addEventListener("click", meshAll);
$("cancel").addEventListener("click", () => state.run?.abort());
$("fit").addEventListener("click", () => viewer.fit());
$("show-preview").addEventListener("change", (ev) => (ev.target.checked ? showPreview(viewer, state.preview) : viewer.clear("preview")));
$("wireframe").addEventListener("change", (ev) => meshView.setOptions({ wire: ev.target.checked }));
$("chambers").addEventListener("change", (ev) => meshView.setOptions({ rims: ev.target.checked }));
$("colour-by").addEventListener("change", (ev) => {
  meshView.setColourBy(ev.target.value);
  $("colour-bar").hidden = ev.target.value !== "quality";
  if (ev.target.value === "quality" && state.faces.size) drawColourBar($("colour-bar"), scaleOf(sortedFaces()[0].quads));
});
let worstList = [], worstAt = 0;
$("worst").addEventListener("click", () => {
  if (worstAt === 0 || worstAt >= worstList.length) (worstList = meshView.worst(10)), (worstAt = 0);
  const item = worstList[worstAt++];
  if (!item) return;
  meshView.highlight(item);
  const metric = item.corners.length === 4 ? "scaled Jacobian" : "min angle";
  $("worst-info").textContent = `#${worstAt} of ${worstList.length}: face ${item.faceId}, element ${item.element}, ${metric} ${item.value.toFixed(2)}`;
});
$("dl-msh").addEventListener("click", () => download(`${baseName()}_mesh.msh`, writeMsh41(sortedFaces())));
$("dl-vtk").addEventListener("click", () => download(`${baseName()}_mesh.vtk`, writeVtk(sortedFaces())));
$("dl-vtu").addEventListener("click", () => download(`${baseName()}_mesh.vtu`, writeVtu(sortedFaces())));
$("dl-inp").addEventListener("click", () => download(`${baseName()}_mesh.inp`, writeInp(sortedFaces())));
$("dl-bdf").addEventListener("click", () => {
  try {
    download(`${baseName()}_mesh.bdf`, writeBdf(sortedFaces()));
  } catch (err) {
    $("error").textContent = err.message; // over Nastran's 8-digit ids
  }
});
$("dl-report").addEventListener("click", () =>
  download(`${baseName()}.report.json`, reportJson(state.part.name, state.baseline, sortedFaces(), state.summary), "application/json"));
$("dl-request").addEventListener("click", () =>
  download(`${baseName()}.request.json`, requestJson(buildRequest(state.part, settings(), controlList.controls)), "application/json"));

enable();
