// The gateway's command line: --name value or --name=value, each flag once.
const FLAGS = {
  listen: { value: "127.0.0.1:8080", help: "HOST:PORT to listen on (port 0: a free one; prints PORT n)" },
  upstream: { value: "", help: "HOST:PORT of bicameral-server (gRPC)" },
  "upstream-tls-ca": { value: "", help: "PEM CA of the upstream server certificate (enables TLS upstream)" },
  "upstream-tls-cert": { value: "", help: "PEM client certificate for mutual TLS upstream" },
  "upstream-tls-key": { value: "", help: "PEM client key for mutual TLS upstream" },
  "upstream-server-name": { value: "", help: "name the upstream certificate must carry (default: the upstream host)" },
  "token-file": { value: "", help: "bearer token sent upstream when a caller sends no Authorization header" },
  "tls-cert": { value: "", help: "PEM certificate of this gateway (HTTPS, HTTP/2 and 1.1)" },
  "tls-key": { value: "", help: "PEM key of this gateway" },
  "allow-insecure-remote": { value: false, help: "plain HTTP on a non-loopback address (refused otherwise)" },
  static: { value: "", help: "directory of the built page (default: dist/ beside server.mjs)" },
  "max-message-mb": { value: "1024", help: "largest message either way, MiB" },
  help: { value: false, help: "print this help" },
};

export function usage() {
  const lines = ["usage: node server.mjs --upstream HOST:PORT [flags]"];
  for (const [name, f] of Object.entries(FLAGS)) lines.push(`  --${name.padEnd(22)} ${f.help}`);
  return lines.join("\n");
}

// @throws Error naming the flag for an unknown flag or a missing value.
export function parseFlags(argv) {
  const out = {};
  for (const [name, f] of Object.entries(FLAGS)) out[name] = f.value;
  for (let i = 0; i < argv.length; ++i) {
    const arg = argv[i];
    if (!arg.startsWith("--")) throw new Error(`unexpected argument ${arg}`);
    let [name, value] = arg.slice(2).split(/=(.*)/s, 2);
    if (!(name in FLAGS)) throw new Error(`unknown flag --${name}`);
    if (typeof FLAGS[name].value === "boolean") {
      if (value !== undefined && value !== "true" && value !== "false") throw new Error(`--${name} takes no value`);
      out[name] = value !== "false";
      continue;
    }
    if (value === undefined) {
      if (i + 1 >= argv.length) throw new Error(`--${name} needs a value`);
      value = argv[++i];
    }
    out[name] = value;
  }
  return out;
}

// "host:port", "[v6]:port" → { host, port }.
export function splitHostPort(text, flag) {
  const m = /^\[?([^\]]*?)\]?:(\d+)$/.exec(text);
  if (!m || m[1] === "") throw new Error(`--${flag} ${text}: expected HOST:PORT`);
  const port = Number(m[2]);
  if (port > 65535) throw new Error(`--${flag} ${text}: port out of range`);
  return { host: m[1], port };
}

export function isLoopback(host) {
  return host === "localhost" || host === "::1" || /^127\./.test(host);
}
