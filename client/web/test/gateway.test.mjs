// The gateway alone (no browser) against the real server: TLS upstream with
// a bearer token, the caller's Authorization passed through, the gateway's
// own token used when the caller sends none, Connect JSON (what curl sends),
// the probes, bad flags refused. ctest runs it as web_gateway.
import assert from "node:assert/strict";
import { execFileSync, spawnSync } from "node:child_process";
import { mkdtempSync, rmSync, writeFileSync } from "node:fs";
import { tmpdir } from "node:os";
import { join } from "node:path";
import { after, before, test } from "node:test";
import { serverBin, startWithPort, webDir } from "./harness.mjs";

let dir, server, gateway, base;

// A CA, and a server certificate for localhost / 127.0.0.1 signed by it.
function makeCerts(at) {
  const sh = `set -e
openssl req -x509 -newkey rsa:2048 -nodes -keyout ca.key -out ca.pem -days 2 -subj /CN=test-ca
openssl req -newkey rsa:2048 -nodes -keyout server.key -out server.csr -subj /CN=localhost
printf 'subjectAltName=DNS:localhost,IP:127.0.0.1\\n' > server.ext
openssl x509 -req -in server.csr -CA ca.pem -CAkey ca.key -CAcreateserial -out server.pem -days 2 -extfile server.ext`;
  execFileSync("bash", ["-c", sh], { cwd: at, stdio: "ignore" });
}

before(async () => {
  dir = mkdtempSync(join(tmpdir(), "bicameral-gateway-test-"));
  makeCerts(dir);
  writeFileSync(join(dir, "token"), "s3cret-token-of-24-chars\n");
  server = await startWithPort(serverBin, ["--listen", "127.0.0.1:0", "--tls_cert", join(dir, "server.pem"),
    "--tls_key", join(dir, "server.key"), "--token_file", join(dir, "token")], "bicameral-server");
  gateway = await startWithPort(process.execPath, [join(webDir, "server.mjs"), "--listen", "127.0.0.1:0",
    "--upstream", `localhost:${server.port}`, "--upstream-tls-ca", join(dir, "ca.pem"),
    "--token-file", join(dir, "token")], "gateway");
  base = `http://127.0.0.1:${gateway.port}`;
});

after(() => {
  gateway?.proc.kill();
  server?.proc.kill();
  if (dir) rmSync(dir, { recursive: true, force: true });
});

const getStats = (headers = {}) =>
  fetch(`${base}/bicameral.v1.Mesher/GetStats`, {
    method: "POST", headers: { "content-type": "application/json", ...headers }, body: "{}",
  });

test("Connect JSON over TLS upstream, with the gateway's token", async () => {
  const res = await getStats();
  assert.equal(res.status, 200);
  const stats = await res.json();
  assert.ok(Array.isArray(stats.latencyBounds) && stats.latencyBounds.length > 0);
});

test("a caller's own Authorization header is passed through", async () => {
  const res = await getStats({ authorization: "Bearer wrong" });
  assert.equal(res.status, 401);
  const body = await res.json();
  assert.equal(body.code, "unauthenticated");
  assert.equal((await getStats({ authorization: "Bearer s3cret-token-of-24-chars" })).status, 200);
});

test("a streaming call's error comes back with the server's code and field path", async () => {
  // Connect streaming: an enveloped JSON request (flags 0, big-endian length).
  const request = JSON.stringify({ sizing: { globalSize: -1, elementType: "ELEMENT_TYPE_TRIANGLE" },
    surface: { coordinates: [0, 0, 0, 1, 0, 0, 0, 1, 0], triangles: [0, 1, 2] } });
  const body = Buffer.alloc(5 + Buffer.byteLength(request));
  body.writeUInt32BE(Buffer.byteLength(request), 1);
  body.write(request, 5);
  const res = await fetch(`${base}/bicameral.v1.Mesher/MeshSurface`, {
    method: "POST", headers: { "content-type": "application/connect+json", "connect-protocol-version": "1" }, body,
  });
  assert.equal(res.status, 200);
  const bytes = Buffer.from(await res.arrayBuffer());
  const end = JSON.parse(bytes.subarray(5, 5 + bytes.readUInt32BE(1)).toString()); // the end-of-stream envelope
  assert.equal(bytes[0] & 2, 2);
  assert.equal(end.error.code, "invalid_argument");
  assert.match(end.error.message, /sizing\.global_size/);
});

test("probes: /healthz always, /readyz when an upstream answers; the page at /", async () => {
  assert.equal((await fetch(`${base}/healthz`)).status, 200);
  assert.equal((await fetch(`${base}/readyz`)).status, 200);
  const page = await fetch(`${base}/`, { headers: { "accept-encoding": "gzip" } });
  assert.equal(page.status, 200);
  assert.match(await page.text(), /<title>Bicameral<\/title>/);
  assert.equal((await fetch(`${base}/no/such/file`)).status, 404);
});

test("bad flags are refused with the flag named", () => {
  const run = (...args) => spawnSync(process.execPath, [join(webDir, "server.mjs"), ...args], { encoding: "utf8" });
  let r = run("--listen", "127.0.0.1:0");
  assert.equal(r.status, 2);
  assert.match(r.stderr, /--upstream is required/);
  r = run("--upstream", "127.0.0.1:1", "--listen", "0.0.0.0:0");
  assert.equal(r.status, 2);
  assert.match(r.stderr, /--allow-insecure-remote/);
  r = run("--upstream", "127.0.0.1:1", "--upstream-tls-cert", "x.pem");
  assert.match(r.stderr, /need --upstream-tls-ca/);
  r = run("--upstream", "127.0.0.1:1", "--bogus");
  assert.match(r.stderr, /unknown flag --bogus/);
});
