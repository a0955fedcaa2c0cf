// What the page draws over the part before meshing: a marker per control
// (its source and its zone: a sphere of radius R, or a square of half-side
// R on the face), and the boundary preview from a discretize_only call (the
// nodes of every edge, the virtual vertices where zones end on edges, and
// the nodes of edges a control's law reaches in that control's colour).
import * as THREE from "three";

const PALETTE = [0xe11d48, 0x2563eb, 0x16a34a, 0xd97706, 0x9333ea, 0x0891b2, 0xdb2777, 0x65a30d];
export const controlColour = (i) => PALETTE[i % PALETTE.length];
export const controlCss = (i) => `#${controlColour(i).toString(16).padStart(6, "0")}`;

function squareFrame(normal, direction) {
  const n = new THREE.Vector3(...normal).normalize();
  let u = new THREE.Vector3(...direction);
  if (u.lengthSq() === 0) u.set(1, 0, 0);
  u.addScaledVector(n, -u.dot(n));
  if (u.lengthSq() < 1e-12) u.set(0, 1, 0).addScaledVector(n, -n.y);
  u.normalize();
  const v = new THREE.Vector3().crossVectors(n, u);
  return new THREE.Matrix4().makeBasis(u, v, n);
}

export function showMarkers(viewer, controls, element, selected = -1, faint = false) {
  viewer.clear("markers");
  controls.forEach((c, i) => {
    const colour = controlColour(i);
    const group = new THREE.Group();
    group.position.set(...c.location);
    const dot = new THREE.Mesh(new THREE.SphereGeometry(Math.max(c.size, 1e-6) * 0.6, 16, 12),
      new THREE.MeshBasicMaterial({ color: colour }));
    group.add(dot);
    const square = c.shape === "square" || (c.shape === "default" && element === "quad");
    const r = Math.max(c.radius, 0);
    const opacity = faint ? 0 : i === selected ? 0.28 : 0.14;
    const wire = faint ? 0.12 : 0.35;
    if (r > 0 && square) {
      const frame = squareFrame(c.normal ?? [0, 0, 1], c.direction);
      const plane = new THREE.Mesh(new THREE.PlaneGeometry(2 * r, 2 * r),
        new THREE.MeshBasicMaterial({ color: colour, transparent: true, opacity, side: THREE.DoubleSide, depthWrite: false }));
      plane.applyMatrix4(frame);
      const outline = new THREE.LineSegments(new THREE.EdgesGeometry(new THREE.PlaneGeometry(2 * r, 2 * r)),
        new THREE.LineBasicMaterial({ color: colour }));
      outline.applyMatrix4(frame);
      group.add(plane, outline);
    } else if (r > 0) {
      if (opacity > 0)
        group.add(new THREE.Mesh(new THREE.SphereGeometry(r, 32, 20),
          new THREE.MeshBasicMaterial({ color: colour, transparent: true, opacity, depthWrite: false })));
      group.add(new THREE.LineSegments(new THREE.WireframeGeometry(new THREE.SphereGeometry(r, 16, 8)),
        new THREE.LineBasicMaterial({ color: colour, transparent: true, opacity: wire })));
    }
    group.userData.control = i;
    viewer.groups.markers.add(group);
  });
  viewer.requestRender();
}

function points(positions, colours, size) {
  const g = new THREE.BufferGeometry();
  g.setAttribute("position", new THREE.BufferAttribute(Float32Array.from(positions), 3));
  g.setAttribute("color", new THREE.BufferAttribute(Float32Array.from(colours), 3));
  return new THREE.Points(g, new THREE.PointsMaterial({ size, sizeAttenuation: false, vertexColors: true, depthTest: false }));
}

// The boundary of a discretize_only call (Accepted with its edges).
export function showPreview(viewer, accepted) {
  viewer.clear("preview");
  if (!accepted) return;
  const pos = [], col = [], vpos = [], vcol = [];
  const c = new THREE.Color();
  for (const e of accepted.edges) {
    const mine = e.controls.length > 0 ? controlColour(e.controls[0]) : 0x1f2937;
    c.set(mine);
    for (let i = 0; i < e.nodeIds.length; ++i) {
      pos.push(e.coordinates[3 * i], e.coordinates[3 * i + 1], e.coordinates[3 * i + 2]);
      col.push(c.r, c.g, c.b);
    }
    for (const i of e.virtualVertexNodes) {
      vpos.push(e.coordinates[3 * i], e.coordinates[3 * i + 1], e.coordinates[3 * i + 2]);
      vcol.push(1, 0.55, 0);
    }
  }
  viewer.groups.preview.add(points(pos, col, 4));
  if (vpos.length) viewer.groups.preview.add(points(vpos, vcol, 9));
  viewer.requestRender();
}
