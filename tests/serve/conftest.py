"""A real `blocksim serve` process on a free port of 127.0.0.1, serving a copy of
the shipped diagrams in a fresh temporary folder (so saves never touch the tree)."""
import json
import os
import re
import shutil
import subprocess
import tempfile
import urllib.error
import urllib.request

import pytest

SOURCE = os.environ.get("BLOCKSIM_SOURCE_DIR", os.path.join(os.path.dirname(__file__), "..", ".."))
BLOCKSIM = os.environ.get("BLOCKSIM_COMMAND", os.path.join(SOURCE, "build", "bin", "blocksim"))


class Server:
    def __init__(self, folder, *args):
        self.folder = folder
        self.process = subprocess.Popen([BLOCKSIM, "serve", folder, *args], stdout=subprocess.PIPE,
                                        stderr=subprocess.PIPE, text=True)
        for line in self.process.stdout:
            found = re.search(r"(http://127\.0\.0\.1:(\d+))/\?token=([0-9a-f]{64})", line)
            if found:
                self.base, self.port, self.token = found.group(1), int(found.group(2)), found.group(3)
                return
        raise RuntimeError("blocksim serve printed no URL: " + self.process.stderr.read())

    def request(self, method, path, body=None, token=True, headers=None, raw=None):
        """(status, parsed JSON or text) of one request; token=True sends the right one."""
        data = raw if raw is not None else (None if body is None else json.dumps(body).encode())
        all_headers = {"Content-Type": "application/json", **(headers or {})}
        if token is True:
            all_headers["X-Blocksim-Token"] = self.token
        elif token:
            all_headers["X-Blocksim-Token"] = token
        req = urllib.request.Request(self.base + path, data=data, method=method, headers=all_headers)
        try:
            with urllib.request.urlopen(req, timeout=30) as response:
                return response.status, decode(response.read(), response.headers)
        except urllib.error.HTTPError as e:
            return e.code, decode(e.read(), e.headers)

    def alive(self):
        return self.process.poll() is None

    def stop(self):
        self.process.terminate()
        try:
            return self.process.wait(timeout=20)
        except subprocess.TimeoutExpired:
            self.process.kill()
            raise


def decode(payload, headers):
    if "json" in headers.get("Content-Type", ""):
        return json.loads(payload)
    return payload.decode(errors="replace")


@pytest.fixture()
def folder():
    top = tempfile.mkdtemp(prefix="blocksim-serve-")
    served = os.path.join(top, "served")
    shutil.copytree(os.path.join(SOURCE, "diagrams"), served)
    with open(os.path.join(top, "secret.xml"), "w") as f:
        f.write('<diagram name="secret"/>\n')
    yield served
    shutil.rmtree(top)


@pytest.fixture()
def server(folder):
    s = Server(folder)
    yield s
    assert s.alive(), "the server died during the test"
    assert s.stop() == 143  # SIGTERM: 128 + 15
