#!/usr/bin/env node
// Bicameral's browser gateway: serves the built page at / and the Connect,
// gRPC-Web and gRPC endpoints of bicameral.v1.Mesher on the same origin,
// forwarding every call to bicameral-server over gRPC. Prints "PORT n" on
// stdout once listening, like the server; logs go to stderr.
//   node client/web/server.mjs --listen 127.0.0.1:0 --upstream 127.0.0.1:50051
import { existsSync, readFileSync } from "node:fs";
import http from "node:http";
import http2 from "node:http2";
import { dirname, join } from "node:path";
import { fileURLToPath } from "node:url";
import { connectNodeAdapter } from "@connectrpc/connect-node";
import { isLoopback, parseFlags, splitHostPort, usage } from "./gateway/flags.mjs";
import { mesherRoutes, readToken, upstreamClient } from "./gateway/mesher_proxy.mjs";
import { UpstreamPool } from "./gateway/upstream_pool.mjs";
import { staticHandler } from "./gateway/static.mjs";

const log = (line) => process.stderr.write(`[gateway] ${line}\n`);

function fail(message) {
  process.stderr.write(`server.mjs: ${message}\n`);
  process.exit(2);
}

let flags;
try {
  flags = parseFlags(process.argv.slice(2));
} catch (err) {
  fail(`${err.message}\n${usage()}`);
}
if (flags.help) {
  process.stdout.write(usage() + "\n");
  process.exit(0);
}
if (!flags.upstream) fail(`--upstream is required\n${usage()}`);
let listen;
try {
  listen = splitHostPort(flags.listen, "listen");
} catch (err) {
  fail(err.message);
}
const tls = flags["tls-cert"] !== "" || flags["tls-key"] !== "";
if (tls && (!flags["tls-cert"] || !flags["tls-key"])) fail("--tls-cert and --tls-key go together");
if (!tls && !isLoopback(listen.host) && !flags["allow-insecure-remote"])
  fail(`--listen ${flags.listen}: plain HTTP off loopback needs --allow-insecure-remote (or --tls-cert/--tls-key)`);
const maxBytes = Number(flags["max-message-mb"]) * 1024 * 1024;
if (!(maxBytes > 0)) fail(`--max-message-mb ${flags["max-message-mb"]}: expected a positive number`);
const here = dirname(fileURLToPath(import.meta.url));
const staticRoot = flags.static || join(here, "dist");
if (!existsSync(join(staticRoot, "index.html")))
  fail(`${staticRoot}/index.html is missing: build the page first (ninja -C build/release bicameral_web, or npm run build)`);

let upstream, token;
try {
  token = readToken(flags["token-file"]);
  upstream = new UpstreamPool(flags.upstream, (address, name) => upstreamClient(flags, maxBytes, address, name), log);
  upstreamClient(flags, maxBytes, "127.0.0.1:1", ""); // checks the TLS flags and files now
  await upstream.start();
} catch (err) {
  fail(`--upstream ${flags.upstream}: ${err.message}`);
}
const page = staticHandler(staticRoot);

// /healthz: this process answers; /readyz: the upstream answers GetStats.
async function probe(req, res) {
  if (req.url === "/healthz") return res.writeHead(200, { "content-type": "text/plain" }).end("ok\n");
  try {
    const headers = token ? { authorization: `Bearer ${token}` } : {};
    const stats = await upstream.pick().getStats({}, { timeoutMs: 2000, headers });
    if (stats.draining) throw new Error("upstream is draining");
    res.writeHead(200, { "content-type": "text/plain" }).end("ready\n");
  } catch (err) {
    res.writeHead(503, { "content-type": "text/plain" }).end(`upstream ${flags.upstream}: ${err.message}\n`);
  }
}

const handler = connectNodeAdapter({
  routes: mesherRoutes(upstream, token, log),
  readMaxBytes: maxBytes,
  writeMaxBytes: maxBytes,
  fallback: (req, res) => (req.url === "/healthz" || req.url === "/readyz" ? probe(req, res) : page(req, res)),
});
const server = tls
  ? http2.createSecureServer(
      { cert: readFileSync(flags["tls-cert"]), key: readFileSync(flags["tls-key"]), allowHTTP1: true },
      handler,
    )
  : http.createServer(handler);
server.on("error", (err) => fail(`--listen ${flags.listen}: ${err.message}`));
server.listen(listen.port, listen.host, () => {
  const { port } = server.address();
  process.stdout.write(`PORT ${port}\n`);
  log(`serving ${staticRoot} and bicameral.v1.Mesher on ${tls ? "https" : "http"}://${listen.host}:${port}, upstream ${flags.upstream}${flags["upstream-tls-ca"] ? " (TLS)" : ""}`);
});
for (const signal of ["SIGTERM", "SIGINT"])
  process.on(signal, () => {
    log(`${signal}: closing`);
    server.close(() => process.exit(0));
    server.closeAllConnections?.();
    setTimeout(() => process.exit(0), 5000).unref();
  });
