"""Fixtures of the Python bindings' tests: the grasp-cli of the same build (GW_CLI, set by
CTest), the source tree's samples and the shared evaluation data (skipped when absent)."""
import json
import os
import subprocess
from pathlib import Path

import pytest

SOURCE_DIR = Path(os.environ.get("GW_SOURCE_DIR", Path(__file__).resolve().parents[2]))
SAMPLE_IMAGES = sorted((SOURCE_DIR / "samples" / "images").glob("*.[pj][np]g"))


@pytest.fixture(scope="session")
def cli():
    path = os.environ.get("GW_CLI")
    if not path or not os.access(path, os.X_OK):
        pytest.skip("GW_CLI (the build's grasp-cli) is not set")

    def run(*args, check=True):
        r = subprocess.run([path, *map(str, args)], capture_output=True, text=True, timeout=300)
        if check and r.returncode != 0:
            raise AssertionError(f"grasp-cli {' '.join(map(str, args))}: exit {r.returncode}: {r.stderr}")
        return r

    def run_json(*args):
        return json.loads(run(*args).stdout)

    run.json = run_json
    return run


@pytest.fixture(scope="session")
def source_dir():
    return SOURCE_DIR


@pytest.fixture(scope="session")
def shared_data():
    d = Path(os.environ.get("GW_SHARED_DATA", SOURCE_DIR.parent / "shared" / "data"))
    if not d.is_dir():
        pytest.skip(f"no shared data at {d}")
    return d
