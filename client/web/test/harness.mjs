// Starts what the browser tests, the screenshots and the benchmark need,
// all on loopback: bicameral-server (port 0), the gateway (port 0) and one
// headless Debian Chromium (playwright-core, never a downloaded browser).
import { spawn } from "node:child_process";
import { mkdtempSync, rmSync } from "node:fs";
import { tmpdir } from "node:os";
import { dirname, join, resolve } from "node:path";
import { fileURLToPath } from "node:url";
import { chromium } from "playwright-core";

export const webDir = resolve(dirname(fileURLToPath(import.meta.url)), "..");
export const repoDir = resolve(webDir, "../..");
export const buildDir = process.env.BICAMERAL_BUILD_DIR ?? join(repoDir, "build/release");
export const serverBin = join(buildDir, "server/bicameral-server");
export const cliBin = join(buildDir, "client/cli/bicameral");

// Runs a binary that prints "PORT n" on stdout; resolves { proc, port }.
export function startWithPort(cmd, args, name) {
  return new Promise((ok, fail) => {
    const proc = spawn(cmd, args, { stdio: ["ignore", "pipe", "pipe"] });
    let out = "", err = "";
    const timer = setTimeout(() => fail(new Error(`${name} printed no port in 20 s:\n${err}`)), 20000);
    proc.stdout.on("data", (d) => {
      out += d;
      const m = /^PORT (\d+)$/m.exec(out);
      if (m) {
        clearTimeout(timer);
        ok({ proc, port: Number(m[1]), log: () => err });
      }
    });
    proc.stderr.on("data", (d) => (err += d));
    proc.on("exit", (code) => {
      clearTimeout(timer);
      fail(new Error(`${name} exited (${code}):\n${err}`));
    });
  });
}

// The flags /work/.library/env/machines/cpp.md lists for this machine's closed network.
export const CHROMIUM_FLAGS = [
  "--no-sandbox", "--disable-gpu", "--disable-quic", "--no-first-run", "--disable-background-networking",
  "--disable-component-update", "--disable-sync", "--enable-unsafe-swiftshader",
];

// One headless Chromium with a fresh profile; close() removes the profile.
export async function launchBrowser(viewport = { width: 1400, height: 860 }) {
  const profile = mkdtempSync(join(tmpdir(), "bicameral-chromium-"));
  const browser = await chromium.launchPersistentContext(profile, {
    executablePath: process.env.CHROMIUM ?? "/usr/bin/chromium",
    headless: true,
    args: CHROMIUM_FLAGS,
    viewport,
    acceptDownloads: true,
  });
  browser.closeAll = async () => {
    await browser.close().catch(() => {});
    rmSync(profile, { recursive: true, force: true });
  };
  return browser;
}

export async function startStack({ serverArgs = [], viewport } = {}) {
  const server = await startWithPort(serverBin, ["--listen", "127.0.0.1:0", ...serverArgs], "bicameral-server");
  let gateway;
  try {
    gateway = await startWithPort(process.execPath,
      [join(webDir, "server.mjs"), "--listen", "127.0.0.1:0", "--upstream", `127.0.0.1:${server.port}`], "gateway");
  } catch (err) {
    server.proc.kill();
    throw err;
  }
  const browser = await launchBrowser(viewport);
  const url = `http://127.0.0.1:${gateway.port}/`;
  const stop = async () => {
    await browser.closeAll();
    for (const p of [gateway.proc, server.proc]) p.kill("SIGTERM");
  };
  return { server, gateway, browser, url, stop };
}

// A fresh page on the gateway's URL, page errors collected.
export async function openPage({ browser, url }) {
  const page = browser.pages()[0] ?? (await browser.newPage());
  const errors = [];
  page.on("pageerror", (e) => errors.push(e.message));
  await page.goto(url);
  return { page, errors };
}

// Loads a part through the file button and waits for its preview.
export async function loadPart(page, path) {
  const runs = await page.evaluate(() => window.__bicameral.runs);
  await page.setInputFiles("#file", path);
  // readPart, then preview: two calls.
  await page.waitForFunction((n) => window.__bicameral.runs >= n + 2 && window.__bicameral.run === null, runs, { timeout: 30000 });
}

// Runs `action` (a click, an edit) and waits until the page's calls are done.
export async function settle(page, action, timeout = 60000) {
  const runs = await page.evaluate(() => window.__bicameral.runs);
  await action();
  await page.waitForFunction((n) => window.__bicameral.runs > n && window.__bicameral.run === null, runs, { timeout });
}

// Clicks the part at a world point (projected through the page's camera).
export async function clickWorld(page, point) {
  const [x, y] = await page.evaluate((p) => window.__bicameralViewer.toScreen(p), point);
  await page.mouse.click(x, y);
}
