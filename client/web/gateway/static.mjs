// Serves the built page (vite's dist/): index.html for "/", hashed assets
// cached for a year, gzip when the caller accepts it (compressed once per file).
import { readFileSync, statSync } from "node:fs";
import { extname, join, normalize, sep } from "node:path";
import { gzipSync } from "node:zlib";

const TYPES = {
  ".html": "text/html; charset=utf-8",
  ".js": "text/javascript; charset=utf-8",
  ".css": "text/css; charset=utf-8",
  ".svg": "image/svg+xml",
  ".png": "image/png",
  ".json": "application/json",
  ".ico": "image/x-icon",
  ".wasm": "application/wasm",
};
const COMPRESSIBLE = new Set([".html", ".js", ".css", ".svg", ".json"]);

export function staticHandler(root) {
  const cache = new Map(); // path → { body, gzip, type }
  const load = (path) => {
    let entry = cache.get(path);
    if (entry) return entry;
    if (!statSync(path, { throwIfNoEntry: false })?.isFile()) return null;
    const body = readFileSync(path);
    const ext = extname(path);
    entry = { body, type: TYPES[ext] ?? "application/octet-stream", gzip: COMPRESSIBLE.has(ext) ? gzipSync(body) : null };
    cache.set(path, entry);
    return entry;
  };
  return (req, res) => {
    if (req.method !== "GET" && req.method !== "HEAD") {
      res.writeHead(405, { allow: "GET, HEAD" }).end();
      return;
    }
    const url = new URL(req.url, "http://x");
    const rel = url.pathname === "/" ? "index.html" : decodeURIComponent(url.pathname).replace(/^\/+/, "");
    const path = normalize(join(root, rel));
    if (!path.startsWith(normalize(root) + sep)) {
      res.writeHead(403).end();
      return;
    }
    const entry = load(path);
    if (!entry) {
      res.writeHead(404, { "content-type": "text/plain" }).end("not found\n");
      return;
    }
    const headers = {
      "content-type": entry.type,
      "cache-control": rel.startsWith("assets/") ? "public, max-age=31536000, immutable" : "no-cache",
      vary: "accept-encoding",
    };
    let body = entry.body;
    if (entry.gzip && /\bgzip\b/.test(req.headers["accept-encoding"] ?? "")) {
      body = entry.gzip;
      headers["content-encoding"] = "gzip";
    }
    headers["content-length"] = body.length;
    res.writeHead(200, headers);
    res.end(req.method === "HEAD" ? undefined : body);
  };
}
