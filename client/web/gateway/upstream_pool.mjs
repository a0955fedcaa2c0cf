// The upstream servers: calls go round-robin over every address the
// --upstream names resolve to (a comma list, or one DNS name such as a
// headless Kubernetes Service, re-resolved every 30 s), one gRPC transport
// (one HTTP/2 connection) per address. Mesher calls are CPU-bound on the
// server, so spreading them per call is what makes more replicas help.
import { lookup } from "node:dns/promises";
import { isIP } from "node:net";
import { splitHostPort } from "./flags.mjs";

const RESOLVE_EVERY_MS = 30000;

export class UpstreamPool {
  // makeClient(hostPort, tlsServerName) → a Mesher client.
  constructor(upstream, makeClient, log) {
    this.targets = upstream.split(",").map((t) => t.trim()).filter(Boolean).map((t) => splitHostPort(t, "upstream"));
    if (this.targets.length === 0) throw new Error("--upstream: no address");
    this.makeClient = makeClient;
    this.log = log;
    this.clients = new Map(); // "addr:port" → client
    this.order = [];
    this.next = 0;
  }

  async resolve() {
    const found = [];
    for (const { host, port } of this.targets) {
      const addresses = isIP(host) ? [host] : (await lookup(host, { all: true })).map((a) => a.address);
      for (const a of addresses) found.push({ key: `${isIP(a) === 6 ? `[${a}]` : a}:${port}`, name: host });
    }
    const keys = found.map((f) => f.key);
    for (const f of found) if (!this.clients.has(f.key)) this.clients.set(f.key, this.makeClient(f.key, f.name));
    for (const key of [...this.clients.keys()]) if (!keys.includes(key)) this.clients.delete(key);
    if (keys.join() !== this.order.join()) this.log(`upstream: ${keys.join(", ")}`);
    this.order = keys;
  }

  // Resolves now (failing if nothing resolves) and again every 30 s.
  async start() {
    await this.resolve();
    this.timer = setInterval(() => this.resolve().catch((err) => this.log(`upstream: ${err.message}`)), RESOLVE_EVERY_MS);
    this.timer.unref();
  }

  pick() {
    const key = this.order[this.next++ % this.order.length];
    return this.clients.get(key);
  }
}
