// The 3D view: one three.js scene, rendered on demand (an orbit, a change of
// what is shown), with the part, the control markers, the boundary preview
// and the mesh as separate groups. Picking goes through three-mesh-bvh on the
// part's own triangles, whether or not they are shown.
import * as THREE from "three";
import { OrbitControls } from "three/addons/controls/OrbitControls.js";
import { computeBoundsTree } from "three-mesh-bvh";

THREE.BufferGeometry.prototype.computeBoundsTree = computeBoundsTree;

// Distinct colours for faces: golden-angle hues.
export function faceColour(faceId, out = new THREE.Color()) {
  return out.setHSL(((faceId * 0.618033988749895) % 1 + 1) % 1, 0.55, 0.62);
}

export class Viewer {
  constructor(container) {
    this.container = container;
    this.renderer = new THREE.WebGLRenderer({ antialias: false });
    this.renderer.setPixelRatio(Math.min(window.devicePixelRatio, 2));
    this.renderer.setClearColor(0xeef1f5);
    container.appendChild(this.renderer.domElement);
    this.scene = new THREE.Scene();
    this.camera = new THREE.PerspectiveCamera(35, 1, 0.01, 1000);
    this.controls = new OrbitControls(this.camera, this.renderer.domElement);
    this.controls.addEventListener("change", () => this.requestRender());
    this.scene.add(new THREE.HemisphereLight(0xffffff, 0x8090a0, 1.6));
    this.light = new THREE.DirectionalLight(0xffffff, 1.4);
    this.scene.add(this.light);
    this.groups = {};
    for (const name of ["part", "preview", "markers", "mesh", "highlight"]) {
      this.groups[name] = new THREE.Group();
      this.scene.add(this.groups[name]);
    }
    this.frames = 0;
    this.pending = false;
    new ResizeObserver(() => this.resize()).observe(container);
    this.resize();
  }

  resize() {
    const w = this.container.clientWidth || 1, h = this.container.clientHeight || 1;
    this.renderer.setSize(w, h, false);
    this.renderer.domElement.style.width = `${w}px`;
    this.renderer.domElement.style.height = `${h}px`;
    this.camera.aspect = w / h;
    this.camera.updateProjectionMatrix();
    this.requestRender();
  }

  requestRender() {
    if (this.pending) return;
    this.pending = true;
    requestAnimationFrame(() => {
      this.pending = false;
      this.render();
    });
  }

  render() {
    this.light.position.copy(this.camera.position);
    this.renderer.render(this.scene, this.camera);
    this.frames += 1;
  }

  clear(name) {
    const g = this.groups[name];
    for (const child of [...g.children]) {
      g.remove(child);
      child.traverse((o) => {
        o.geometry?.dispose();
        if (o.material) for (const m of [o.material].flat()) m.dispose();
      });
    }
    this.requestRender();
  }

  // The part's triangles coloured by face, its CAD edges and vertices.
  showPart(part) {
    this.clear("part");
    const geometry = new THREE.BufferGeometry();
    geometry.setAttribute("position", new THREE.BufferAttribute(part.positions, 3));
    geometry.setIndex(new THREE.BufferAttribute(part.triangles, 1));
    const colours = new Float32Array(part.positions.length);
    const c = new THREE.Color();
    for (let t = 0; t < part.triangles.length / 3; ++t) {
      faceColour(part.faceOfTriangle[t], c);
      for (let k = 0; k < 3; ++k) c.toArray(colours, 3 * part.triangles[3 * t + k]);
    }
    // Shared nodes between faces take the last face's colour; split them so
    // each face shows in one colour.
    const flat = geometry.toNonIndexed();
    const fc = new Float32Array(flat.attributes.position.count * 3);
    for (let t = 0; t < part.triangles.length / 3; ++t) {
      faceColour(part.faceOfTriangle[t], c);
      for (let k = 0; k < 3; ++k) c.toArray(fc, 9 * t + 3 * k);
    }
    flat.setAttribute("color", new THREE.BufferAttribute(fc, 3));
    flat.computeVertexNormals();
    this.partMesh = new THREE.Mesh(flat, new THREE.MeshLambertMaterial({
      vertexColors: true, side: THREE.DoubleSide, polygonOffset: true, polygonOffsetFactor: 1, polygonOffsetUnits: 1,
    }));
    this.groups.part.add(this.partMesh);
    geometry.computeBoundsTree();
    this.pickGeometry = geometry;
    const edges = new THREE.BufferGeometry();
    edges.setAttribute("position", new THREE.BufferAttribute(Float32Array.from(part.edgeSegments), 3));
    this.groups.part.add(new THREE.LineSegments(edges, new THREE.LineBasicMaterial({ color: 0x111827 })));
    this.part = part;
    this.fit();
  }

  setPartVisible(visible) {
    if (this.partMesh) this.partMesh.visible = visible;
    this.requestRender();
  }

  // The nearest hit of the pointer on the part: { point, triangle, face }.
  pick(clientX, clientY) {
    if (!this.pickGeometry) return null;
    const rect = this.renderer.domElement.getBoundingClientRect();
    const ndc = new THREE.Vector2(((clientX - rect.left) / rect.width) * 2 - 1, -((clientY - rect.top) / rect.height) * 2 + 1);
    const raycaster = new THREE.Raycaster();
    raycaster.setFromCamera(ndc, this.camera);
    const hit = this.pickGeometry.boundsTree.raycastFirst(raycaster.ray, THREE.DoubleSide);
    if (!hit) return null;
    return { point: hit.point.toArray(), triangle: hit.faceIndex, face: this.part.faceOfTriangle[hit.faceIndex] };
  }

  // Screen position (CSS pixels) of a world point.
  toScreen(p) {
    const rect = this.renderer.domElement.getBoundingClientRect();
    const v = new THREE.Vector3(...p).project(this.camera);
    return [rect.left + ((v.x + 1) / 2) * rect.width, rect.top + ((1 - v.y) / 2) * rect.height, v.z];
  }

  // Snaps a pick to a CAD vertex, else a CAD edge point, within `pixels`
  // of the pointer on screen: { kind, location }.
  snap(hit, clientX, clientY, pixels = 10) {
    let best = null, bestD = pixels;
    for (const v of this.part.vertices) {
      const [x, y] = this.toScreen(v);
      const d = Math.hypot(x - clientX, y - clientY);
      if (d < bestD) (bestD = d), (best = { kind: "vertex", location: v });
    }
    if (best) return best;
    const s = this.part.edgeSegments;
    for (let i = 0; i < s.length; i += 6) {
      const a = [s[i], s[i + 1], s[i + 2]], b = [s[i + 3], s[i + 4], s[i + 5]];
      const [ax, ay] = this.toScreen(a), [bx, by] = this.toScreen(b);
      const dx = bx - ax, dy = by - ay, len2 = dx * dx + dy * dy;
      const t = len2 > 0 ? Math.min(1, Math.max(0, ((clientX - ax) * dx + (clientY - ay) * dy) / len2)) : 0;
      const d = Math.hypot(ax + t * dx - clientX, ay + t * dy - clientY);
      if (d < bestD) (bestD = d), (best = { kind: "edge", location: a.map((v, k) => v + t * (b[k] - v)) });
    }
    return best ?? { kind: "face", location: hit.point };
  }

  // Fits the camera to what is shown (the part when nothing else is).
  fit() {
    const box = new THREE.Box3();
    for (const name of ["part", "mesh"]) {
      this.groups[name].traverse((o) => {
        if (o.visible && o.isMesh) box.expandByObject(o);
      });
    }
    if (box.isEmpty()) return;
    const sphere = box.getBoundingSphere(new THREE.Sphere());
    const r = Math.max(sphere.radius, 1e-9);
    const dist = r / Math.sin(THREE.MathUtils.degToRad(this.camera.fov / 2)) * 1.08;
    const dir = new THREE.Vector3(0.45, -0.75, 0.5).normalize();
    if (this.fitted) dir.copy(this.camera.position).sub(this.controls.target).normalize();
    this.fitted = true;
    this.controls.target.copy(sphere.center);
    this.camera.position.copy(sphere.center).addScaledVector(dir, dist);
    this.camera.near = dist / 1000;
    this.camera.far = dist * 10;
    this.camera.up.set(0, 0, 1);
    this.camera.updateProjectionMatrix();
    this.controls.update();
    this.requestRender();
  }

  // Moves the camera to look at `center` from `distance`, same direction.
  focus(center, distance) {
    const dir = new THREE.Vector3().subVectors(this.camera.position, this.controls.target).normalize();
    this.controls.target.set(...center);
    this.camera.position.set(...center).addScaledVector(dir, distance);
    this.controls.update();
    this.requestRender();
  }
}
