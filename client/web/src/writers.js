// The streamed mesh as files, laid out as the CLI's writers lay them out
// (core/io/write_msh.cpp, write_vtk.cpp): one surface entity per face, nodes
// shared between faces written once, chamber elements in the element-data
// view "bicameral:zone". Node numbers are dense, 1..N in the order the faces
// (by id) first use them; element numbers 1..E in face order. Coordinates
// are written in the shortest form that reads back to the same double.

// faces: sorted by face id. → { ids: global id per dense node, coords, local: per face local → dense }.
export function globalNodes(faces) {
  const dense = new Map();
  const coords = [];
  const local = faces.map((f) => {
    const out = new Uint32Array(f.nodeIds.length);
    for (let i = 0; i < f.nodeIds.length; ++i) {
      let d = dense.get(f.nodeIds[i]);
      if (d === undefined) {
        d = dense.size;
        dense.set(f.nodeIds[i], d);
        coords.push(f.coords[3 * i], f.coords[3 * i + 1], f.coords[3 * i + 2]);
      }
      out[i] = d;
    }
    return out;
  });
  return { count: dense.size, coords, local };
}

const num = (x) => String(x);
const byId = (faces) => [...faces].sort((a, b) => a.faceId - b.faceId);

export function writeMsh41(facesIn) {
  const faces = byId(facesIn);
  const g = globalNodes(faces);
  const owner = new Int32Array(g.count).fill(-1);
  faces.forEach((f, k) => g.local[k].forEach((d) => owner[d] === -1 && (owner[d] = k)));
  const out = ["$MeshFormat\n4.1 0 8\n$EndMeshFormat\n", `$Entities\n0 0 ${faces.length} 0\n`];
  for (const f of faces) {
    const lo = [Infinity, Infinity, Infinity], hi = [-Infinity, -Infinity, -Infinity];
    for (let i = 0; i < f.coords.length; ++i) {
      lo[i % 3] = Math.min(lo[i % 3], f.coords[i]);
      hi[i % 3] = Math.max(hi[i % 3], f.coords[i]);
    }
    if (f.coords.length === 0) lo.fill(0), hi.fill(0);
    out.push(`${f.faceId} ${[...lo, ...hi].map(num).join(" ")} 0 0\n`);
  }
  out.push("$EndEntities\n");
  const owned = faces.map(() => []);
  for (let d = 0; d < g.count; ++d) owned[owner[d]].push(d);
  out.push(`$Nodes\n${faces.length} ${g.count} ${g.count ? 1 : 0} ${g.count}\n`);
  faces.forEach((f, k) => {
    out.push(`2 ${f.faceId} 0 ${owned[k].length}\n`);
    for (const d of owned[k]) out.push(`${d + 1}\n`);
    for (const d of owned[k]) out.push(`${num(g.coords[3 * d])} ${num(g.coords[3 * d + 1])} ${num(g.coords[3 * d + 2])}\n`);
  });
  out.push("$EndNodes\n");
  const total = faces.reduce((s, f) => s + f.elements.length / (f.quads ? 4 : 3), 0);
  out.push(`$Elements\n${faces.length} ${total} ${total ? 1 : 0} ${total}\n`);
  let tag = 0;
  faces.forEach((f, k) => {
    const n = f.quads ? 4 : 3;
    out.push(`2 ${f.faceId} ${f.quads ? 3 : 2} ${f.elements.length / n}\n`);
    for (let e = 0; e < f.elements.length; e += n) {
      let line = `${++tag}`;
      for (let j = 0; j < n; ++j) line += ` ${g.local[k][f.elements[e + j]] + 1}`;
      out.push(line + "\n");
    }
  });
  out.push("$EndElements\n");
  if (faces.some((f) => f.zones.includes(1))) {
    out.push(`$ElementData\n1\n"bicameral:zone"\n1\n0\n3\n0\n1\n${total}\n`);
    tag = 0;
    for (const f of faces) for (const z of f.zones) out.push(`${++tag} ${z === 1 ? 1 : 0}\n`);
    out.push("$EndElementData\n");
  }
  return out.join("");
}

export function writeVtk(facesIn) {
  const faces = byId(facesIn);
  const g = globalNodes(faces);
  const out = ["# vtk DataFile Version 3.0\nbicameral surface mesh\nASCII\nDATASET POLYDATA\n", `POINTS ${g.count} double\n`];
  for (let d = 0; d < g.count; ++d) out.push(`${num(g.coords[3 * d])} ${num(g.coords[3 * d + 1])} ${num(g.coords[3 * d + 2])}\n`);
  let cells = 0, ints = 0;
  for (const f of faces) {
    const n = f.elements.length / (f.quads ? 4 : 3);
    cells += n;
    ints += n * ((f.quads ? 4 : 3) + 1);
  }
  out.push(`POLYGONS ${cells} ${ints}\n`);
  faces.forEach((f, k) => {
    const n = f.quads ? 4 : 3;
    for (let e = 0; e < f.elements.length; e += n) {
      let line = `${n}`;
      for (let j = 0; j < n; ++j) line += ` ${g.local[k][f.elements[e + j]]}`;
      out.push(line + "\n");
    }
  });
  out.push(`CELL_DATA ${cells}\nSCALARS face_id int 1\nLOOKUP_TABLE default\n`);
  for (const f of faces) out.push(`${f.faceId}\n`.repeat(f.zones.length || f.elements.length / (f.quads ? 4 : 3)));
  out.push("SCALARS zone int 1\nLOOKUP_TABLE default\n");
  for (const f of faces) for (const z of f.zones) out.push(`${z === 1 ? 1 : 0}\n`);
  return out.join("");
}
