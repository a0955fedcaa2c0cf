// Per-element quality, computed on the page from the streamed nodes (the
// stream carries per-face statistics, not per-element values): the smallest
// angle of a triangle (degrees; 60 is equilateral) and the scaled Jacobian
// of a quad (1 is a square, <= 0 inverted), with the colour scale of both.

const sub = (c, a, b) => [c[3 * a] - c[3 * b], c[3 * a + 1] - c[3 * b + 1], c[3 * a + 2] - c[3 * b + 2]];
const dot = (u, v) => u[0] * v[0] + u[1] * v[1] + u[2] * v[2];
const cross = (u, v) => [u[1] * v[2] - u[2] * v[1], u[2] * v[0] - u[0] * v[2], u[0] * v[1] - u[1] * v[0]];
const norm = (u) => Math.sqrt(dot(u, u));

function angle(u, v) {
  const c = dot(u, v) / (norm(u) * norm(v));
  return (Math.acos(Math.min(1, Math.max(-1, c))) * 180) / Math.PI;
}

export function triangleMinAngle(coords, a, b, c) {
  const A = angle(sub(coords, b, a), sub(coords, c, a));
  const B = angle(sub(coords, a, b), sub(coords, c, b));
  return Math.min(A, B, 180 - A - B);
}

// Smallest corner Jacobian over the quad's normal (the cross of its diagonals).
export function quadScaledJacobian(coords, q) {
  const n = cross(sub(coords, q[2], q[0]), sub(coords, q[3], q[1]));
  const nn = norm(n) || 1;
  let sj = Infinity;
  for (let i = 0; i < 4; ++i) {
    const e1 = sub(coords, q[(i + 1) % 4], q[i]), e2 = sub(coords, q[(i + 3) % 4], q[i]);
    sj = Math.min(sj, dot(cross(e1, e2), n) / (nn * norm(e1) * norm(e2)));
  }
  return sj;
}

// Quality of each element of a face, and the scale it is read on.
export function elementQuality(face) {
  const k = face.quads ? 4 : 3;
  const count = face.elements.length / k;
  const out = new Float32Array(count);
  const e = face.elements;
  for (let i = 0; i < count; ++i)
    out[i] = face.quads
      ? quadScaledJacobian(face.coords, [e[4 * i], e[4 * i + 1], e[4 * i + 2], e[4 * i + 3]])
      : triangleMinAngle(face.coords, e[3 * i], e[3 * i + 1], e[3 * i + 2]);
  return out;
}

export const scaleOf = (quads) => (quads ? { lo: 0, hi: 1, label: "scaled Jacobian" } : { lo: 0, hi: 60, label: "min angle (°)" });

// Bad (red) → fair (yellow) → good (green) → ideal (blue).
const STOPS = [[0.0, [0.78, 0.1, 0.1]], [0.45, [0.95, 0.75, 0.15]], [0.75, [0.25, 0.7, 0.3]], [1.0, [0.2, 0.4, 0.85]]];
export function colourAt(t, out = [0, 0, 0]) {
  t = Math.min(1, Math.max(0, t));
  for (let s = 1; s < STOPS.length; ++s) {
    if (t <= STOPS[s][0]) {
      const [t0, c0] = STOPS[s - 1], [t1, c1] = STOPS[s];
      const u = (t - t0) / (t1 - t0);
      for (let k = 0; k < 3; ++k) out[k] = c0[k] + u * (c1[k] - c0[k]);
      return out;
    }
  }
  return out;
}

export function drawColourBar(canvas, scale) {
  const g = canvas.getContext("2d");
  g.clearRect(0, 0, canvas.width, canvas.height);
  const top = 22, bottom = canvas.height - 10, x = 8, w = 16;
  for (let y = top; y <= bottom; ++y) {
    const [r, gg, b] = colourAt(1 - (y - top) / (bottom - top));
    g.fillStyle = `rgb(${255 * r},${255 * gg},${255 * b})`;
    g.fillRect(x, y, w, 1);
  }
  g.fillStyle = "#111";
  g.font = "10px sans-serif";
  g.fillText(scale.label, 2, 12);
  for (let i = 0; i <= 4; ++i) {
    const v = scale.lo + ((scale.hi - scale.lo) * i) / 4;
    g.fillText(String(Math.round(v * 100) / 100), x + w + 4, bottom - ((bottom - top) * i) / 4 + 3);
  }
}

// A histogram message (equal bins over [lo, hi]) as bars.
export function drawHistogram(canvas, hist, label) {
  const g = canvas.getContext("2d");
  g.clearRect(0, 0, canvas.width, canvas.height);
  if (!hist || hist.counts.length === 0) return;
  const counts = hist.counts.map(Number);
  const max = Math.max(...counts, 1);
  const left = 4, bottom = canvas.height - 16, w = (canvas.width - 2 * left) / counts.length;
  counts.forEach((c, i) => {
    const h = ((bottom - 14) * c) / max;
    const [r, gg, b] = colourAt(i / (counts.length - 1 || 1));
    g.fillStyle = `rgb(${255 * r},${255 * gg},${255 * b})`;
    g.fillRect(left + i * w, bottom - h, Math.max(w - 1, 1), h);
  });
  g.fillStyle = "#111";
  g.font = "10px sans-serif";
  g.fillText(`${label}: ${hist.lo} … ${hist.hi}`, left, 10);
  g.fillText(String(hist.lo), left, canvas.height - 4);
  g.fillText(String(hist.hi), canvas.width - 24, canvas.height - 4);
}
