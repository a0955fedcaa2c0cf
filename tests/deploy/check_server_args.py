#!/usr/bin/python3
"""Does the real server accept the command lines the image and the cluster give it?

The command of docker/Dockerfile (ENTRYPOINT + CMD) and of deploy/deployment.yaml
(ENTRYPOINT + the container's args, which replace CMD) are run with the built
bicameral-server, with `--listen 127.0.0.1:0` appended (the last value of a
flag wins) so that nothing listens beyond loopback. Each must print "PORT n"
and, on SIGTERM, drain and exit 0. An unknown or malformed flag fails here
instead of in a crash-looping pod.
    check_server_args.py REPO_ROOT SERVER_BINARY
"""

import json
import os
import re
import signal
import subprocess
import sys
import queue
import threading

import yaml  # python3-yaml, a dependency of yamllint (scripts/install-deps.sh)


def dockerfile_exec_form(text, instruction):
    """The JSON (exec) form of the last INSTRUCTION of the last stage."""
    joined = re.sub(r"\\\n", " ", text)
    found = None
    for line in joined.splitlines():
        line = line.strip()
        if line.upper().startswith("FROM "):
            found = None
        if line.upper().startswith(instruction + " "):
            found = line[len(instruction):].strip()
    if found is None:
        return None
    value = json.loads(found)  # shell form would not parse: the check wants exec form
    if not isinstance(value, list) or not all(isinstance(v, str) for v in value):
        raise ValueError("%s is not a JSON list of strings" % instruction)
    return value


def run(server, argv, what):
    cmd = [server] + argv[1:] + ["--listen", "127.0.0.1:0"]
    print("$ %s" % " ".join(cmd))
    proc = subprocess.Popen(cmd, stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True)
    lines = queue.Queue()

    def pump():
        for line in proc.stdout:
            lines.put(line)
        lines.put(None)

    threading.Thread(target=pump, daemon=True).start()
    port = None
    try:
        while True:
            line = lines.get(timeout=60)
            if line is None or line.startswith("PORT "):
                port = line.split()[1] if line else None
                break
    except queue.Empty:
        pass
    if port is None:
        proc.kill()
        _, err = proc.communicate(timeout=10)
        print("FAIL %s: no PORT line (exit %s): %s" % (what, proc.returncode, err.strip()[-500:]))
        return False
    proc.send_signal(signal.SIGTERM)
    try:
        _, err = proc.communicate(timeout=60)
    except subprocess.TimeoutExpired:
        proc.kill()
        proc.communicate(timeout=10)
        print("FAIL %s: did not exit within 60 s of SIGTERM" % what)
        return False
    if proc.returncode != 0:
        print("FAIL %s: exit %d after SIGTERM: %s" % (what, proc.returncode, err.strip()[-500:]))
        return False
    print("ok   %s: listened on port %s, drained on SIGTERM, exit 0" % (what, port))
    return True


def main():
    root, server = sys.argv[1], sys.argv[2]
    with open(os.path.join(root, "docker", "Dockerfile")) as f:
        dockerfile = f.read()
    entry = dockerfile_exec_form(dockerfile, "ENTRYPOINT")
    cmd = dockerfile_exec_form(dockerfile, "CMD") or []
    if not entry or not entry[0].endswith("/bicameral-server"):
        print("FAIL docker/Dockerfile: the ENTRYPOINT (exec form) must run bicameral-server, got %s" % entry)
        return 1
    with open(os.path.join(root, "deploy", "deployment.yaml")) as f:
        docs = [d for d in yaml.safe_load_all(f) if d]
    dep = next(d for d in docs if d.get("kind") == "Deployment")
    container = dep["spec"]["template"]["spec"]["containers"][0]
    if "command" in container:
        print("FAIL deploy/deployment.yaml: `command` would replace the image's ENTRYPOINT; use args")
        return 1
    results = [
        run(server, entry + cmd, "docker run (ENTRYPOINT + CMD)"),
        run(server, entry + [str(a) for a in container.get("args", [])], "the Deployment (ENTRYPOINT + args)"),
    ]
    passed = sum(results)
    print("%d passed, %d failed" % (passed, len(results) - passed))
    return 0 if all(results) else 1


if __name__ == "__main__":
    sys.exit(main())
