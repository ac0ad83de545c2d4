"""Shared fixtures: the ``coated-contact`` command line the package is cross-checked against.

The binary is found as ``$COATED_CONTACT_BIN``, else ``target/release/coated-contact`` (then
``target/debug``) of this repository, else it is built with ``cargo build --release``; the
tests that need it are skipped, saying why, only when none of these works.
"""

from __future__ import annotations

import json
import os
import shutil
import subprocess
from pathlib import Path
from typing import Any, List

import pytest

REPO = Path(__file__).resolve().parents[2]


def _find_binary() -> "tuple[Path | None, str]":
    env = os.environ.get("COATED_CONTACT_BIN")
    if env:
        p = Path(env)
        return (p, "") if p.is_file() else (None, f"COATED_CONTACT_BIN={env} is not a file")
    for profile in ("release", "debug"):
        p = REPO / "target" / profile / "coated-contact"
        if p.is_file():
            return p, ""
    cargo = shutil.which("cargo")
    if cargo is None:
        return None, "no coated-contact binary under target/ and no cargo on PATH to build it"
    r = subprocess.run(
        [cargo, "build", "--release", "--bin", "coated-contact"],
        cwd=REPO,
        capture_output=True,
        text=True,
    )
    p = REPO / "target" / "release" / "coated-contact"
    if r.returncode != 0 or not p.is_file():
        return None, f"cargo build --release failed: {r.stderr[-2000:]}"
    return p, ""


@pytest.fixture(scope="session")
def cli_binary() -> Path:
    p, why = _find_binary()
    if p is None:
        pytest.skip(f"the coated-contact CLI is not available: {why}")
    return p


class Cli:
    """Runs the command line and returns its JSON answer."""

    def __init__(self, binary: Path) -> None:
        self.binary = binary

    def run(self, args: List[str], cwd: "Path | None" = None) -> subprocess.CompletedProcess:
        return subprocess.run(
            [str(self.binary), *args], cwd=cwd, capture_output=True, text=True, timeout=600
        )

    def json(self, args: List[str], cwd: "Path | None" = None) -> Any:
        r = self.run([*args, "--json"], cwd=cwd)
        assert r.returncode == 0, r.stderr
        return json.loads(r.stdout)


@pytest.fixture(scope="session")
def cli(cli_binary: Path) -> Cli:
    return Cli(cli_binary)
