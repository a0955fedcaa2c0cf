#!/usr/bin/env node
// Schema-aware lint of Bicameral's Kubernetes manifests.
//
//   node lint.js DEPLOY_DIR [--self-test]
//
// Every document of every DEPLOY_DIR/*.yaml (kustomization.yaml aside) goes
// through four checks:
//   1. YAML: parsed strictly (duplicate keys, bad syntax are errors).
//   2. Schema: the Kubernetes 1.27 JSON schema of its apiVersion/kind, from the
//      npm package kubernetes-models (ajv, via @kubernetes-models/validate):
//      required fields, types, enums, formats. An unknown apiVersion/kind is
//      an error.
//   3. Field names: those schemas allow unknown properties, so a misspelt
//      field (`readinesProbe:`) would pass. Each document is therefore also
//      type-checked, as an object literal, against kubernetes-models'
//      TypeScript interface for its kind (TypeScript's excess-property check
//      rejects any field the API does not have, at any depth).
//   4. Project rules: the server's Deployment has native gRPC liveness/readiness
//      probes on 50051, a termination grace above the server's
//      --grace_seconds, --threads within the CPU limit and no replicas (the
//      HPA owns them); its Service is headless and selects the pods; the HPA
//      (autoscaling/v2, CPU) and the PodDisruptionBudget target them. The
//      gateway's Deployment (bicameral-gateway) has HTTP probes on /healthz
//      and /readyz of 8080 and an --upstream naming the server's Service;
//      its Service is not headless and targets 8080. Every container has
//      requests and limits, runAsNonRoot, readOnlyRootFilesystem and no
//      privilege escalation; kustomization.yaml lists exactly the manifests.
// --self-test then breaks the manifests in memory, one way at a time, and
// fails unless each break is reported (so a check that silently stopped
// working is noticed).
// Exit 0 when clean; 1 with one line per problem otherwise.
"use strict";

const fs = require("fs");
const path = require("path");
const YAML = require("yaml");
const ts = require("typescript");

const SERVER_PORT = 50051;
const SERVER_DEFAULT_GRACE_SECONDS = 10; // bicameral-server --grace_seconds default
const GATEWAY_NAME = "bicameral-gateway"; // client/web/server.mjs (docker/Dockerfile.gateway)
const GATEWAY_PORT = 8080;

// ---------------------------------------------------------------------------
// Loading

function loadDir(dir) {
  const files = fs.readdirSync(dir).filter((f) => /\.ya?ml$/.test(f)).sort();
  const docs = [];
  const errors = [];
  let kustomization = null;
  for (const file of files) {
    const rel = path.join(path.basename(path.resolve(dir)), file);
    const text = fs.readFileSync(path.join(dir, file), "utf8");
    const parsed = YAML.parseAllDocuments(text, { uniqueKeys: true, strict: true, prettyErrors: true });
    const list = Array.isArray(parsed) ? parsed : [parsed];
    list.forEach((d, i) => {
      for (const e of d.errors) errors.push(`${rel}[${i}]: YAML: ${e.message.split("\n")[0]}`);
      if (d.errors.length) return;
      const obj = d.toJS();
      if (obj === null || obj === undefined) return;
      if (file === "kustomization.yaml") kustomization = { file: rel, obj };
      else docs.push({ file: rel, name: file, index: i, obj });
    });
  }
  return { files, docs, errors, kustomization };
}

function label(doc) {
  const o = doc.obj || {};
  return `${doc.file}[${doc.index}] ${o.kind || "?"}/${(o.metadata && o.metadata.name) || "?"}`;
}

// ---------------------------------------------------------------------------
// 2. JSON schema (ajv, kubernetes-models)

function modelModule(apiVersion, kind) {
  if (typeof apiVersion !== "string" || typeof kind !== "string" || !/^[A-Za-z0-9]+$/.test(kind)) return null;
  const parts = apiVersion.split("/");
  if (parts.length > 2 || parts.some((p) => !/^[a-z0-9.]+$/.test(p))) return null;
  const mod = `kubernetes-models/${parts.join("/")}/${kind}`;
  try {
    const cls = require(mod)[kind];
    return cls ? { mod, cls } : null;
  } catch (e) {
    return null;
  }
}

function checkSchema(docs) {
  const errors = [];
  for (const doc of docs) {
    const { apiVersion, kind } = doc.obj;
    const model = modelModule(apiVersion, kind);
    if (!model) {
      errors.push(`${label(doc)}: schema: no Kubernetes 1.27 schema for apiVersion ${apiVersion} kind ${kind}`);
      continue;
    }
    doc.model = model;
    try {
      new model.cls(doc.obj).validate();
    } catch (e) {
      const list = e.errors || e.details || [{ instancePath: "", message: e.message }];
      for (const err of list) {
        const where = err.instancePath || "/";
        const extra = err.params && err.params.missingProperty ? ` (${err.params.missingProperty})` : "";
        errors.push(`${label(doc)}: schema: ${where} ${err.message}${extra}`);
      }
    }
  }
  return errors;
}

// ---------------------------------------------------------------------------
// 3. Field names (TypeScript excess-property check against the interfaces)

const parsedDeclarations = new Map();

function checkFieldNames(docs) {
  const typed = docs.filter((d) => d.model);
  if (!typed.length) return [];
  const lines = [];
  const owner = []; // generated line -> doc
  typed.forEach((doc, i) => {
    lines.push(`import type { I${doc.obj.kind} as T${i} } from ${JSON.stringify(doc.model.mod)};`);
    owner.push(null);
  });
  typed.forEach((doc, i) => {
    const body = `export const doc${i}: T${i} = ${JSON.stringify(doc.obj, null, 2)};`.split("\n");
    for (const l of body) {
      lines.push(l);
      owner.push(doc);
    }
  });
  const fileName = path.join(__dirname, "__manifests__.ts");
  const source = lines.join("\n") + "\n";
  const options = {
    strict: true, noEmit: true, skipLibCheck: true, types: [], lib: ["lib.es2020.d.ts"],
    target: ts.ScriptTarget.ES2020, module: ts.ModuleKind.CommonJS,
    moduleResolution: ts.ModuleResolutionKind.Node10,
  };
  const host = ts.createCompilerHost(options);
  const getSourceFile = host.getSourceFile.bind(host);
  // The declaration files never change within a run: parse each once (the
  // self-test type-checks ten variants).
  host.getSourceFile = (name, lang, onError, fresh) => {
    if (path.resolve(name) === fileName) return ts.createSourceFile(name, source, lang, true);
    if (!parsedDeclarations.has(name)) parsedDeclarations.set(name, getSourceFile(name, lang, onError, fresh));
    return parsedDeclarations.get(name);
  };
  const fileExists = host.fileExists.bind(host);
  host.fileExists = (name) => path.resolve(name) === fileName || fileExists(name);
  const readFile = host.readFile.bind(host);
  host.readFile = (name) => (path.resolve(name) === fileName ? source : readFile(name));
  const program = ts.createProgram([fileName], options, host);
  const errors = [];
  for (const d of ts.getPreEmitDiagnostics(program)) {
    const msg = ts.flattenDiagnosticMessageText(d.messageText, " ").replace(/IIoK8s[A-Za-z0-9]*?V\d\w*?(?=[A-Z])/g, "");
    if (!d.file || path.resolve(d.file.fileName) !== fileName) {
      errors.push(`fields: ${msg}`);
      continue;
    }
    const { line } = d.file.getLineAndCharacterOfPosition(d.start || 0);
    const doc = owner[line];
    const where = doc ? label(doc) : "manifests";
    errors.push(`${where}: fields: ${msg} (at ${lines[line].trim().slice(0, 60)})`);
  }
  return errors;
}

// ---------------------------------------------------------------------------
// 4. Project rules

function subsetOf(selector, labels) {
  if (!selector || !labels || !Object.keys(selector).length) return false;
  return Object.entries(selector).every(([k, v]) => labels[k] === v);
}

function flagValue(args, name) {
  // Last one wins, as with absl flags: --name=V or --name V.
  let value;
  (args || []).forEach((a, i) => {
    if (a === `--${name}`) value = args[i + 1];
    else if (typeof a === "string" && a.startsWith(`--${name}=`)) value = a.slice(name.length + 3);
  });
  return value;
}

function cpuCores(q) {
  if (q === undefined || q === null) return undefined;
  const s = String(q);
  if (/^\d+(\.\d+)?$/.test(s)) return Number(s);
  if (/^\d+m$/.test(s)) return Number(s.slice(0, -1)) / 1000;
  return undefined;
}

// Every container of a Deployment: requests and limits, non-root, read-only
// root filesystem, no privilege escalation, an image.
function checkContainers(d) {
  const errors = [];
  const pod = (d.obj.spec && d.obj.spec.template && d.obj.spec.template.spec) || {};
  const psc = pod.securityContext || {};
  const e = (msg) => errors.push(`${label(d)}: rules: ${msg}`);
  for (const c of pod.containers || []) {
    const where = `container ${c.name}`;
    const csc = c.securityContext || {};
    const res = c.resources || {};
    for (const r of ["cpu", "memory"]) {
      if (!res.requests || res.requests[r] === undefined) e(`${where}: resources.requests.${r} is missing`);
      if (!res.limits || res.limits[r] === undefined) e(`${where}: resources.limits.${r} is missing`);
    }
    const reqCpu = cpuCores(res.requests && res.requests.cpu);
    const limCpu = cpuCores(res.limits && res.limits.cpu);
    if (reqCpu !== undefined && limCpu !== undefined && reqCpu > limCpu)
      e(`${where}: cpu request ${reqCpu} is above the limit ${limCpu}`);
    if (!(csc.runAsNonRoot === true || (psc.runAsNonRoot === true && csc.runAsNonRoot !== false)))
      e(`${where}: runAsNonRoot must be true`);
    if (csc.readOnlyRootFilesystem !== true) e(`${where}: securityContext.readOnlyRootFilesystem must be true`);
    if (csc.allowPrivilegeEscalation !== false) e(`${where}: securityContext.allowPrivilegeEscalation must be false`);
    if (!c.image) e(`${where}: no image`);
  }
  return errors;
}

// The gateway (client/web/server.mjs): HTTP probes on /healthz and /readyz
// of its port, --upstream naming the server Service's gRPC port, a Service
// (not headless) that selects it and targets that port.
function checkGateway(gw, gwSvc, svc) {
  const errors = [];
  if (!gw) return errors;
  const e = (doc, msg) => errors.push(`${label(doc)}: rules: ${msg}`);
  const pod = (gw.obj.spec && gw.obj.spec.template && gw.obj.spec.template.spec) || {};
  const c = (pod.containers || [])[0] || {};
  const port = (c.ports || []).find((p) => p.containerPort === GATEWAY_PORT);
  if (!port) e(gw, `container ${c.name}: no containerPort ${GATEWAY_PORT}`);
  for (const [probe, path] of [["livenessProbe", "/healthz"], ["readinessProbe", "/readyz"]]) {
    const p = c[probe];
    const target = p && p.httpGet && p.httpGet.port;
    if (!p || !p.httpGet || p.httpGet.path !== path || !(target === GATEWAY_PORT || (port && target === port.name)))
      e(gw, `container ${c.name}: ${probe} must be an httpGet probe of ${path} on port ${GATEWAY_PORT}`);
  }
  const args = [...(c.command || []), ...(c.args || [])];
  const upstream = flagValue(args, "upstream");
  const svcName = svc && svc.obj.metadata && svc.obj.metadata.name;
  const names = (upstream || "").split(",").map((u) => u.trim());
  if (!upstream || !names.every((u) => new RegExp(`^${svcName}(\\.[a-z0-9.-]+)?:${SERVER_PORT}$`).test(u)))
    e(gw, `--upstream=${upstream} must name the server Service ${svcName} on port ${SERVER_PORT}`);
  const labels = (gw.obj.spec.template && gw.obj.spec.template.metadata && gw.obj.spec.template.metadata.labels) || {};
  if (!subsetOf(gw.obj.spec.selector && gw.obj.spec.selector.matchLabels, labels))
    e(gw, "spec.selector.matchLabels must be non-empty and match the pod template's labels");
  if (!gwSvc) return errors;
  const spec = gwSvc.obj.spec || {};
  if (spec.clusterIP === "None") e(gwSvc, "the gateway's Service is not headless (browsers reach it through an ingress)");
  if (!subsetOf(spec.selector, labels)) e(gwSvc, "spec.selector must match the gateway's pod labels");
  const sp = (spec.ports || [])[0];
  const t = sp && (sp.targetPort === undefined ? sp.port : sp.targetPort);
  if (!sp || !(t === GATEWAY_PORT || (port && t === port.name))) e(gwSvc, `targetPort must be the gateway's port ${GATEWAY_PORT}`);
  return errors;
}

function checkRules(docs, kustomization, files) {
  const errors = [];
  const byKind = (k) => docs.filter((d) => d.obj.kind === k);
  const need = (k, n = 1) => {
    const found = byKind(k);
    if (found.length !== n) errors.push(`rules: expected ${n} ${k}, found ${found.length}`);
    return found;
  };
  const serves = (d, port) =>
    ((d.obj.spec && d.obj.spec.template && d.obj.spec.template.spec && d.obj.spec.template.spec.containers) || [])
      .some((c) => (c.ports || []).some((p) => p.containerPort === port));
  const deps = need("Deployment", 2);
  const dep = deps.find((d) => serves(d, SERVER_PORT));
  const gw = deps.find((d) => d.obj.metadata && d.obj.metadata.name === GATEWAY_NAME);
  if (!dep) errors.push(`rules: no Deployment exposes containerPort ${SERVER_PORT} (the server)`);
  if (!gw) errors.push(`rules: no Deployment named ${GATEWAY_NAME}`);
  const svcs = need("Service", 2);
  const podLabelsOf = (d) => (d && d.obj.spec && d.obj.spec.template && d.obj.spec.template.metadata &&
    d.obj.spec.template.metadata.labels) || {};
  const svc = svcs.find((x) => subsetOf(x.obj.spec && x.obj.spec.selector, podLabelsOf(dep))) ||
    svcs.find((x) => x.obj.metadata && x.obj.metadata.name !== GATEWAY_NAME);
  const gwSvc = svcs.find((x) => x !== svc);
  const [hpa] = need("HorizontalPodAutoscaler");
  const [pdb] = need("PodDisruptionBudget");
  const e = (doc, msg) => errors.push(`${label(doc)}: rules: ${msg}`);
  for (const d of deps) errors.push(...checkContainers(d));
  errors.push(...checkGateway(gw, gwSvc, svc));

  let podLabels = {};
  let container = null;
  if (dep) {
    const spec = dep.obj.spec || {};
    const pod = (spec.template && spec.template.spec) || {};
    podLabels = (spec.template && spec.template.metadata && spec.template.metadata.labels) || {};
    if (!subsetOf(spec.selector && spec.selector.matchLabels, podLabels))
      e(dep, "spec.selector.matchLabels must be non-empty and match the pod template's labels");
    if (spec.replicas !== undefined && hpa)
      e(dep, "spec.replicas is set but an HPA owns the replica count (each apply would reset it)");
    const containers = pod.containers || [];
    container = containers.find((c) => (c.ports || []).some((p) => p.containerPort === SERVER_PORT));
    if (!container) e(dep, `no container exposes containerPort ${SERVER_PORT}`);
    for (const c of containers) {
      const where = `container ${c.name}`;
      for (const probe of ["livenessProbe", "readinessProbe"]) {
        const p = c[probe];
        if (!p || !p.grpc || p.grpc.port !== SERVER_PORT)
          e(dep, `${where}: ${probe} must be a native gRPC probe on port ${SERVER_PORT} (grpc: {port: ${SERVER_PORT}})`);
        if (p && (p.httpGet || p.exec || p.tcpSocket)) e(dep, `${where}: ${probe} must use grpc only`);
      }
    }
    if (container) {
      const args = [...(container.command || []), ...(container.args || [])];
      const graceFlag = flagValue(args, "grace_seconds");
      const grace = graceFlag === undefined ? SERVER_DEFAULT_GRACE_SECONDS : Number(graceFlag);
      const term = pod.terminationGracePeriodSeconds === undefined ? 30 : pod.terminationGracePeriodSeconds;
      if (!Number.isFinite(grace)) e(dep, `--grace_seconds=${graceFlag} is not a number`);
      else if (!(term > grace))
        e(dep, `terminationGracePeriodSeconds (${term}) must be above the server's --grace_seconds (${grace})`);
      const threads = flagValue(args, "threads");
      const limCpu = cpuCores(container.resources && container.resources.limits && container.resources.limits.cpu);
      if (threads === undefined || !/^\d+$/.test(threads) || Number(threads) < 1)
        e(dep, "--threads must be set to a positive count (0 would count the node's cores, not the pod's)");
      else if (limCpu !== undefined && Number(threads) > Math.ceil(limCpu))
        e(dep, `--threads=${threads} is above the CPU limit (${limCpu})`);
    }
  }
  if (svc) {
    const spec = svc.obj.spec || {};
    if (spec.clusterIP !== "None") e(svc, "spec.clusterIP must be None (headless, for client-side round_robin)");
    if (spec.type && spec.type !== "ClusterIP") e(svc, "a headless Service has type ClusterIP");
    if (!subsetOf(spec.selector, podLabels)) e(svc, "spec.selector must match the Deployment's pod labels");
    const port = (spec.ports || []).find((p) => p.port === SERVER_PORT);
    if (!port) e(svc, `no port ${SERVER_PORT}`);
    else if (container) {
      const t = port.targetPort === undefined ? port.port : port.targetPort;
      const ok = (container.ports || []).some((p) => p.containerPort === SERVER_PORT && (p.containerPort === t || p.name === t));
      if (!ok) e(svc, `targetPort ${t} is not the container's gRPC port`);
    }
  }
  if (hpa) {
    const spec = hpa.obj.spec || {};
    const ref = spec.scaleTargetRef || {};
    if (hpa.obj.apiVersion !== "autoscaling/v2") e(hpa, "apiVersion must be autoscaling/v2");
    if (!dep || ref.kind !== "Deployment" || ref.name !== dep.obj.metadata.name || ref.apiVersion !== "apps/v1")
      e(hpa, "scaleTargetRef must be the Deployment (apps/v1)");
    const cpu = (spec.metrics || []).some((m) => m.type === "Resource" && m.resource && m.resource.name === "cpu");
    if (!cpu) e(hpa, "needs a Resource cpu metric");
    const min = spec.minReplicas === undefined ? 1 : spec.minReplicas;
    if (min < 2) e(hpa, "minReplicas must be at least 2 (one pod may be disrupted at a time)");
    if (spec.maxReplicas < min) e(hpa, "maxReplicas is below minReplicas");
    if (pdb) {
      const p = pdb.obj.spec || {};
      if (typeof p.minAvailable === "number" && p.minAvailable >= min)
        e(pdb, `minAvailable ${p.minAvailable} leaves no disruption at minReplicas ${min}`);
      if (typeof p.maxUnavailable === "number" && p.maxUnavailable < 1) e(pdb, "maxUnavailable must be at least 1");
    }
  }
  if (pdb && !subsetOf(pdb.obj.spec && pdb.obj.spec.selector && pdb.obj.spec.selector.matchLabels, podLabels))
    e(pdb, "spec.selector.matchLabels must match the Deployment's pod labels");
  for (const d of docs) {
    const labels = (d.obj.metadata && d.obj.metadata.labels) || {};
    if (!labels["app.kubernetes.io/part-of"]) e(d, "metadata.labels needs app.kubernetes.io/part-of");
  }

  if (kustomization) {
    const k = kustomization.obj;
    const where = kustomization.file;
    const listed = (k.resources || []).slice().sort();
    const manifests = files.filter((f) => f !== "kustomization.yaml").sort();
    if (k.apiVersion !== "kustomize.config.k8s.io/v1beta1" || k.kind !== "Kustomization")
      errors.push(`${where}: rules: must be kustomize.config.k8s.io/v1beta1 Kustomization`);
    if (JSON.stringify(listed) !== JSON.stringify(manifests))
      errors.push(`${where}: rules: resources ${JSON.stringify(listed)} must list exactly the manifests ${JSON.stringify(manifests)}`);
    const known = ["apiVersion", "kind", "namespace", "resources", "images", "labels", "commonLabels",
      "commonAnnotations", "namePrefix", "nameSuffix", "patches", "configMapGenerator", "replicas"];
    for (const key of Object.keys(k)) if (!known.includes(key)) errors.push(`${where}: rules: unexpected field ${key}`);
    const images = new Set(docs.flatMap((d) => {
      const pod = d.obj.spec && d.obj.spec.template && d.obj.spec.template.spec;
      return pod ? (pod.containers || []).map((c) => String(c.image || "").split(":")[0]) : [];
    }));
    for (const img of k.images || [])
      if (!images.has(img.name)) errors.push(`${where}: rules: images entry ${img.name} matches no container image`);
  }
  return errors;
}

// ---------------------------------------------------------------------------

function lint(loaded) {
  const errors = [...loaded.errors];
  errors.push(...checkSchema(loaded.docs));
  errors.push(...checkFieldNames(loaded.docs));
  errors.push(...checkRules(loaded.docs, loaded.kustomization, loaded.files));
  return errors;
}

function selfTest(dir) {
  const clone = () => {
    const l = loadDir(dir);
    return l;
  };
  const find = (l, kind, name) =>
    l.docs.find((d) => d.obj.kind === kind && (!name || d.obj.metadata.name === name)).obj;
  const container = (l) => find(l, "Deployment", "bicameral-server").spec.template.spec.containers[0];
  const gateway = (l) => find(l, "Deployment", GATEWAY_NAME).spec.template.spec.containers[0];
  // [what, break it, a word the report must contain]
  const breaks = [
    ["misspelt field (readinesProbe)", (l) => { const c = container(l); c.readinesProbe = c.readinessProbe; delete c.readinessProbe; }, "fields:"],
    ["wrong type (containerPort as text)", (l) => { container(l).ports[0].containerPort = "fifty"; }, "schema:"],
    ["missing required field (HPA maxReplicas)", (l) => { delete find(l, "HorizontalPodAutoscaler").spec.maxReplicas; }, "schema:"],
    ["unknown kind", (l) => { find(l, "PodDisruptionBudget").apiVersion = "policy/v9"; }, "schema:"],
    ["Service not headless", (l) => { delete find(l, "Service", "bicameral-server").spec.clusterIP; }, "headless"],
    ["gateway liveness probe not HTTP", (l) => { gateway(l).livenessProbe = { tcpSocket: { port: 8080 } }; }, "/healthz"],
    ["gateway upstream elsewhere", (l) => { gateway(l).args[0] = "--upstream=other:50051"; }, "--upstream"],
    ["gateway runs as root", (l) => { gateway(l).securityContext.runAsNonRoot = false; }, "runAsNonRoot"],
    ["exec liveness probe", (l) => { container(l).livenessProbe = { exec: { command: ["true"] } }; }, "gRPC probe"],
    ["grace too short", (l) => { find(l, "Deployment", "bicameral-server").spec.template.spec.terminationGracePeriodSeconds = 5; }, "terminationGracePeriodSeconds"],
    ["writable root filesystem", (l) => { container(l).securityContext.readOnlyRootFilesystem = false; }, "readOnlyRootFilesystem"],
    ["PDB selects nothing", (l) => { find(l, "PodDisruptionBudget").spec.selector.matchLabels = { app: "other" }; }, "PodDisruptionBudget"],
  ];
  const failures = [];
  for (const [what, breakIt, word] of breaks) {
    const l = clone();
    breakIt(l);
    const errs = lint(l);
    const hit = errs.filter((x) => x.includes(word));
    if (!hit.length) failures.push(`self-test: "${what}" was not reported (wanted "${word}"; got ${JSON.stringify(errs)})`);
    else console.log(`self-test ok: ${what}: ${hit[0]}`);
  }
  return failures;
}

function main(argv) {
  const dir = argv.find((a) => !a.startsWith("--"));
  if (!dir) {
    console.error("usage: node lint.js DEPLOY_DIR [--self-test]");
    return 2;
  }
  const started = Date.now();
  const loaded = loadDir(dir);
  const errors = lint(loaded);
  for (const err of errors) console.log(`error: ${err}`);
  const kinds = loaded.docs.map((d) => d.obj.kind).join(", ");
  console.log(`deploy lint: ${loaded.docs.length} documents (${kinds}) in ${loaded.files.length} files, ` +
    `kustomization ${loaded.kustomization ? "checked" : "absent"}: ${errors.length} errors ` +
    `(${Date.now() - started} ms; schemas: kubernetes-models ${require("kubernetes-models/package.json").version}, ` +
    `Kubernetes 1.27; typescript ${ts.version})`);
  let failures = [];
  if (argv.includes("--self-test")) {
    if (errors.length) failures.push("self-test skipped: the manifests themselves have errors");
    else failures = selfTest(dir);
    for (const f of failures) console.log(`error: ${f}`);
  }
  return errors.length || failures.length ? 1 : 0;
}

process.exitCode = main(process.argv.slice(2));
