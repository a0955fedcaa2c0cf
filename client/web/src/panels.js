// The quality panel: the summary (the server's for a whole mesh; merged
// from the faces' own statistics after an edit re-meshed some of them), the
// histogram, and the per-face table (hide a face, see which were re-meshed
// and which an error names).
import { drawHistogram } from "./quality.js";

const f2 = (x) => (Number.isFinite(x) ? x.toFixed(2) : "–");

// Counts and extremes merge exactly; means are element-weighted; p1 and the
// conformity shares are element-weighted means of the faces' (marked ≈).
export function mergeQualities(faces) {
  const q = { elements: 0, triangles: 0, quads: 0, inverted: 0, degenerate: 0, chamber: 0, minAngle: Infinity,
    maxAngle: -Infinity, meanMinAngle: 0, p1: 0, minSj: Infinity, meanSj: 0, confChamber: 0, confFar: 0, hist: null };
  let wc = 0;
  for (const f of faces) {
    const s = f.quality;
    const n = Number(s.elements);
    q.elements += n, q.triangles += Number(s.triangles), q.quads += Number(s.quads);
    q.inverted += Number(s.inverted), q.degenerate += Number(s.degenerate), q.chamber += Number(s.chamberElements);
    q.minAngle = Math.min(q.minAngle, s.minAngle), q.maxAngle = Math.max(q.maxAngle, s.maxAngle);
    q.meanMinAngle += n * s.meanMinAngle, q.p1 += n * s.minAngleP1, q.meanSj += n * s.meanScaledJacobian;
    if (s.quads > 0n) q.minSj = Math.min(q.minSj, s.minScaledJacobian);
    q.confFar += n * s.conformityFarField;
    const c = Number(s.chamberElements);
    q.confChamber += c * s.conformityChamber, wc += c;
    const h = f.quads ? s.scaledJacobianHistogram : s.minAngleHistogram;
    if (h && h.counts.length) {
      if (!q.hist) q.hist = { lo: h.lo, hi: h.hi, counts: h.counts.map(Number) };
      else if (h.counts.length === q.hist.counts.length) h.counts.forEach((v, i) => (q.hist.counts[i] += Number(v)));
    }
  }
  const n = q.elements || 1;
  q.meanMinAngle /= n, q.p1 /= n, q.meanSj /= n, q.confFar /= n, q.confChamber /= wc || 1;
  return q;
}

function fromSummary(summary) {
  const s = summary.quality;
  const quads = s.quads > 0n && s.triangles === 0n;
  return { elements: Number(s.elements), triangles: Number(s.triangles), quads: Number(s.quads),
    inverted: Number(s.inverted), degenerate: Number(s.degenerate), chamber: Number(s.chamberElements),
    minAngle: s.minAngle, maxAngle: s.maxAngle, meanMinAngle: s.meanMinAngle, p1: s.minAngleP1,
    minSj: s.quads > 0n ? s.minScaledJacobian : Infinity, meanSj: s.meanScaledJacobian, confChamber: s.conformityChamber,
    confFar: s.conformityFarField, hist: quads ? s.scaledJacobianHistogram : s.minAngleHistogram };
}

// summary: the server's Summary of the whole mesh, or null (merge `faces`).
export function showSummary(root, canvas, { summary, faces, nodes, seconds }) {
  const q = summary ? fromSummary(summary) : mergeQualities(faces);
  const approx = summary ? "" : " ≈";
  const rows = [
    ["elements", q.elements], ["nodes", nodes], ["min angle", f2(q.minAngle)], ["min angle p1" + approx, f2(q.p1)],
    ["mean min angle", f2(q.meanMinAngle)], ["max angle", f2(q.maxAngle)],
    ...(q.quads ? [["min scaled Jacobian", f2(q.minSj)], ["mean scaled Jacobian", f2(q.meanSj)]] : []),
    ["inverted", q.inverted], ["degenerate", q.degenerate], ["chamber elements", q.chamber],
    ["conformity chamber" + approx, f2(q.confChamber)], ["conformity far field" + approx, f2(q.confFar)],
    ["seconds", f2(seconds)],
  ];
  root.classList.remove("muted");
  root.innerHTML = `<table>${rows.map(([k, v]) => `<tr><td>${k}</td><td data-key="${k.replace(/ ≈$/, "")}">${v}</td></tr>`).join("")}</table>`;
  root.dataset.source = summary ? "server" : "merged";
  drawHistogram(canvas, q.hist, q.quads ? "scaled Jacobian" : "min angle");
}

// faces: sorted by id; changed: ids re-meshed by the last edit; errorFace: id or -1.
export function showFaceTable(tbody, faces, { hidden, changed = new Set(), errorFace = -1, onToggle }) {
  tbody.replaceChildren(...faces.map((f) => {
    const tr = document.createElement("tr");
    tr.dataset.face = String(f.faceId);
    if (changed.has(f.faceId)) tr.className = "face-changed";
    if (f.faceId === errorFace) tr.className = "face-error";
    const q = f.quality ?? {};
    tr.innerHTML = `<td>${f.faceId}</td><td><input type="checkbox" ${hidden.has(f.faceId) ? "" : "checked"}></td>
      <td>${q.elements ?? "–"}</td><td>${f2(q.minAngle)}</td><td>${q.chamberElements ?? "–"}</td>
      <td>${f.meshSeconds !== undefined ? (f.meshSeconds * 1000).toFixed(0) : "–"}</td>`;
    tr.querySelector("input").addEventListener("change", (ev) => onToggle(f.faceId, !ev.target.checked));
    return tr;
  }));
}
