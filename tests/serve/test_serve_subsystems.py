"""blocksim serve's edits beyond the top level, against the command line: the inside
of a subsystem type (saved into the library that defines it), a new type defined in
the diagram, the <log>s and the <simulation> settings, and their malformed forms."""
import os
import re
import shutil
import subprocess
import tempfile

import pytest

from conftest import BLOCKSIM, SOURCE

CASCADE = "closed_loop_cascade.xml"


def csv_text(diagram, out):
    """The CSV `blocksim run` writes for a diagram, as text (byte for byte)."""
    subprocess.run([BLOCKSIM, "run", diagram, "--out", out, "--quiet"], check=True)
    with open(out) as f:
        return f.read()


def read(path):
    with open(path) as f:
        return f.read()


@pytest.fixture()
def hand_edited():
    """A second copy of the shipped diagrams, for the edits made by hand."""
    top = tempfile.mkdtemp(prefix="blocksim-serve-hand-")
    shutil.copytree(os.path.join(SOURCE, "diagrams"), os.path.join(top, "d"))
    yield os.path.join(top, "d")
    shutil.rmtree(top)


def plain(items, keys):
    return [{k: item[k] for k in keys if k in item} for item in items]


def level_edits(level):
    """A level of the view as the edits name it (no lines, no ports)."""
    return {"blocks": plain(level["blocks"], ["name", "type", "kind", "params"]),
            "wires": plain(level["wires"], ["from", "to"])}


def test_settings_list_the_solvers_and_the_defaults(server):
    status, settings = server.request("GET", "/api/settings")
    assert status == 200
    by_name = {s["name"]: s for s in settings}
    assert {"cvode-bdf", "cvode-adams", "ida", "rk4"} <= set(by_name["solver"]["choices"])
    assert by_name["t_end"]["default"] == "10" and by_name["t_end"]["unit"] == "s"
    assert by_name["rtol"]["default"] == "1e-06" and by_name["output_interval"]["default"] == "0.001"
    assert server.request("GET", "/api/settings", token=False)[0] == 401
    assert server.request("GET", "/api/settings", token="0" * 64)[0] == 403


def test_an_edit_inside_a_library_type_saves_the_library_as_a_hand_edit_would(server, hand_edited):
    _, view = server.request("GET", "/api/diagram?path=" + CASCADE)
    inside = level_edits(view["defines"]["CascadeController"])
    assert view["defines"]["CascadeController"]["file"] == "lib/controllers.xml"
    for b in inside["blocks"]:
        if b["name"] == "velocity":
            b["params"]["Kp"] = "2*Kv"
    edits = {"defines": [dict(inside, name="CascadeController")]}
    library = os.path.join(server.folder, "lib", "controllers.xml")
    before = read(library)
    status, saved = server.request("POST", "/api/save", {"path": CASCADE, "as": "edited.xml", "edits": edits})
    assert status == 200 and saved["validation"]["ok"], saved
    assert saved["libraries"] == ["lib/controllers.xml"]
    # The one attribute changed; the rest as it was (the element the file wrote over
    # two lines is printed on one, as docs/editor.md says).
    expected = before.replace('name="velocity" Kp="Kv"', 'name="velocity" Kp="2*Kv"')
    assert read(library) == re.sub(r'"\n\s+anti_windup=', '" anti_windup=', expected)
    hand = os.path.join(hand_edited, "lib", "controllers.xml")
    by_hand = read(hand).replace('name="velocity" Kp="Kv"', 'name="velocity" Kp="2*Kv"')
    with open(hand, "w") as f:
        f.write(by_hand)
    got = csv_text(os.path.join(server.folder, "edited.xml"), os.path.join(server.folder, "got.csv"))
    want = csv_text(os.path.join(hand_edited, CASCADE), os.path.join(hand_edited, "want.csv"))
    original = csv_text(os.path.join(SOURCE, "diagrams", CASCADE), os.path.join(hand_edited, "original.csv"))
    assert got == want and got != original


def test_an_error_inside_a_type_names_the_type_and_its_block(server):
    _, view = server.request("GET", "/api/diagram?path=" + CASCADE)
    inside = level_edits(view["defines"]["CascadeController"])
    for b in inside["blocks"]:
        if b["name"] == "velocity":
            b["params"]["Kp"] = "Kv*nosuch"
    status, verdict = server.request("POST", "/api/validate", {"path": CASCADE, "edits": {
        "defines": [dict(inside, name="CascadeController")]}})
    assert status == 200 and not verdict["ok"]
    error = verdict["errors"][0]
    assert error["define"] == "CascadeController" and error["name"] == "velocity" and error["param"] == "Kp"
    assert error["file"].endswith("lib/controllers.xml") and "nosuch" in error["message"]
    # Nothing was written: the library on the disk is as it was.
    assert 'Kp="Kv"/>' in read(os.path.join(server.folder, "lib", "controllers.xml"))


def test_a_new_type_in_the_diagram_computes_what_the_blocks_did(server):
    """The reference Constant moved into a new type Refs: the same CSV, byte for byte."""
    _, view = server.request("GET", "/api/diagram?path=" + CASCADE)
    top = level_edits(view["top"])
    top["blocks"] = [b for b in top["blocks"] if b["name"] != "ref"] + [
        {"name": "refs", "type": "Refs", "kind": "subsystem", "params": {"x_final": "x_final"}}]
    top["wires"] = [dict(w, **{"from": "refs.r"}) if w["from"] == "ref" else w for w in top["wires"]]
    top["logs"] = [dict(l, signal="refs.r") if l["signal"] == "ref" else l
                   for l in plain(view["top"]["logs"], ["signal", "as", "unit"])]
    refs = {"name": "Refs", "doc": "the position set point",
            "parameters": [{"name": "x_final", "value": "0.35", "unit": "m", "doc": ""}],
            "blocks": [{"name": "ref", "type": "Constant", "kind": "block", "params": {"value": "x_final"}}],
            "wires": [], "inports": [], "outports": [{"name": "r", "from": "ref", "unit": "m"}]}
    status, saved = server.request("POST", "/api/save", {"path": CASCADE, "as": "grouped.xml",
                                                         "edits": dict(top, defines=[refs])})
    assert status == 200 and saved["validation"]["ok"], saved
    assert saved["libraries"] == []
    text = read(os.path.join(server.folder, "grouped.xml"))
    assert '<define name="Refs" doc="the position set point">' in text
    assert text.index('<include file="lib/controllers.xml"/>') < text.index("<define") < text.index("<block")
    assert '<outport name="r" from="ref" unit="m"/>' in text and '<log signal="refs.r" as="x_ref" unit="m"/>' in text
    got = csv_text(os.path.join(server.folder, "grouped.xml"), os.path.join(server.folder, "got.csv"))
    want = csv_text(os.path.join(server.folder, CASCADE), os.path.join(server.folder, "want.csv"))
    assert got == want
    # Renamed, with the instance following: still the same run.
    top["blocks"][-1]["type"] = "SetPoint"
    status, saved = server.request("POST", "/api/save", {"path": "grouped.xml", "as": "renamed.xml", "edits": dict(
        top, defines=[dict(refs, rename="SetPoint")])})
    assert status == 200 and saved["validation"]["ok"], saved
    assert '<define name="SetPoint"' in read(os.path.join(server.folder, "renamed.xml"))
    assert csv_text(os.path.join(server.folder, "renamed.xml"), os.path.join(server.folder, "renamed.csv")) == want


def test_logs_and_simulation_edits_change_the_columns_and_the_rows(server):
    _, view = server.request("GET", "/api/diagram?path=" + CASCADE)
    logs = plain(view["top"]["logs"], ["signal", "as", "unit"])
    logs = [l for l in logs if l["as"] != "PA"] + [{"signal": "dref", "as": "dx_ref", "unit": "m/s"}]
    logs.insert(0, logs.pop(logs.index(next(l for l in logs if l["as"] == "x"))))
    simulation = dict(view["simulation"], t_end="2")
    status, saved = server.request("POST", "/api/save", {"path": CASCADE, "as": "short.xml",
                                                         "edits": {"logs": logs, "simulation": simulation}})
    assert status == 200 and saved["validation"]["ok"], saved
    text = read(os.path.join(server.folder, "short.xml"))
    assert 'as="PA"' not in text and 't_end="2"' in text
    assert "<!-- jacobian=" in text and "\n\n  <log" in text  # the comment and the blank line stay
    csv = csv_text(os.path.join(server.folder, "short.xml"), os.path.join(server.folder, "short.csv")).splitlines()
    assert csv[0] == "time," + ",".join(l["as"] for l in logs)
    assert len(csv) == 1 + 2001


def test_a_simulation_setting_out_of_range_gets_the_loaders_message(server):
    _, view = server.request("GET", "/api/diagram?path=" + CASCADE)
    status, verdict = server.request("POST", "/api/validate", {"path": CASCADE, "edits": {
        "simulation": dict(view["simulation"], rtol="-1")}})
    assert status == 200 and not verdict["ok"]
    error = verdict["errors"][0]
    assert error["element"] == "simulation" and error["param"] == "rtol"
    assert "closed_loop_cascade.xml" in error["message"] and "<simulation> rtol" in error["message"]


@pytest.mark.parametrize("edits, words", [
    ({"defines": {"Refs": {}}}, "'defines' must be a list"),
    ({"defines": [{"blocks": []}]}, "'name' must be a string"),
    ({"defines": [{"name": "a b"}]}, "no subsystem type name"),
    ({"defines": [{"name": "Gain"}]}, "name of a block type"),
    ({"defines": [{"name": "CascadeController", "rename": "x\"y"}]}, "no subsystem type name"),
    ({"defines": [{"name": "CascadeController", "inports": "ref"}]}, "'inports' must be a list"),
    ({"defines": [{"name": "CascadeController", "outports": [{"name": "u", "from": 3}]}]}, "'from' must be a string"),
    ({"inports": []}, "belong to a subsystem type"),
    ({"logs": [{"as": "x"}]}, "'signal' must be a string"),
    ({"logs": [{"signal": "ref", "as": "a"}, {"signal": "dref", "as": "a"}]}, "two <log> entries"),
    ({"simulation": {"t_end": 2}}, "'t_end' must be a string"),
    ({"simulation": {"t end": "2"}}, "no setting name"),
    ({"simulation": "fast"}, "'simulation' must be an object"),
    ({"blocks": [{"name": "g", "type": "Gain", "kind": "block", "params": {"K=\"1\" evil": "2"}}]}, "no parameter name"),
])
def test_malformed_edits_are_refused_and_write_nothing(server, edits, words):
    before = read(os.path.join(server.folder, CASCADE))
    library = read(os.path.join(server.folder, "lib", "controllers.xml"))
    for endpoint in ("/api/validate", "/api/save", "/api/runs"):
        status, answer = server.request("POST", endpoint, {"path": CASCADE, "edits": edits})
        assert status == 400 and words in answer["error"], (endpoint, answer)
    assert read(os.path.join(server.folder, CASCADE)) == before
    assert read(os.path.join(server.folder, "lib", "controllers.xml")) == library
