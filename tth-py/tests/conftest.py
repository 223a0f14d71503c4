"""Shared fixtures: the repository's files and the release `tth` binary the tests compare with.

The binary is the one `cargo test --workspace --release` (run first by `.ci/run`) left in the
workspace's target directory; set TTH_BIN to use another. Without it, it is built.
"""

import json
import os
import subprocess
from pathlib import Path

import pytest

ROOT = Path(__file__).resolve().parents[2]


def _binary() -> Path:
    if "TTH_BIN" in os.environ:
        return Path(os.environ["TTH_BIN"])
    target = Path(os.environ.get("CARGO_TARGET_DIR", ROOT / "target"))
    binary = target / "release" / "tth"
    if not binary.exists():
        subprocess.run(
            ["cargo", "build", "--release", "--bin", "tth"], cwd=ROOT, check=True
        )
    return binary


@pytest.fixture(scope="session")
def tth_bin() -> Path:
    return _binary()


@pytest.fixture(scope="session")
def run_tth(tth_bin):
    """Runs the binary with arguments; returns the JSON it wrote with --json."""

    def run(args, tmp_path: Path, name: str = "report.json"):
        out = tmp_path / name
        done = subprocess.run(
            [str(tth_bin), *map(str, args), "--json", str(out)],
            cwd=ROOT,
            capture_output=True,
            text=True,
        )
        assert done.returncode == 0, done.stderr
        return json.loads(out.read_text())

    return run


@pytest.fixture(scope="session")
def root() -> Path:
    return ROOT


def load_sequences(path: Path):
    """A `tth fit` data file as (inputs, targets) lists of numpy matrices (NaN rows where a
    step has no target)."""
    import numpy as np

    data = json.loads(path.read_text())
    inputs, targets = [], []
    for seq in data["sequences"]:
        inputs.append(np.array([s["input"] for s in seq], dtype=float))
        rows = [
            s["target"] if s.get("target") is not None else [np.nan] * data["outputs"]
            for s in seq
        ]
        targets.append(np.array(rows, dtype=float))
    return inputs, targets
