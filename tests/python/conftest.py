"""Shared fixtures of the Python package's tests: the gannet CLI they compare with."""

import json
import os
import subprocess
from pathlib import Path

import pytest

REPO = Path(__file__).resolve().parents[2]


@pytest.fixture(scope="session")
def gannet_bin() -> str:
    """The CLI binary: $GANNET_BIN (scripts/test.sh sets it), else the release build."""
    path = os.environ.get("GANNET_BIN") or str(REPO / "target" / "release" / "gannet")
    assert Path(path).is_file(), f"no gannet binary at {path}: build it or set GANNET_BIN"
    return path


class Cli:
    """Runs the CLI: its stdout, or its one-line error."""

    def __init__(self, binary: str) -> None:
        self.binary = binary

    def run(self, *args: str) -> subprocess.CompletedProcess:
        return subprocess.run(
            [self.binary, *map(str, args)], capture_output=True, text=True, cwd=REPO
        )

    def ok(self, *args: str) -> str:
        p = self.run(*args)
        assert p.returncode == 0, p.stderr
        return p.stdout

    def json(self, *args: str):
        return json.loads(self.ok(*args))

    def error(self, *args: str) -> str:
        """The CLI's error line without its `error: ` (exit code 2)."""
        p = self.run(*args)
        assert p.returncode == 2, (p.returncode, p.stdout, p.stderr)
        lines = p.stderr.strip().splitlines()
        assert len(lines) == 1 and lines[0].startswith("error: "), p.stderr
        return lines[0][len("error: "):]


@pytest.fixture(scope="session")
def cli(gannet_bin: str) -> Cli:
    return Cli(gannet_bin)
