// The page in one headless Chromium against the real C++ server (through the
// gateway, no mocks): what a user does, checked against the CLI and our own
// MSH reader. ctest runs it as web_page_browser (tests/web/CMakeLists.txt).
import assert from "node:assert/strict";
import { execFileSync } from "node:child_process";
import { mkdtempSync, readFileSync, rmSync } from "node:fs";
import { tmpdir } from "node:os";
import { join } from "node:path";
import { after, before, test } from "node:test";
import { cliBin, clickWorld, loadPart, openPage, repoDir, settle, startStack } from "./harness.mjs";

const data = (name) => join(repoDir, "tests/data", name);
const digestBin = process.env.BICAMERAL_MSH_DIGEST ?? join(repoDir, "build/release/tests/web/bicameral_msh_digest");
let stack, page, errors, tmp;

before(async () => {
  stack = await startStack();
  ({ page, errors } = await openPage(stack));
  tmp = mkdtempSync(join(tmpdir(), "bicameral-web-test-"));
});

after(async () => {
  await stack?.stop();
  if (tmp) rmSync(tmp, { recursive: true, force: true });
});

async function download(button, name) {
  const [file] = await Promise.all([page.waitForEvent("download"), page.click(button)]);
  const path = join(tmp, name);
  await file.saveAs(path);
  return path;
}

const mshDigest = (path) => JSON.parse(execFileSync(digestBin, [path], { encoding: "utf8" }));

// The server's counters, through the gateway's Connect JSON endpoint (what curl gets).
async function stats() {
  const res = await fetch(`${stack.url}bicameral.v1.Mesher/GetStats`, {
    method: "POST", headers: { "content-type": "application/json" }, body: "{}",
  });
  assert.equal(res.status, 200);
  return res.json();
}

// The page's summary (bigints as numbers).
const pageSummary = () =>
  page.evaluate(() => {
    const s = window.__bicameral.summary;
    return { elements: Number(s.elements), nodes: Number(s.nodes), minAngle: s.quality.minAngle,
      inverted: Number(s.quality.inverted), chamber: Number(s.quality.chamberElements) };
  });

// Reads two files with meshio; prints "same NODES CELLS" when their points,
// cells and cell data are equal.
const MESHIO_SAME = `
import sys, numpy, meshio
a, b = (meshio.read(p) for p in sys.argv[1:3])
assert numpy.array_equal(a.points, b.points), "points differ"
assert [c.type for c in a.cells] == [c.type for c in b.cells], "cell types differ"
assert all(numpy.array_equal(x.data, y.data) for x, y in zip(a.cells, b.cells)), "cells differ"
assert sorted(a.cell_data) == sorted(b.cell_data), "cell data names differ"
for k in a.cell_data:
    assert all(numpy.array_equal(x, y) for x, y in zip(a.cell_data[k], b.cell_data[k])), k + " differs"
print("same", len(a.points), sum(len(c.data) for c in a.cells))
`;

const summaryCell = (key) => page.textContent(`#summary td[data-key="${key}"]`);

test("plate.stl, a control clicked at the centre: the page's mesh is the CLI's for the same request", async () => {
  await loadPart(page, data("plate.stl"));
  assert.equal(await page.textContent("#part-info"), "1 faces, 4 edges, 4 vertices, 244 triangles");
  await settle(page, () => clickWorld(page, [50, 50, 0]));
  assert.equal(await page.inputValue('.control[data-index="0"] select[data-field="kind"]'), "face");
  assert.match(await page.textContent("#estimate"), /^[\d,]+$/);
  await settle(page, () => page.click("#mesh"));
  const s = await pageSummary();
  assert.equal(Number(await summaryCell("inverted")), 0);
  assert.ok(Number(await summaryCell("chamber elements")) > 0, "no chamber element");
  assert.equal(Number(await summaryCell("elements")), s.elements);

  const request = await download("#dl-request", "plate.request.json");
  const cliMsh = join(tmp, "plate_cli.msh"), cliReport = join(tmp, "plate_cli.report.json");
  execFileSync(cliBin, ["mesh", "--request", request, "--server", `127.0.0.1:${stack.server.port}`, "-o", cliMsh,
    "--report", cliReport]);
  const cli = JSON.parse(readFileSync(cliReport, "utf8")).summary;
  assert.equal(Number(cli.elements), s.elements);
  assert.equal(Number(cli.nodes), s.nodes);
  assert.equal(cli.quality.min_angle, s.minAngle);
  assert.equal(Number(await summaryCell("min angle")), Number(cli.quality.min_angle.toFixed(2)));
  assert.equal(s.inverted, 0);
  assert.ok(s.chamber > 0);

  // The MSH download, read back by our own reader: the page's counts, and
  // the CLI's mesh of the saved request triangle for triangle.
  const msh = mshDigest(await download("#dl-msh", "plate_page.msh"));
  assert.equal(msh.triangles, s.elements);
  assert.equal(msh.nodes, s.nodes);
  assert.deepEqual(msh, mshDigest(cliMsh));
  // VTK, VTU, INP and BDF: meshio reads the page's file and the CLI's of the
  // same request to the same points, cells and cell data.
  const cliFiles = {};
  for (const ext of ["vtk", "vtu", "inp", "bdf"]) cliFiles[ext] = join(tmp, `plate_cli.${ext}`);
  execFileSync(cliBin, ["mesh", "--request", request, "--server", `127.0.0.1:${stack.server.port}`, "-q",
    "--vtk", cliFiles.vtk, "--vtu", cliFiles.vtu, "--inp", cliFiles.inp, "--bdf", cliFiles.bdf]);
  for (const ext of ["vtk", "vtu", "inp", "bdf"]) {
    const mine = await download(`#dl-${ext}`, `plate_page.${ext}`);
    const same = execFileSync("/usr/bin/python3", ["-c", MESHIO_SAME, mine, cliFiles[ext]], { encoding: "utf8" });
    assert.equal(same.trim(), `same ${s.nodes} ${s.elements}`, `${ext}: the page's file is not the CLI's`);
  }
  const report = JSON.parse(readFileSync(await download("#dl-report", "plate.report.json"), "utf8"));
  assert.equal(Number(report.summary.elements), s.elements);

  await page.click("#worst");
  const worst = await page.textContent("#worst-info");
  const angle = Number(/min angle ([\d.]+)/.exec(worst)[1]);
  assert.ok(Math.abs(angle - s.minAngle) < 0.05, `the worst element located (${worst}) is not the summary's ${s.minAngle}`);
  await page.uncheck('#faces tr[data-face="1"] input');
  assert.equal(await page.evaluate(() => window.__bicameralViewer.groups.mesh.children[0].visible), false);
  await page.check('#faces tr[data-face="1"] input');
});

test("quads: the page streams an all-quad mesh and writes it", async () => {
  await page.selectOption("#element-type", "quad");
  await settle(page, () => page.click("#mesh"));
  const q = await page.evaluate(() => {
    const s = window.__bicameral.summary;
    return { elements: Number(s.elements), quads: Number(s.quality.quads), inverted: Number(s.quality.inverted) };
  });
  assert.ok(q.elements > 0);
  assert.equal(q.quads, q.elements);
  assert.equal(q.inverted, 0);
  const msh = mshDigest(await download("#dl-msh", "plate_quads.msh"));
  assert.equal(msh.triangles, 2 * q.elements); // our reader splits each quad along its first diagonal
  await page.selectOption("#element-type", "tri");
  await settle(page, () => page.click("#mesh"));
});

test("a radius of -1: INVALID_ARGUMENT naming sizing.local_controls[0].radius beside that control", async () => {
  await page.fill('.control[data-index="0"] input[data-field="radius"]', "-1");
  await settle(page, () => page.press('.control[data-index="0"] input[data-field="radius"]', "Enter"));
  const text = await page.textContent('.control[data-index="0"] .control-error');
  assert.match(text, /^INVALID_ARGUMENT: /);
  assert.match(text, /sizing\.local_controls\[0\]\.radius/);
  assert.match(await page.textContent("#error"), /INVALID_ARGUMENT/);
  await settle(page, () => page.click("#undo"));
  assert.equal(await page.textContent('.control[data-index="0"] .control-error'), "");
});

test("geometric sizing reaches the request: a min size of -1 is refused naming sizing.min_size beside its field", async () => {
  const sent = await page.evaluate(() => document.getElementById("curvature-segments").value);
  assert.equal(sent, "16");
  await page.fill("#min-size", "-1");
  await settle(page, () => page.press("#min-size", "Enter"));
  assert.match(await page.textContent('.field-error[data-field="sizing.min_size"]'), /sizing\.min_size/);
  assert.match(await page.textContent("#error"), /INVALID_ARGUMENT/);
  await page.fill("#min-size", "");
  await settle(page, () => page.press("#min-size", "Enter"));
  assert.equal(await page.textContent('.field-error[data-field="sizing.min_size"]'), "");
});

test("transition rows: 2 on the face point reach the request and widen the chamber", async () => {
  await settle(page, () => page.click("#mesh"));
  const before = (await pageSummary()).chamber;
  const rows = '.control[data-index="0"] input[data-field="transitionLayers"]';
  assert.equal(await page.inputValue(rows), "0");
  await page.fill(rows, "2");
  await settle(page, () => page.press(rows, "Enter"));
  await settle(page, () => page.click("#mesh"));
  const after = await pageSummary();
  assert.equal(after.inverted, 0);
  assert.ok(after.chamber > before, `chamber elements ${after.chamber} with 2 rows, ${before} without`);
  const request = JSON.parse(readFileSync(await download("#dl-request", "rows.request.json"), "utf8"));
  assert.equal(request.sizing.localControls[0].transitionLayers, 2);
  await settle(page, () => page.click("#undo"));
  assert.equal(await page.inputValue(rows), "0");
});

test("narrow_faces.msh: a small-feature tolerance merges the 0.3 strip, which keeps its id; -1 is refused beside the field", async () => {
  await loadPart(page, data("cad/narrow_faces.msh"));
  await page.fill("#global-size", "4");
  await settle(page, () => page.press("#global-size", "Enter"));
  await settle(page, () => page.click("#mesh"));
  const plain = await pageSummary();
  await page.fill("#small-feature-tolerance", "0.5");
  await settle(page, () => page.press("#small-feature-tolerance", "Enter"));
  await settle(page, () => page.click("#mesh"));
  const merged = await pageSummary();
  const ids = await page.evaluate(() => [...window.__bicameral.faces.keys()].sort((a, b) => a - b));
  assert.deepEqual(ids, [1, 2, 3, 4, 5]);
  assert.equal(merged.inverted, 0);
  assert.ok(merged.elements < plain.elements, `merged: ${merged.elements} elements, not fewer than ${plain.elements}`);
  await page.fill("#small-feature-tolerance", "-1");
  await settle(page, () => page.press("#small-feature-tolerance", "Enter"));
  assert.match(await page.textContent('.field-error[data-field="sizing.small_feature_tolerance"]'),
    /^INVALID_ARGUMENT: .*sizing\.small_feature_tolerance/);
  await page.fill("#small-feature-tolerance", "0");
  await settle(page, () => page.press("#small-feature-tolerance", "Enter"));
});

// Faces as plain arrays, to compare across page states.
const faceArrays = () =>
  page.evaluate(() =>
    Object.fromEntries([...window.__bicameral.faces.values()].map((f) => [f.faceId, {
      nodeIds: [...f.nodeIds], coords: [...f.coords], elements: [...f.elements], zones: [...f.zones],
    }])));

test("box.msh: after an edit only the faces the control reaches change; the mesh is a fresh mesh's", async (t) => {
  await loadPart(page, data("box.msh"));
  assert.match(await page.textContent("#part-info"), /^6 faces, 12 edges, 8 vertices/);
  await settle(page, () => clickWorld(page, [15, 10, 20])); // on the top face (z = 20)
  assert.equal(await page.inputValue('.control[data-index="0"] select[data-field="kind"]'), "face");
  await settle(page, () => page.click("#mesh"));
  const before = await faceArrays();
  assert.equal(Object.keys(before).length, 6);

  await page.fill('.control[data-index="0"] input[data-field="size"]', "0.3");
  await settle(page, () => page.press('.control[data-index="0"] input[data-field="size"]', "Enter"));
  const edit = await page.evaluate(() => ({ ...window.__bicameral.lastEdit, changed: [...window.__bicameral.changed] }));
  t.diagnostic(`edit: faces ${edit.changed} re-meshed, ${edit.kept} kept, ${edit.ms.toFixed(0)} ms`);
  assert.ok(edit.changed.includes(6), `the control's own face was kept: ${JSON.stringify(edit)}`);
  assert.ok(edit.kept >= 2, `the faces far from the control were meshed again: ${JSON.stringify(edit)}`);
  const edited = await faceArrays();
  for (const id of Object.keys(before)) {
    if (edit.changed.includes(Number(id))) continue;
    for (const key of ["coords", "elements", "zones"])
      assert.deepEqual(edited[id][key], before[id][key], `face ${id}: ${key} moved although the edit does not reach it`);
  }
  assert.match(await page.getAttribute("#summary", "data-source"), /merged/);

  await settle(page, () => page.click("#mesh")); // a fresh mesh of the edited request
  const fresh = await faceArrays();
  assert.deepEqual(Object.keys(fresh).sort(), Object.keys(edited).sort());
  for (const id of Object.keys(fresh)) assert.deepEqual(edited[id], fresh[id], `face ${id} differs from a fresh mesh`);
});

test("cancel a large job: the page shows CANCELLED and GetStats counts it", async () => {
  await loadPart(page, data("plate.stl"));
  await page.fill("#global-size", "0.12");
  await settle(page, () => page.press("#global-size", "Enter"));
  assert.ok(Number((await page.textContent("#estimate")).replace(/,/g, "")) > 1e6);
  const cancelledBefore = Number((await stats()).callsCancelled ?? 0);
  await page.click("#mesh");
  await page.waitForFunction(() => /about/.test(document.getElementById("run-info").textContent));
  await settle(page, () => page.click("#cancel"));
  assert.equal(await page.textContent("#error"), "CANCELLED");
  let cancelled = cancelledBefore;
  for (let i = 0; i < 100 && cancelled <= cancelledBefore; ++i) {
    await new Promise((r) => setTimeout(r, 100));
    cancelled = Number((await stats()).callsCancelled ?? 0);
  }
  assert.equal(cancelled, cancelledBefore + 1);
  assert.deepEqual(errors, [], "the page threw");
});
