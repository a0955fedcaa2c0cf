// The streamed mesh in the view: one object per face (added as the face
// arrives), coloured by face or by element quality, with its wireframe and
// the outline of its chamber elements, each face hideable; the worst
// elements located on request.
import * as THREE from "three";
import { faceColour } from "./viewer.js";
import { colourAt, elementQuality, scaleOf } from "./quality.js";

// Element corners as triangles (a quad as two, split 0-2).
function triangulate(face) {
  const e = face.elements;
  if (!face.quads) return e;
  const out = new Uint32Array((e.length / 4) * 6);
  for (let q = 0, j = 0; q < e.length; q += 4) {
    out[j++] = e[q], out[j++] = e[q + 1], out[j++] = e[q + 2];
    out[j++] = e[q], out[j++] = e[q + 2], out[j++] = e[q + 3];
  }
  return out;
}

// Sides of elements, each once ("all"), or the sides that one chamber
// element has and no other chamber element ("chamber": the chambers' rims),
// as segment coordinates. Side keys a·2^32 + b (a < b) sorted, runs counted.
function sides(face, chamberOnly) {
  const k = face.quads ? 4 : 3, e = face.elements, n = e.length / k;
  const keys = new Float64Array(e.length);
  let m = 0;
  for (let i = 0; i < n; ++i) {
    if (chamberOnly && face.zones[i] !== 1) continue;
    for (let j = 0; j < k; ++j) {
      const a = e[k * i + j], b = e[k * i + ((j + 1) % k)];
      keys[m++] = a < b ? a * 4294967296 + b : b * 4294967296 + a;
    }
  }
  const sorted = keys.subarray(0, m).sort();
  const out = new Float32Array(6 * m);
  let segments = 0;
  for (let i = 0; i < m; ) {
    let j = i + 1;
    while (j < m && sorted[j] === sorted[i]) ++j;
    if (!chamberOnly || j - i === 1) {
      const a = Math.floor(sorted[i] / 4294967296), b = sorted[i] - a * 4294967296;
      out.set(face.coords.subarray(3 * a, 3 * a + 3), 6 * segments);
      out.set(face.coords.subarray(3 * b, 3 * b + 3), 6 * segments + 3);
      ++segments;
    }
    i = j;
  }
  return out.subarray(0, 6 * segments);
}

export class MeshView {
  constructor(viewer) {
    this.viewer = viewer;
    this.objects = new Map(); // face id → { group, surface, wire, rim, quality }
    this.colourBy = "face";
    this.showWire = true;
    this.showRims = true;
    this.hidden = new Set();
    // Large meshes drop their wireframe while the view moves: the lines cost
    // more than the surface on software WebGL.
    this.moving = false;
    viewer.controls.addEventListener("start", () => this.setMoving(true));
    viewer.controls.addEventListener("end", () => this.setMoving(false));
  }

  setMoving(moving) {
    if (this.elementCount() < 100000 && !this.moving) return;
    this.moving = moving;
    for (const entry of this.objects.values()) this.applyVisibility(entry);
    this.viewer.requestRender();
  }

  clear() {
    this.viewer.clear("mesh");
    this.viewer.clear("highlight");
    this.objects.clear();
  }

  setFace(face) {
    this.removeFace(face.faceId);
    const index = triangulate(face);
    const positions = new Float32Array(index.length * 3);
    for (let i = 0; i < index.length; ++i)
      for (let k = 0; k < 3; ++k) positions[3 * i + k] = face.coords[3 * index[i] + k];
    const geometry = new THREE.BufferGeometry();
    geometry.setAttribute("position", new THREE.BufferAttribute(positions, 3));
    geometry.setAttribute("color", new THREE.BufferAttribute(new Float32Array(positions.length), 3));
    geometry.computeVertexNormals();
    const surface = new THREE.Mesh(geometry, new THREE.MeshLambertMaterial({
      vertexColors: true, side: THREE.DoubleSide, polygonOffset: true, polygonOffsetFactor: 1, polygonOffsetUnits: 1,
    }));
    const lines = (data, colour) => {
      const g = new THREE.BufferGeometry();
      g.setAttribute("position", new THREE.BufferAttribute(data, 3));
      return new THREE.LineSegments(g, new THREE.LineBasicMaterial({ color: colour }));
    };
    const wire = lines(sides(face, false), 0x1f2937);
    const rim = lines(sides(face, true), 0xdc2626);
    rim.material.depthTest = false;
    rim.renderOrder = 2;
    const group = new THREE.Group();
    group.add(surface, wire, rim);
    group.userData.faceId = face.faceId;
    const entry = { group, surface, wire, rim, face, quality: elementQuality(face) };
    this.objects.set(face.faceId, entry);
    this.viewer.groups.mesh.add(group);
    this.paint(entry);
    this.applyVisibility(entry);
    this.viewer.requestRender();
  }

  removeFace(faceId) {
    const entry = this.objects.get(faceId);
    if (!entry) return;
    this.viewer.groups.mesh.remove(entry.group);
    entry.group.traverse((o) => {
      o.geometry?.dispose();
      o.material?.dispose();
    });
    this.objects.delete(faceId);
  }

  paint(entry) {
    const colours = entry.surface.geometry.attributes.color;
    const per = entry.face.quads ? 6 : 3;
    const scale = scaleOf(entry.face.quads);
    const c = new THREE.Color(), rgb = [0, 0, 0];
    if (this.colourBy === "face") faceColour(entry.face.faceId, c);
    for (let el = 0; el < entry.quality.length; ++el) {
      if (this.colourBy === "quality") {
        colourAt((entry.quality[el] - scale.lo) / (scale.hi - scale.lo), rgb);
        c.setRGB(rgb[0], rgb[1], rgb[2]);
      }
      for (let v = 0; v < per; ++v) colours.setXYZ(el * per + v, c.r, c.g, c.b);
    }
    colours.needsUpdate = true;
  }

  setColourBy(mode) {
    this.colourBy = mode;
    for (const entry of this.objects.values()) this.paint(entry);
    this.viewer.requestRender();
  }

  applyVisibility(entry) {
    entry.group.visible = !this.hidden.has(entry.face.faceId);
    entry.wire.visible = this.showWire && !this.moving;
    entry.rim.visible = this.showRims;
  }

  setOptions({ wire = this.showWire, rims = this.showRims } = {}) {
    this.showWire = wire;
    this.showRims = rims;
    for (const entry of this.objects.values()) this.applyVisibility(entry);
    this.viewer.requestRender();
  }

  setHidden(faceId, hidden) {
    if (hidden) this.hidden.add(faceId);
    else this.hidden.delete(faceId);
    const entry = this.objects.get(faceId);
    if (entry) this.applyVisibility(entry);
    this.viewer.requestRender();
  }

  // The n worst elements over the shown faces, worst first:
  // { faceId, element, value, centre, size }.
  worst(n = 10) {
    const all = [];
    for (const entry of this.objects.values()) {
      if (this.hidden.has(entry.face.faceId)) continue;
      entry.quality.forEach((value, element) => all.push({ entry, element, value }));
    }
    all.sort((a, b) => a.value - b.value);
    return all.slice(0, n).map(({ entry, element, value }) => {
      const k = entry.face.quads ? 4 : 3, f = entry.face;
      const corners = [...f.elements.subarray(k * element, k * element + k)].map((i) => [...f.coords.subarray(3 * i, 3 * i + 3)]);
      const centre = [0, 1, 2].map((d) => corners.reduce((s, p) => s + p[d], 0) / k);
      const size = Math.max(...corners.map((p) => Math.hypot(p[0] - centre[0], p[1] - centre[1], p[2] - centre[2])));
      return { faceId: f.faceId, element, value, centre, corners, size };
    });
  }

  // Rings one element in the highlight colour and centres the view on it.
  highlight(item) {
    this.viewer.clear("highlight");
    if (!item) return;
    const pts = [...item.corners, item.corners[0]].flat();
    const g = new THREE.BufferGeometry();
    g.setAttribute("position", new THREE.BufferAttribute(Float32Array.from(pts), 3));
    const line = new THREE.Line(g, new THREE.LineBasicMaterial({ color: 0xff00ff, depthTest: false }));
    line.renderOrder = 3;
    const marker = new THREE.Mesh(new THREE.SphereGeometry(item.size * 1.6, 16, 12),
      new THREE.MeshBasicMaterial({ color: 0xff00ff, wireframe: true, depthTest: false }));
    marker.position.set(...item.centre);
    this.viewer.groups.highlight.add(line, marker);
    this.viewer.focus(item.centre, Math.max(item.size * 40, 1e-6));
  }

  elementCount() {
    let n = 0;
    for (const entry of this.objects.values()) n += entry.quality.length;
    return n;
  }
}
