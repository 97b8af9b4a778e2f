"""The command line the tests compare with: $QUADRANT_CLI, else the binary cargo built
in the repository's target directory, else `cargo run` (which builds it)."""

import json
import os
import pathlib
import subprocess

import pytest

REPO = pathlib.Path(__file__).resolve().parents[2]


def _cli_command():
    given = os.environ.get("QUADRANT_CLI")
    if given:
        return [given]
    target = pathlib.Path(os.environ.get("CARGO_TARGET_DIR", REPO / "target"))
    if not target.is_absolute():
        target = REPO / target
    for profile in ("debug", "release"):
        binary = target / profile / "quadrant"
        if binary.is_file():
            return [str(binary)]
    return ["cargo", "run", "--quiet", "--manifest-path", str(REPO / "Cargo.toml"), "--"]


class Cli:
    def __init__(self):
        self.command = _cli_command()

    def run(self, *args, check=True):
        done = subprocess.run(
            self.command + list(args),
            cwd=REPO,
            capture_output=True,
            text=True,
        )
        if check and done.returncode != 0:
            raise AssertionError(f"quadrant {' '.join(args)} failed: {done.stderr}")
        return done

    def json(self, *args):
        return json.loads(self.run(*args).stdout)

    def error(self, *args):
        """The one-line message the CLI prints after `error: `."""
        done = self.run(*args, check=False)
        assert done.returncode != 0, f"quadrant {' '.join(args)} succeeded"
        line = done.stderr.strip()
        assert line.startswith("error: "), line
        return line[len("error: "):]


@pytest.fixture(scope="session")
def cli():
    return Cli()


@pytest.fixture(scope="session")
def repo():
    return REPO
