// "Edit and see": after a control changes, only the faces whose digest
// (Accepted.face_fingerprints: everything a face's mesh is made from) has
// changed are meshed again, as one face job on the new boundary; the other
// faces keep their mesh, their boundary nodes renumbered edge by edge to the
// new boundary's ids (edge-interior ids shift when another edge gains or
// loses nodes; a kept face's edges have the same nodes as before).
import { buildRequest, discretize, streamMesh } from "./api.js";

const digests = (accepted) => new Map(accepted.faceFingerprints.map((f) => [f.faceId, f.digest]));

// Old boundary id → new boundary id over the edges whose node count is unchanged.
function boundaryRenumbering(before, after) {
  const map = new Map();
  before.edges.forEach((old, e) => {
    const neu = after.edges[e];
    if (!neu || neu.nodeIds.length !== old.nodeIds.length) return;
    for (let i = 0; i < old.nodeIds.length; ++i) map.set(Number(old.nodeIds[i]), Number(neu.nodeIds[i]));
  });
  return map;
}

// A kept face with its boundary node ids renumbered, or null if one of its
// boundary nodes is on an edge that changed (then it must be meshed again).
function renumbered(face, map, boundaryCount) {
  const ids = new Float64Array(face.nodeIds.length);
  for (let i = 0; i < ids.length; ++i) {
    const id = face.nodeIds[i];
    if (id >= boundaryCount) {
      ids[i] = id;
      continue;
    }
    const to = map.get(id);
    if (to === undefined) return null;
    ids[i] = to;
  }
  return { ...face, nodeIds: ids };
}

// The faces of `faces` (face id → face) that the edited request changes.
// @return { accepted, changed: [ids], kept: Map id → face } or { full: true }
//         when the topology itself changed (another feature angle).
export async function planEdit(previous, faces, part, settings, controls, signal) {
  const accepted = await discretize(part, settings, controls, { signal });
  const before = previous;
  if (accepted.faceCount !== before.faceCount || accepted.edgeCount !== before.edgeCount) return { full: true, accepted };
  const old = digests(before), now = digests(accepted);
  const map = boundaryRenumbering(before, accepted);
  const boundaryCount = Number(before.boundaryNodeCount);
  const changed = [], kept = new Map();
  for (const [faceId, digest] of now) {
    const face = faces.get(faceId);
    const same = face && old.get(faceId) === digest;
    const moved = same ? renumbered(face, map, boundaryCount) : null;
    if (moved) kept.set(faceId, moved);
    else changed.push(faceId);
  }
  return { accepted, changed: changed.sort((a, b) => a - b), kept };
}

// Meshes the changed faces of a plan as one face job.
export async function runEdit(plan, part, settings, controls, { signal, onFace, onProgress }) {
  if (plan.changed.length === 0) return null;
  const request = buildRequest(part, settings, controls, {
    faceJob: { faceIds: plan.changed, edges: plan.accepted.edges, boundaryNodeCount: plan.accepted.boundaryNodeCount },
  });
  const { summary } = await streamMesh(request, { signal, onFace, onProgress });
  return summary;
}
