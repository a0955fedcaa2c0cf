// Figures of the browser page (a benchmark, not a test: it prints, it does
// not judge), in headless Debian Chromium against the real server through
// the gateway, on this machine's software WebGL (SwiftShader):
//   * the page's size (gzipped, as the gateway serves it) and its load time;
//   * a ~200k-element mesh (plate at s_g 0.34): time to stream and draw it,
//     then frames per second while orbiting;
//   * edit to redraw on filleted_block_boss (28 faces): a face control's
//     size changed, the faces whose digest changed re-meshed as a face job,
//     the rest kept (median of 5 edits).
//   node tests/bench/web_bench.mjs [--cad DIR] [--orbit-seconds S]
// Build first: ninja -C build/release bicameral-server bicameral_web.
import { readdirSync, readFileSync } from "node:fs";
import { join } from "node:path";
import { gzipSync } from "node:zlib";
import { loadPart, openPage, repoDir, settle, startStack, webDir } from "../../client/web/test/harness.mjs";

const args = process.argv.slice(2);
const flag = (name, value) => (args.includes(name) ? args[args.indexOf(name) + 1] : value);
const cadDir = flag("--cad", join(repoDir, "../shared/data/cad"));
const orbitSeconds = Number(flag("--orbit-seconds", "4"));
const median = (xs) => [...xs].sort((a, b) => a - b)[Math.floor(xs.length / 2)];

function pageSize() {
  const dist = join(webDir, "dist");
  let raw = 0, gz = 0;
  const files = ["index.html", ...readdirSync(join(dist, "assets")).map((f) => join("assets", f))];
  for (const f of files) {
    const bytes = readFileSync(join(dist, f));
    raw += bytes.length;
    gz += gzipSync(bytes).length;
  }
  return { files: files.length, raw, gz };
}

const stack = await startStack({ viewport: { width: 1280, height: 800 } });
try {
  const size = pageSize();
  console.log(`page: ${size.files} files, ${(size.raw / 1024).toFixed(0)} KiB, ${(size.gz / 1024).toFixed(0)} KiB gzipped`);
  const { page } = await openPage(stack);
  const loads = [];
  for (let i = 0; i < 5; ++i) {
    await page.goto(stack.url, { waitUntil: "load" });
    loads.push(await page.evaluate(() => {
      const nav = performance.getEntriesByType("navigation")[0];
      return nav.loadEventEnd - nav.startTime;
    }));
  }
  console.log(`load (navigation start to load event, loopback): median ${median(loads).toFixed(0)} ms of ${loads.map((x) => x.toFixed(0)).join(", ")}`);

  // ~200k elements.
  await loadPart(page, join(repoDir, "tests/data/plate.msh"));
  await page.fill("#global-size", "0.34");
  await settle(page, () => page.press("#global-size", "Enter"));
  const t0 = Date.now();
  await settle(page, () => page.click("#mesh"), 300000);
  const elements = await page.evaluate(() => Number(window.__bicameral.summary.elements));
  console.log(`mesh: ${elements} elements streamed and drawn in ${((Date.now() - t0) / 1000).toFixed(2)} s (server ${await page.evaluate(() => window.__bicameral.summary.wallSeconds.toFixed(2))} s)`);
  for (const wire of [true, false]) {
    await page.setChecked("#wireframe", wire);
    const fps = await page.evaluate((seconds) => new Promise((done) => {
      const v = window.__bicameralViewer;
      const start = performance.now(), frames0 = v.frames;
      const target = v.controls.target.clone(), offset = v.camera.position.clone().sub(target);
      const step = () => {
        const t = (performance.now() - start) / 1000;
        const a = t * 0.8;
        v.camera.position.set(target.x + offset.x * Math.cos(a) - offset.y * Math.sin(a),
          target.y + offset.x * Math.sin(a) + offset.y * Math.cos(a), target.z + offset.z);
        v.camera.lookAt(target);
        v.render();
        if (t < seconds) requestAnimationFrame(step);
        else done((v.frames - frames0) / t);
      };
      requestAnimationFrame(step);
    }), orbitSeconds);
    console.log(`orbit (${elements} elements, wireframe ${wire ? "on" : "off"}): ${fps.toFixed(1)} frames/s`);
  }

  // Edit to redraw on filleted_block_boss.
  await loadPart(page, join(cadDir, "filleted_block_boss.msh"));
  await page.fill("#global-size", "4");
  await settle(page, () => page.press("#global-size", "Enter"));
  await settle(page, () => page.evaluate(() =>
    window.__bicameralControls.place({ kind: "face", location: [12, 10, 20] }, [0, 0, 1], { size: 0.5, radius: 3 })));
  await settle(page, () => page.click("#mesh"));
  const full = await page.evaluate(() => ({ elements: Number(window.__bicameral.summary.elements), faces: window.__bicameral.faces.size }));
  const edits = [];
  for (let i = 0; i < 5; ++i) {
    await settle(page, () => page.evaluate((s) => window.__bicameralControls.update(0, { size: s }), i % 2 ? 0.5 : 0.4));
    edits.push(await page.evaluate(() => window.__bicameral.lastEdit));
  }
  const ms = edits.map((e) => e.ms);
  console.log(`filleted_block_boss (${full.faces} faces, ${full.elements} elements, s_g 4, face control at (12, 10, 20) s_l 0.5/0.4 R 3): ` +
    `edit to redraw median ${median(ms).toFixed(0)} ms (${ms.map((x) => x.toFixed(0)).join(", ")}), ` +
    `${edits[0].changed} faces re-meshed, ${edits[0].kept} kept`);
} finally {
  await stack.stop();
}
