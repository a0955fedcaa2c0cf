// The streamed mesh as files, laid out as the CLI's writers lay them out
// (core/io/write_msh.cpp, write_vtk.cpp, write_vtu.cpp, write_inp.cpp,
// write_bdf.cpp): one surface entity per face, nodes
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

// The faces as one list of cells on the dense nodes, in face order, with
// each face's block (the CLI's GlobalNodes and face blocks).
function cellTable(facesIn) {
  const faces = byId(facesIn);
  const g = globalNodes(faces);
  const blocks = [], cells = [], zones = [], faceIds = [];
  faces.forEach((f, k) => {
    const n = f.quads ? 4 : 3;
    blocks.push({ faceId: f.faceId, corners: n, first: cells.length, count: f.elements.length / n });
    for (let e = 0; e < f.elements.length; e += n) {
      const row = [];
      for (let j = 0; j < n; ++j) row.push(g.local[k][f.elements[e + j]]);
      cells.push(row);
      zones.push(f.zones[e / n] === 1 ? 1 : 0);
      faceIds.push(f.faceId);
    }
  });
  const xyz = (d, sep = " ") => `${num(g.coords[3 * d])}${sep}${num(g.coords[3 * d + 1])}${sep}${num(g.coords[3 * d + 2])}`;
  return { g, blocks, cells, zones, faceIds, xyz };
}

const vtkType = (n) => (n === 4 ? 9 : 5);

// Legacy VTK, UNSTRUCTURED_GRID (core/io/write_vtk.cpp).
export function writeVtk(facesIn) {
  const t = cellTable(facesIn);
  const e = t.cells.length;
  const out = ["# vtk DataFile Version 3.0\nbicameral surface mesh\nASCII\nDATASET UNSTRUCTURED_GRID\n",
    `POINTS ${t.g.count} double\n`];
  for (let d = 0; d < t.g.count; ++d) out.push(t.xyz(d) + "\n");
  out.push(`CELLS ${e} ${t.cells.reduce((s, c) => s + c.length + 1, 0)}\n`);
  for (const c of t.cells) out.push(`${c.length} ${c.join(" ")}\n`);
  out.push(`CELL_TYPES ${e}\n`);
  for (const c of t.cells) out.push(`${vtkType(c.length)}\n`);
  out.push(`CELL_DATA ${e}\nSCALARS face_id int 1\nLOOKUP_TABLE default\n`);
  for (const id of t.faceIds) out.push(`${id}\n`);
  out.push("SCALARS zone int 1\nLOOKUP_TABLE default\n");
  for (const z of t.zones) out.push(`${z}\n`);
  return out.join("");
}

// The smallest corner angle of a cell in degrees (core/io/write_vtu.cpp).
function minAngle(coords, cell) {
  let smallest = 180;
  const k = cell.length;
  for (let j = 0; j < k; ++j) {
    const p = 3 * cell[(j + k - 1) % k], q = 3 * cell[j], r = 3 * cell[(j + 1) % k];
    const ax = coords[p] - coords[q], ay = coords[p + 1] - coords[q + 1], az = coords[p + 2] - coords[q + 2];
    const bx = coords[r] - coords[q], by = coords[r + 1] - coords[q + 1], bz = coords[r + 2] - coords[q + 2];
    const cx = ay * bz - az * by, cy = az * bx - ax * bz, cz = ax * by - ay * bx;
    smallest = Math.min(smallest, Math.atan2(Math.sqrt(cx * cx + cy * cy + cz * cz), ax * bx + ay * by + az * bz) * (180 / Math.PI));
  }
  return smallest;
}

// VTK XML unstructured grid, ASCII, for ParaView (core/io/write_vtu.cpp).
export function writeVtu(facesIn) {
  const t = cellTable(facesIn);
  const array = (type, name, lines, components = 1) =>
    `        <DataArray type="${type}"${name ? ` Name="${name}"` : ""}${components > 1 ? ` NumberOfComponents="${components}"` : ""} format="ascii">\n` +
    lines.join("") + "        </DataArray>\n";
  const points = [];
  for (let d = 0; d < t.g.count; ++d) points.push(t.xyz(d) + "\n");
  const offsets = [];
  let end = 0;
  for (const c of t.cells) offsets.push(`${(end += c.length)}\n`);
  return ['<?xml version="1.0"?>\n<VTKFile type="UnstructuredGrid" version="0.1" byte_order="LittleEndian">\n',
    "  <UnstructuredGrid>\n", `    <Piece NumberOfPoints="${t.g.count}" NumberOfCells="${t.cells.length}">\n`,
    "      <Points>\n", array("Float64", "", points, 3), "      </Points>\n      <Cells>\n",
    array("Int64", "connectivity", t.cells.map((c) => c.join(" ") + "\n")),
    array("Int64", "offsets", offsets),
    array("UInt8", "types", t.cells.map((c) => `${vtkType(c.length)}\n`)),
    '      </Cells>\n      <CellData Scalars="face_id">\n',
    array("Int32", "face_id", t.faceIds.map((v) => `${v}\n`)),
    array("UInt8", "zone", t.zones.map((v) => `${v}\n`)),
    array("Float64", "min_angle", t.cells.map((c) => `${Number(minAngle(t.g.coords, c).toPrecision(9))}\n`)),
    "      </CellData>\n    </Piece>\n  </UnstructuredGrid>\n</VTKFile>\n"].join("");
}

// Abaqus set data lines: at most 16 numbers a line, each ending in a comma.
function idLines(ids) {
  const out = [];
  for (let i = 0; i < ids.length; i += 16) out.push(ids.slice(i, i + 16).join(", ") + ",\n");
  return out.join("");
}

// 1-based numbers of the nodes on edges only one of the cells uses, ascending.
function boundaryNodes(cells) {
  const uses = new Map();
  for (const c of cells)
    for (let j = 0; j < c.length; ++j) {
      const a = c[j], b = c[(j + 1) % c.length];
      const key = `${Math.min(a, b)},${Math.max(a, b)}`;
      uses.set(key, (uses.get(key) ?? 0) + 1);
    }
  const nodes = new Set();
  for (const [key, n] of uses) if (n === 1) for (const v of key.split(",")) nodes.add(Number(v) + 1);
  return [...nodes].sort((a, b) => a - b);
}

// Abaqus / CalculiX shells and sets, for a deck to *INCLUDE (core/io/write_inp.cpp).
export function writeInp(facesIn) {
  const t = cellTable(facesIn);
  const e = t.cells.length;
  const out = [`** bicameral surface mesh: ${t.g.count} nodes, ${e} shell elements, ${t.blocks.length} faces\n`,
    "** Sets: NALL, EALL, FACE<id> (elements), CHAMBER / RESIDUAL (zones), FACE<id>_BOUNDARY (nodes)\n",
    "*NODE, NSET=NALL\n"];
  for (let d = 0; d < t.g.count; ++d) out.push(`${d + 1}, ${t.xyz(d, ", ")}\n`);
  for (const b of t.blocks) {
    out.push(`*ELEMENT, TYPE=${b.corners === 4 ? "S4" : "S3"}, ELSET=FACE${b.faceId}\n`);
    for (let j = b.first; j < b.first + b.count; ++j) out.push(`${j + 1}, ${t.cells[j].map((v) => v + 1).join(", ")}\n`);
  }
  if (e) out.push(`*ELSET, ELSET=EALL, GENERATE\n1, ${e}, 1\n`);
  for (const [name, zone] of [["CHAMBER", 1], ["RESIDUAL", 0]]) {
    const ids = [];
    t.zones.forEach((z, j) => z === zone && ids.push(j + 1));
    if (ids.length) out.push(`*ELSET, ELSET=${name}\n` + idLines(ids));
  }
  for (const b of t.blocks) {
    const nodes = boundaryNodes(t.cells.slice(b.first, b.first + b.count));
    if (nodes.length) out.push(`*NSET, NSET=FACE${b.faceId}_BOUNDARY\n` + idLines(nodes));
  }
  return out.join("");
}

// C's %.<digits>G.
function formatG(v, digits) {
  if (v === 0) return Object.is(v, -0) ? "-0" : "0";
  const [mantissa, exponent] = v.toExponential(digits - 1).split("e");
  const x = Number(exponent);
  const trim = (s) => (s.includes(".") ? s.replace(/0+$/, "").replace(/\.$/, "") : s);
  if (x < -4 || x >= digits) return `${trim(mantissa)}E${x < 0 ? "-" : "+"}${String(Math.abs(x)).padStart(2, "0")}`;
  return trim(v.toFixed(digits - 1 - x));
}

// The most digits of %.17G within 16 characters, with a '.' (core/io/write_bdf.cpp).
export function nastranReal(v) {
  let s = "";
  for (let digits = 17; digits >= 1; --digits) {
    s = formatG(v, digits);
    if (!s.includes(".")) {
      const at = s.indexOf("E");
      s = at < 0 ? s + "." : s.slice(0, at) + "." + s.slice(at);
    }
    if (s.length <= 16) break;
  }
  return s;
}

// Nastran bulk data, free field (core/io/write_bdf.cpp); ids within 8 digits.
export function writeBdf(facesIn) {
  const t = cellTable(facesIn);
  const e = t.cells.length, limit = 99999999;
  if (t.g.count > limit || e > limit || t.blocks.some((b) => b.faceId > limit))
    throw new Error(`the mesh has ${t.g.count} nodes and ${e} elements; Nastran ids have at most 8 digits`);
  const out = [`$ bicameral surface mesh: ${t.g.count} nodes, ${e} shell elements, ${t.blocks.length} faces\n`,
    "$ PSHELL <face id> per face: material 1 and thickness 1. are placeholders (define MAT1 1)\n", "BEGIN BULK\n"];
  for (let d = 0; d < t.g.count; ++d)
    out.push(`GRID,${d + 1},,${[0, 1, 2].map((k) => nastranReal(t.g.coords[3 * d + k])).join(",")}\n`);
  for (const b of t.blocks)
    for (let j = b.first; j < b.first + b.count; ++j)
      out.push(`${b.corners === 4 ? "CQUAD4" : "CTRIA3"},${j + 1},${b.faceId},${t.cells[j].map((v) => v + 1).join(",")}\n`);
  for (const b of t.blocks) out.push(`PSHELL,${b.faceId},1,1.,1,,1\n`);
  out.push("ENDDATA\n");
  return out.join("");
}
