// The page's side of bicameral.v1.Mesher: requests built from the page's
// state, the event stream read into plain typed arrays, errors split into
// code, message and the field or face they name.
import { create, toJsonString, toJson } from "@bufbuild/protobuf";
import { Code, ConnectError, createClient } from "@connectrpc/connect";
import { createConnectTransport } from "@connectrpc/connect-web";
import {
  AcceptedSchema, ChamberShape, ElementType, LayerFunction, MeshRequestSchema, Mesher, SourceKind, StageTwoLaw,
  SummarySchema, FaceMeshSchema, TransitionScheme,
} from "../gen/bicameral/v1/mesher_pb.js";

export const client = createClient(
  Mesher,
  createConnectTransport({ baseUrl: location.origin, useBinaryFormat: true }),
);

export const KINDS = { vertex: SourceKind.FACE_VERTEX, edge: SourceKind.EDGE_POINT, face: SourceKind.FACE_POINT };
export const SHAPES = { default: ChamberShape.DEFAULT, circle: ChamberShape.CIRCLE, square: ChamberShape.SQUARE };
export const LAYERS = {
  constant: LayerFunction.CONSTANT, ramp: LayerFunction.RAMP, sinusoidal: LayerFunction.SINUSOIDAL,
  parabolic: LayerFunction.PARABOLIC, fibonacci: LayerFunction.FIBONACCI,
};
export const LAWS = { parabolic: StageTwoLaw.PARABOLIC, linear: StageTwoLaw.LINEAR, geometric: StageTwoLaw.GEOMETRIC };
export const SCHEMES = { staged: TransitionScheme.STAGED, immediate: TransitionScheme.IMMEDIATE };

const vec = ([x, y, z]) => ({ x, y, z });

// The request of the page's state. `extra` sets options and face_job.
export function buildRequest(part, settings, controls, extra = {}) {
  const sizing = {
    globalSize: settings.globalSize,
    elementType: settings.element === "quad" ? ElementType.QUAD : ElementType.TRIANGLE,
    beta: settings.beta,
    localControls: controls.map((c) => ({
      kind: KINDS[c.kind],
      location: vec(c.location),
      localSize: c.size,
      radius: c.radius,
      shape: SHAPES[c.shape],
      direction: vec(c.direction),
      layers: { function: LAYERS[c.layers], count: c.layerCount },
      scheme: SCHEMES[c.scheme],
      stageTwoLaw: LAWS[c.law],
      transitionLayers: c.transitionLayers ?? 0,
    })),
  };
  // Geometric sizing: N segments per full circle (0 = off), a floor (0 = none).
  sizing.curvatureSegments = settings.curvatureSegments;
  if (settings.minSize !== 0) sizing.minSize = settings.minSize; // the server refuses a bad one, naming it
  if (settings.smallFeatureTolerance) sizing.smallFeatureTolerance = settings.smallFeatureTolerance; // 0: off
  return create(MeshRequestSchema, {
    requestId: extra.requestId ?? "",
    surface: { file: { data: part.bytes, format: part.format }, featureAngleDeg: settings.featureAngle },
    sizing,
    options: { disableSmoothing: !settings.smoothing, ...(extra.options ?? {}) },
    faceJob: extra.faceJob,
  });
}

// The request as the CLI reruns it: `bicameral mesh --request F.json`.
export const requestJson = (request) => toJsonString(MeshRequestSchema, request, { prettySpaces: 2 }) + "\n";

// A streamed face as typed arrays (chunks already joined).
function faceArrays(f) {
  return {
    faceId: f.faceId,
    quads: f.elementType === ElementType.QUAD,
    nodeIds: Float64Array.from(f.nodeIds, Number), // global ids stay below 2^53 (face index << 36)
    coords: Float64Array.from(f.coordinates),
    elements: Uint32Array.from(f.elements),
    zones: Uint8Array.from(f.zones),
    quality: f.quality,
    fidelity: f.fidelity,
    meshSeconds: f.meshSeconds,
  };
}

// A face sent in chunks: each chunk's arrays continue the previous ones;
// quality and timing come with the last.
function joinChunks(chunks) {
  const cat = (Type, key, map) => {
    const out = new Type(chunks.reduce((n, c) => n + c[key].length, 0));
    let at = 0;
    for (const c of chunks) {
      if (map) for (let i = 0; i < c[key].length; ++i) out[at + i] = map(c[key][i]);
      else out.set(c[key], at);
      at += c[key].length;
    }
    return out;
  };
  const last = chunks[chunks.length - 1];
  return {
    faceId: last.faceId,
    quads: last.elementType === ElementType.QUAD,
    nodeIds: cat(Float64Array, "nodeIds", Number),
    coords: cat(Float64Array, "coordinates"),
    elements: cat(Uint32Array, "elements"),
    zones: cat(Uint8Array, "zones"),
    quality: last.quality,
    fidelity: last.fidelity,
    meshSeconds: last.meshSeconds,
  };
}

// Reads one MeshSurface stream; handlers get the Accepted event, each face
// (whole), progress and the summary. Resolves with { accepted, summary }.
export async function streamMesh(request, { signal, onAccepted, onFace, onProgress } = {}) {
  let accepted = null, summary = null, partial = null;
  for await (const event of client.meshSurface(request, { signal })) {
    const e = event.event;
    if (e.case === "accepted") {
      accepted = e.value;
      onAccepted?.(accepted);
    } else if (e.case === "face") {
      const f = e.value;
      if (f.chunks > 1) {
        if (f.chunk === 0) partial = [];
        partial.push(f);
        if (f.chunk + 1 < f.chunks) continue;
        onFace?.(joinChunks(partial));
        partial = null;
      } else {
        onFace?.(faceArrays(f));
      }
    } else if (e.case === "progress") {
      onProgress?.(e.value.facesDone, e.value.facesTotal);
    } else if (e.case === "summary") {
      summary = e.value;
    }
  }
  if (!summary) throw new ConnectError("the stream ended without a summary", Code.DataLoss);
  return { accepted, summary };
}

// One discretize_only call: what the part and the request look like before
// meshing (surface, boundary, estimate, face digests).
export async function discretize(part, settings, controls, { withSurface = false, signal } = {}) {
  const request = buildRequest(part, settings, controls, {
    options: { discretizeOnly: true, includeEdgeDiscretization: true, includeSurface: withSurface },
  });
  const { accepted } = await streamMesh(request, { signal });
  return accepted;
}

const CODE_NAMES = Object.fromEntries(Object.entries(Code).filter(([, v]) => typeof v === "number").map(([k, v]) => [v, k]));
// Code.Canceled → "CANCELLED": the gRPC spelling the server logs and docs use.
export function codeName(code) {
  const name = CODE_NAMES[code] ?? "UNKNOWN";
  if (name === "Canceled") return "CANCELLED";
  return name.replace(/([a-z])([A-Z])/g, "$1_$2").toUpperCase();
}

// What an error names: a control (its index and field path), a global
// field, or a face id.
export function describeError(err) {
  const ce = ConnectError.from(err);
  const message = ce.rawMessage;
  const out = { code: codeName(ce.code), message, control: -1, path: "", face: -1 };
  const control = /sizing\.local_controls\[(\d+)\][\w.[\]]*/.exec(message);
  if (control) {
    out.control = Number(control[1]);
    out.path = control[0];
  } else {
    const field = /\b(sizing\.[a-z_]+|surface\.[\w.[\]]+|options\.[a-z_]+)/.exec(message);
    if (field) out.path = field[1];
  }
  const face = /\bface (\d+)\b/.exec(message);
  if (face) out.face = Number(face[1]);
  return out;
}

export const isCancel = (err) => ConnectError.from(err).code === Code.Canceled;

// The report: what the CLI's --report writes (protobuf JSON, field names as in the proto).
export function reportJson(input, accepted, faces, summary) {
  const opts = { useProtoFieldName: true, alwaysEmitImplicit: true };
  const acc = create(AcceptedSchema, { ...accepted, edges: [], surface: undefined, faceFingerprints: [] });
  return JSON.stringify({
    input,
    mode: location.origin,
    accepted: toJson(AcceptedSchema, acc, opts),
    faces: faces.map((f) =>
      toJson(FaceMeshSchema, create(FaceMeshSchema, {
        faceId: f.faceId, elementType: f.quads ? ElementType.QUAD : ElementType.TRIANGLE,
        quality: f.quality, meshSeconds: f.meshSeconds, fidelity: f.fidelity,
      }), opts)),
    summary: summary ? toJson(SummarySchema, summary, opts) : null,
  }, null, 2) + "\n";
}
