// bicameral.v1.Mesher on the browser's side (Connect, gRPC-Web, gRPC), each
// call forwarded to bicameral-server over gRPC: the request as it came, the
// events as they come, the upstream status (code and field-path message)
// unchanged, the caller's deadline and cancellation passed on.
import { readFileSync } from "node:fs";
import { isIP } from "node:net";
import { createClient } from "@connectrpc/connect";
import { createGrpcTransport } from "@connectrpc/connect-node";
import { Mesher } from "../gen/bicameral/v1/mesher_pb.js";

// A client of one upstream address; serverName: the name its TLS
// certificate must carry (the --upstream host, not the resolved address).
export function upstreamClient(flags, maxBytes, address, serverName) {
  const tls = flags["upstream-tls-ca"] !== "";
  if (!tls && (flags["upstream-tls-cert"] || flags["upstream-tls-key"]))
    throw new Error("--upstream-tls-cert/--upstream-tls-key need --upstream-tls-ca");
  const nodeOptions = {};
  if (tls) {
    nodeOptions.ca = readFileSync(flags["upstream-tls-ca"]);
    if (flags["upstream-tls-cert"]) nodeOptions.cert = readFileSync(flags["upstream-tls-cert"]);
    if (flags["upstream-tls-key"]) nodeOptions.key = readFileSync(flags["upstream-tls-key"]);
    const name = flags["upstream-server-name"] || serverName;
    if (name && !isIP(name)) nodeOptions.servername = name;
  }
  const transport = createGrpcTransport({
    baseUrl: `${tls ? "https" : "http"}://${address}`,
    nodeOptions,
    readMaxBytes: maxBytes,
    writeMaxBytes: maxBytes,
  });
  return createClient(Mesher, transport);
}

// The token file's first line, read once.
export function readToken(path) {
  if (!path) return "";
  const token = readFileSync(path, "utf8").split("\n")[0].trim();
  if (!token) throw new Error(`--token-file ${path}: empty`);
  return token;
}

// upstream: the pool (pick() gives the client of the next address).
// token: the gateway's own (--token-file), or "".
export function mesherRoutes(upstream, token, log) {
  const callOptions = (ctx) => {
    const headers = {};
    // Pass-through: the caller's own credentials win over the gateway's.
    const auth = ctx.requestHeader.get("authorization") ?? (token ? `Bearer ${token}` : null);
    if (auth) headers.authorization = auth;
    const requestId = ctx.requestHeader.get("x-request-id");
    if (requestId) headers["x-request-id"] = requestId;
    return { headers, signal: ctx.signal, timeoutMs: ctx.timeoutMs() };
  };
  const logged = (method, fn) =>
    async function* (req, ctx) {
      const start = performance.now();
      let code = "OK";
      try {
        yield* fn(req, ctx);
      } catch (err) {
        code = err?.code ?? "UNKNOWN";
        throw err;
      } finally {
        log(`${method} ${typeof code === "number" ? codeName(code) : code} ${(performance.now() - start).toFixed(0)} ms`);
      }
    };
  return (router) =>
    router.service(Mesher, {
      meshSurface: logged("MeshSurface", async function* (req, ctx) {
        yield* upstream.pick().meshSurface(req, callOptions(ctx));
      }),
      async getStats(req, ctx) {
        return upstream.pick().getStats(req, callOptions(ctx));
      },
    });
}

const CODE_NAMES = ["OK", "CANCELLED", "UNKNOWN", "INVALID_ARGUMENT", "DEADLINE_EXCEEDED", "NOT_FOUND",
  "ALREADY_EXISTS", "PERMISSION_DENIED", "RESOURCE_EXHAUSTED", "FAILED_PRECONDITION", "ABORTED", "OUT_OF_RANGE",
  "UNIMPLEMENTED", "INTERNAL", "UNAVAILABLE", "DATA_LOSS", "UNAUTHENTICATED"];
export const codeName = (code) => CODE_NAMES[code] ?? String(code);
