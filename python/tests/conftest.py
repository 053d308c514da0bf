"""Shared fixtures: the source tree (tests run from it, as ctest does) and the
`blocksim` command of the same build (BLOCKSIM_COMMAND, set by the ctest entry)."""

import os
import pathlib
import subprocess

import pytest

ROOT = pathlib.Path(__file__).resolve().parents[2]


def cli_path():
    return os.environ.get("BLOCKSIM_COMMAND") or str(ROOT / "build" / "bin" / "blocksim")


@pytest.fixture
def cli():
    """Runs `blocksim ARGS...` from the source tree; returns the CompletedProcess."""

    def run(*args):
        return subprocess.run([cli_path(), *map(str, args)], cwd=ROOT, capture_output=True, text=True)

    return run


@pytest.fixture(autouse=True)
def in_source_tree(monkeypatch):
    monkeypatch.chdir(ROOT)
