"""Shared fixtures: the repository's bundled meshes, the shared corpus of real
meshes (skipped with a notice when absent, a failure under CI=true) and the
`empiq` binary the cross-checks run (EMPIQ, or target/release/empiq)."""

import os
import pathlib
import subprocess

import pytest

ROOT = pathlib.Path(__file__).resolve().parents[2]
SHARED = ROOT.parent / "shared" / "data"


def _missing(what):
    if os.environ.get("CI") == "true":
        pytest.fail(f"{what} is missing, and CI=true requires it")
    pytest.skip(f"{what} is missing; skipped")


@pytest.fixture
def planet_small():
    return ROOT / "data" / "planet-small.obj"


@pytest.fixture
def planet():
    return ROOT / "data" / "planet.obj"


def _corpus(relative):
    path = SHARED / relative
    if not path.exists():
        print(f"notice: the shared corpus is not at {SHARED}")
        _missing(f"the shared corpus mesh {path.name}")
    return path


@pytest.fixture
def david():
    """A real scan from the shared corpus (10,671 vertices)."""
    return _corpus("genus0/spherical-conformal-map/david.obj")


@pytest.fixture
def torus():
    """A genus-1 mesh from the shared corpus (2,304 vertices)."""
    return _corpus("negative/odedstein-meshes/torus.obj")


@pytest.fixture
def empiq():
    """Runs the empiq binary; returns the completed process."""
    candidates = [os.environ.get("EMPIQ"), ROOT / "target" / "release" / "empiq"]
    binary = next((pathlib.Path(c) for c in candidates if c and pathlib.Path(c).exists()), None)
    if binary is None:
        _missing("the empiq binary (set EMPIQ or run cargo build --release -p empiq-cli)")

    def run(*args, cwd=None):
        done = subprocess.run(
            [str(binary), *map(str, args)], cwd=cwd, capture_output=True, text=True
        )
        assert done.returncode == 0, f"empiq {' '.join(map(str, args))}: {done.stderr}"
        return done

    return run
