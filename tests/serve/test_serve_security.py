"""blocksim serve is safe by default (issue 15, item 4): 127.0.0.1 only, a token on
every request, files only under its folder, bounded bodies, malformed requests
answered 400 without taking the server down."""
import json
import os
import socket

from conftest import Server


def test_binds_to_loopback_only(server):
    with socket.socket() as s:
        s.settimeout(2)
        # Every non-loopback address of this machine refuses the port.
        for address in {info[4][0] for info in socket.getaddrinfo(socket.gethostname(), None, socket.AF_INET)}:
            if not address.startswith("127."):
                assert s.connect_ex((address, server.port)) != 0
    assert server.request("GET", "/api/diagrams")[0] == 200


def test_refuses_requests_without_the_token(server):
    for path in ("/", "/api/diagrams", "/api/palette", "/api/diagram?path=closed_loop_cascade.xml", "/index.html"):
        status, body = server.request("GET", path, token=None)
        assert status == 401, path
        assert "token" in body["error"]
    assert server.request("POST", "/api/save", {"path": "closed_loop_cascade.xml"}, token=None)[0] == 401


def test_refuses_a_wrong_token(server):
    wrong = "0" * 64 if server.token != "0" * 64 else "1" * 64
    assert server.request("GET", "/api/diagrams", token=wrong)[0] == 403
    assert server.request("GET", "/api/diagrams", token=server.token[:-1])[0] == 403
    assert server.request("GET", "/api/diagrams?token=" + wrong, token=None)[0] == 403
    # The right one as a query parameter or as the cookie the first page sets.
    assert server.request("GET", "/api/diagrams?token=" + server.token, token=None)[0] == 200
    cookie = {"Cookie": "other=1; blocksim_token=" + server.token}
    assert server.request("GET", "/api/diagrams", token=None, headers=cookie)[0] == 200


def test_lists_only_diagrams_under_its_folder(server):
    status, body = server.request("GET", "/api/diagrams")
    assert status == 200
    assert "closed_loop_cascade.xml" in body["diagrams"]
    assert "examples/first_order_lag.xml" in body["diagrams"]
    assert "lib/controllers.xml" not in body["diagrams"]  # a <library>, not a diagram
    assert not any(".." in d or d.startswith("/") for d in body["diagrams"])


def test_refuses_paths_out_of_its_folder(server, folder):
    os.symlink(os.path.join(folder, "..", "secret.xml"), os.path.join(folder, "link_out.xml"))
    os.symlink("/etc", os.path.join(folder, "etc_link"))
    for path in ("../secret.xml", "examples/../../secret.xml", "/etc/passwd", os.path.join(folder, "..", "secret.xml"),
                 "link_out.xml", "etc_link/passwd", "examples\\..\\..\\secret.xml"):
        status, body = server.request("GET", "/api/diagram?path=" + path)
        assert status == 403, path
        assert set(body) == {"error"} and 'name="secret"' not in body["error"]  # the path named, not the file read
    for path in ("../secret.xml", "/tmp/x.xml", "link_out.xml", "etc_link/x.xml"):
        status, _ = server.request("POST", "/api/save", {"path": "closed_loop_cascade.xml", "as": path})
        assert status == 403, path
    with open(os.path.join(folder, "..", "secret.xml")) as f:
        assert f.read() == '<diagram name="secret"/>\n'  # not overwritten through the link
    # The static files refuse traversal too.
    status, _ = server.request("GET", "/../secret.xml")
    assert status in (400, 403, 404)


def test_limits_the_size_of_a_request(server):
    big = b'{"path": "closed_loop_cascade.xml", "edits": {"blocks": [' + b" " * (3 << 20) + b"]}}"
    status, _ = server.request("POST", "/api/validate", raw=big)
    assert status == 413
    assert server.request("GET", "/api/diagrams")[0] == 200


def test_answers_malformed_requests_with_400(server):
    cases = [b"{", b"[1, 2]", b"null", b"\xff\xfe", b'{"path": 3}', b'{"path": "closed_loop_cascade.xml", "edits": 3}',
             b'{"path": "closed_loop_cascade.xml", "edits": {"blocks": [{"name": 1}]}}',
             b'{"path": "closed_loop_cascade.xml", "edits": {"wires": [{"from": "a", "to": "b"}]}}',
             b'{"path": "closed_loop_cascade.xml", "edits": {"parameters": [{"name": "ML"}]}}']
    for raw in cases:
        for endpoint in ("/api/validate", "/api/save", "/api/runs"):
            status, body = server.request("POST", endpoint, raw=raw)
            assert status == 400, (endpoint, raw)
            assert body["error"]
    assert server.request("GET", "/api/diagram")[0] == 400  # no ?path=
    assert server.request("GET", "/api/diagram?path=lib/controllers.xml")[0] == 400  # a library, not a diagram
    assert server.request("GET", "/api/runs/99999/events")[0] == 404
    assert server.request("GET", "/api/nothing")[0] == 404


def test_limits_concurrent_runs(folder):
    long_run = os.path.join(folder, "long.xml")
    with open(os.path.join(folder, "examples", "first_order_lag.xml")) as f:
        text = f.read().replace('t_end="4"', 't_end="1e5"')
    with open(long_run, "w") as f:
        f.write(text)
    s = Server(folder, "--max-runs", "1")
    try:
        first = s.request("POST", "/api/runs", {"path": "long.xml"})
        assert first[0] == 200
        second = s.request("POST", "/api/runs", {"path": "long.xml"})
        assert second[0] == 429
        assert s.request("POST", "/api/runs/%d/stop" % first[1]["id"])[0] == 200
    finally:
        assert s.stop() == 143


def test_sigterm_ends_the_server_with_a_run_streaming(folder):
    with open(os.path.join(folder, "examples", "first_order_lag.xml")) as f:
        text = f.read().replace('t_end="4"', 't_end="1e5"')
    with open(os.path.join(folder, "long.xml"), "w") as f:
        f.write(text)
    s = Server(folder)
    run_id = s.request("POST", "/api/runs", {"path": "long.xml"})[1]["id"]
    import urllib.request
    stream = urllib.request.urlopen("%s/api/runs/%d/events?token=%s" % (s.base, run_id, s.token), timeout=30)
    assert stream.readline().startswith(b"event: ")
    assert s.stop() == 143  # within stop()'s 20 s: the run is stopped, the stream ends
    stream.close()
