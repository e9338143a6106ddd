"""Shared helpers: the reference files of the checkout and the command-line binary."""

import json
import os
import pathlib
import subprocess

import pytest

ROOT = pathlib.Path(__file__).resolve().parents[2]
REFERENCE = ROOT / "tests" / "reference"


def load(name):
    with open(REFERENCE / name, encoding="utf-8") as f:
        return json.load(f)


def cli_path():
    """The `fracosc` binary built from this checkout (FRACOSC_CLI overrides)."""
    p = os.environ.get("FRACOSC_CLI") or str(ROOT / "target" / "debug" / "fracosc")
    if not os.path.exists(p):
        pytest.fail(f"no fracosc binary at {p}: run `cargo build -p fracosc-cli` or set FRACOSC_CLI")
    return p


def cli(*args):
    """Runs the command line, returns the CSV rows after the header."""
    out = subprocess.run([cli_path(), *args], check=True, capture_output=True, text=True).stdout
    lines = out.strip().splitlines()
    return lines[0].split(","), [line.split(",") for line in lines[1:]]
