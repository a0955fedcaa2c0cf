// The part as the server read it (Accepted.surface, each triangle tagged
// with its topology face) and what placing a control needs from it: the
// faces, the CAD edges (triangle sides between two faces or on the open
// boundary) and the CAD vertices (the ends of the discretized edges).

export function partFromAccepted(accepted) {
  const s = accepted.surface;
  const positions = Float32Array.from(s.coordinates);
  const triangles = Uint32Array.from(s.triangles);
  const faceOfTriangle = Int32Array.from(s.faceIds);
  const faceIds = [...new Set(faceOfTriangle)].sort((a, b) => a - b);
  const box = bounds(s.coordinates);
  return {
    coords: Float64Array.from(s.coordinates),
    positions, triangles, faceOfTriangle, faceIds, box,
    diagonal: Math.hypot(box.max[0] - box.min[0], box.max[1] - box.min[1], box.max[2] - box.min[2]),
    edgeSegments: cadEdgeSegments(triangles, faceOfTriangle, s.coordinates),
    vertices: cadVertices(accepted),
    counts: { faces: accepted.faceCount, edges: accepted.edgeCount, vertices: accepted.vertexCount },
  };
}

export function bounds(coords) {
  const min = [Infinity, Infinity, Infinity], max = [-Infinity, -Infinity, -Infinity];
  for (let i = 0; i < coords.length; i += 3)
    for (let k = 0; k < 3; ++k) {
      min[k] = Math.min(min[k], coords[i + k]);
      max[k] = Math.max(max[k], coords[i + k]);
    }
  return { min, max };
}

// Triangle sides that separate two faces or border one triangle only, as
// flat [x0 y0 z0 x1 y1 z1 ...] pairs.
function cadEdgeSegments(triangles, faceOf, coords) {
  const sides = new Map(); // "a,b" (a < b) → face of the first triangle, or -1 once it is a CAD edge
  const out = [];
  for (let t = 0; t < triangles.length / 3; ++t)
    for (let k = 0; k < 3; ++k) {
      const a = triangles[3 * t + k], b = triangles[3 * t + ((k + 1) % 3)];
      const key = a < b ? `${a},${b}` : `${b},${a}`;
      const seen = sides.get(key);
      if (seen === undefined) sides.set(key, { face: faceOf[t], count: 1, a, b });
      else {
        seen.count += 1;
        if (seen.face !== faceOf[t]) seen.face = -1;
      }
    }
  for (const s of sides.values())
    if (s.count === 1 || s.face === -1)
      out.push(coords[3 * s.a], coords[3 * s.a + 1], coords[3 * s.a + 2], coords[3 * s.b], coords[3 * s.b + 1], coords[3 * s.b + 2]);
  return Float64Array.from(out);
}

// The CAD vertices: first and last node of every discretized edge, once.
function cadVertices(accepted) {
  const seen = new Map();
  for (const e of accepted.edges) {
    const n = e.nodeIds.length;
    if (n === 0) continue;
    for (const i of [0, n - 1]) {
      const id = Number(e.nodeIds[i]);
      if (!seen.has(id)) seen.set(id, [e.coordinates[3 * i], e.coordinates[3 * i + 1], e.coordinates[3 * i + 2]]);
    }
  }
  return [...seen.values()];
}

// A size of the 1-2-5 series near x.
export function niceSize(x) {
  const p = 10 ** Math.floor(Math.log10(x));
  const m = x / p;
  return (m < 1.5 ? 1 : m < 3.5 ? 2 : m < 7.5 ? 5 : 10) * p;
}

// "part.STL" → "stl"; undefined when the page does not know it.
export function formatOf(name) {
  const ext = name.split(".").pop().toLowerCase();
  return ["stl", "obj", "off", "ply", "msh"].includes(ext) ? ext : undefined;
}
