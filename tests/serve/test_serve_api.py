"""blocksim serve's API against the command line: the diagram's structure, the
loader's messages at the block, a save that keeps the file and loads to the same
results, and a streamed run whose rows are those `blocksim run` writes."""
import csv
import json
import os
import subprocess
import tempfile
import urllib.request

from conftest import BLOCKSIM


def run_csv(diagram):
    """The rows `blocksim run` writes for a diagram file, as floats."""
    out = tempfile.mkdtemp(prefix="blocksim-serve-csv-")
    path = os.path.join(out, "r.csv")
    subprocess.run([BLOCKSIM, "run", diagram, "--out", path, "--quiet"], check=True)
    with open(path) as f:
        rows = list(csv.reader(f))
    return rows[0], [[float(v) for v in r] for r in rows[1:]]


def events(server, run_id):
    """The run's server-sent events as (name, data) pairs, to the end."""
    req = urllib.request.Request("%s/api/runs/%d/events?token=%s" % (server.base, run_id, server.token))
    out, name = [], None
    with urllib.request.urlopen(req, timeout=120) as stream:
        for raw in stream:
            line = raw.decode().rstrip("\n")
            if line.startswith("event: "):
                name = line[7:]
            elif line.startswith("data: "):
                out.append((name, json.loads(line[6:])))
                if name == "end":
                    break
    return out


def test_shows_the_structure_of_the_cascade(server):
    status, view = server.request("GET", "/api/diagram?path=closed_loop_cascade.xml")
    assert status == 200
    assert view["validation"]["ok"]
    names = {b["name"]: b for b in view["top"]["blocks"]}
    assert set(names) == {"ref", "dref", "ctrl", "plant"}
    assert names["plant"]["kind"] == "subsystem" and names["plant"]["params"] == {"ML": "ML"}
    assert names["ref"]["ports"] == {"inputs": [], "outputs": [{"name": "y", "unit": ""}]}
    plant = view["defines"]["PneumaticActuator"]
    assert [p["name"] for p in plant["inports"]] == ["u"]
    assert {"x", "v", "PA", "PB"} <= {p["name"] for p in plant["outports"]}
    assert plant["blocks"], "the subsystem's inside, to expand"
    ml = [p for p in view["parameters"] if p["name"] == "ML"][0]
    assert ml["value"] == "2.5" and ml["unit"] == "kg" and ml["doc"].startswith("load mass")
    assert {"from": "ctrl.u", "to": ["plant.u"], "line": 22} in view["top"]["wires"]


def test_palette_lists_the_registry_with_units_and_docs(server):
    status, palette = server.request("GET", "/api/palette")
    assert status == 200
    gain = [t for t in palette if t["type"] == "Gain"][0]
    assert gain["ports"]["inputs"][0]["name"] == "u" and gain["ports"]["outputs"][0]["name"] == "y"
    listing = subprocess.run([BLOCKSIM, "blocks"], check=True, capture_output=True, text=True).stdout
    assert {t["type"] for t in palette} == {line.split()[0] for line in listing.splitlines()
                                             if line and not line.startswith(" ")}
    for t in palette:
        for p in t["params"]:
            assert p["doc"], (t["type"], p["name"])
    tf = [t for t in palette if t["type"] == "TransferFunction"][0]
    assert [p["name"] for p in tf["params"]][:2] == ["num", "den"] and tf["params"][0]["default"] is None


def test_validation_gives_the_loaders_message_at_the_block(server):
    _, view = server.request("GET", "/api/diagram?path=examples/first_order_lag.xml")
    blocks = view["top"]["blocks"]
    lag = [b for b in blocks if b["name"] == "lag"][0]
    lag["params"]["den"] = "tau, nosuch"
    status, verdict = server.request("POST", "/api/validate",
                                     {"path": "examples/first_order_lag.xml", "edits": {"blocks": blocks}})
    assert status == 200 and not verdict["ok"]
    error = verdict["errors"][0]
    assert error["element"] == "block" and error["name"] == "lag" and error["param"] == "den"
    # Lines are those of the text as saved, which keeps the blank lines: the file's own.
    assert ":11: error: block 'lag' (TransferFunction): parameter 'den'" in error["message"]
    assert "unknown name 'nosuch'" in error["message"]
    # The same words as blocksim check on that text.
    broken = os.path.join(server.folder, "broken.xml")
    status, saved = server.request("POST", "/api/save", {"path": "examples/first_order_lag.xml", "as": "broken.xml",
                                                         "edits": {"blocks": blocks}})
    assert status == 200 and not saved["validation"]["ok"]
    check = subprocess.run([BLOCKSIM, "check", broken], capture_output=True, text=True)
    assert check.returncode == 2
    assert error["message"].split("error: ", 1)[1] in check.stderr


def test_save_without_edits_keeps_the_file_and_its_results(server):
    original = os.path.join(server.folder, "closed_loop_cascade.xml")
    with open(original) as f:
        before = f.read()
    status, saved = server.request("POST", "/api/save", {"path": "closed_loop_cascade.xml", "as": "copy.xml"})
    assert status == 200 and saved["validation"]["ok"]
    with open(os.path.join(server.folder, "copy.xml")) as f:
        after = f.read()
    # The same text, comments and blank lines included.
    assert after == before
    assert run_csv(original) == run_csv(os.path.join(server.folder, "copy.xml"))


def test_a_parameter_edit_changes_one_attribute(server):
    _, view = server.request("GET", "/api/diagram?path=closed_loop_cascade.xml")
    params = [dict(p, value="5") if p["name"] == "ML" else p for p in view["parameters"]]
    status, _ = server.request("POST", "/api/save", {"path": "closed_loop_cascade.xml", "as": "ml5.xml",
                                                     "edits": {"parameters": params}})
    assert status == 200
    with open(os.path.join(server.folder, "closed_loop_cascade.xml")) as f:
        before = f.read().splitlines()
    with open(os.path.join(server.folder, "ml5.xml")) as f:
        after = f.read().splitlines()
    changed = [(a, b) for a, b in zip(before, after) if a != b]
    assert len(before) == len(after) and changed == [(before[4], before[4].replace('value="2.5"', 'value="5"'))]
    subprocess.run([BLOCKSIM, "run", os.path.join(server.folder, "closed_loop_cascade.xml"), "--set", "ML=5", "--out",
                    os.path.join(server.folder, "set.csv"), "-q"], check=True)
    subprocess.run([BLOCKSIM, "run", os.path.join(server.folder, "ml5.xml"), "--out",
                    os.path.join(server.folder, "saved.csv"), "-q"], check=True)
    with open(os.path.join(server.folder, "set.csv")) as a, open(os.path.join(server.folder, "saved.csv")) as b:
        assert a.read() == b.read()


def test_a_run_streams_the_rows_blocksim_run_writes(server):
    status, started = server.request("POST", "/api/runs", {"path": "examples/first_order_lag.xml",
                                                           "metrics": {"set": "step", "signal": "y", "reference": "u"}})
    assert status == 200
    stream = events(server, started["id"])
    assert stream[0][0] == "columns" and stream[0][1]["columns"] == ["time", "u", "y"]
    rows = [row for name, data in stream if name == "rows" for row in data]
    header, expected = run_csv(os.path.join(server.folder, "examples", "first_order_lag.xml"))
    assert header == ["time", "u", "y"] and len(rows) == len(expected) == 401
    for got, want in zip(rows, expected):
        assert got == want  # both shortest round-trip decimal forms of the same doubles
    name, end = stream[-1]
    assert name == "end" and end["summary"]["status"] == "ok" and end["summary"]["simulation"]["rows"] == 401
    assert "first_order_lag: 2 blocks, 1 states" in end["text"] and "solver cvode-bdf" in end["text"]
    assert end["summary"]["metrics"]["kind"] == "step"


def test_a_stopped_run_ends_early_and_says_so(server, folder):
    with open(os.path.join(folder, "examples", "first_order_lag.xml")) as f:
        text = f.read().replace('t_end="4"', 't_end="1e5"')
    with open(os.path.join(folder, "examples", "long.xml"), "w") as f:
        f.write(text)
    _, started = server.request("POST", "/api/runs", {"path": "examples/long.xml"})
    req = urllib.request.Request("%s/api/runs/%d/events?token=%s" % (server.base, started["id"], server.token))
    rows, end = 0, None
    with urllib.request.urlopen(req, timeout=120) as stream:
        name = None
        for raw in stream:
            line = raw.decode().rstrip("\n")
            if line.startswith("event: "):
                name = line[7:]
            elif line.startswith("data: ") and name == "rows":
                rows += len(json.loads(line[6:]))
                if rows and not end:
                    assert server.request("POST", "/api/runs/%d/stop" % started["id"])[0] == 200
            elif line.startswith("data: ") and name == "end":
                end = json.loads(line[6:])
                break
    assert end["summary"]["status"] == "stopped"
    assert 0 < end["summary"]["simulation"]["rows"] < 10_000_001
    assert end["summary"]["simulation"]["rows"] == rows


def test_conditional_subsystem_attributes_round_trip(server):
    """enable/trigger and their options are a <subsystem>'s attributes: the editor's
    JSON shows them as they are written and a save of its blocks keeps them."""
    path = "examples/controller_switching.xml"
    _, view = server.request("GET", "/api/diagram?path=" + path)
    nodes = {b["name"]: b for b in view["top"]["blocks"]}
    assert nodes["pi"]["params"] == {"Kp": "Kp", "Ki": "Ki", "enable": "automatic", "states": "reset",
                                     "outputs": "reset"}
    assert nodes["display"]["params"] == {"trigger": "clock"}
    status, saved = server.request("POST", "/api/save", {"path": path, "as": "examples/copy.xml",
                                                         "edits": {"blocks": view["top"]["blocks"]}})
    assert status == 200 and saved["validation"]["ok"], saved
    _, again = server.request("GET", "/api/diagram?path=examples/copy.xml")
    assert {b["name"]: b["params"] for b in again["top"]["blocks"]} == {b["name"]: b["params"] for b in view["top"]["blocks"]}
    assert run_csv(os.path.join(server.folder, path)) == run_csv(os.path.join(server.folder, "examples/copy.xml"))
