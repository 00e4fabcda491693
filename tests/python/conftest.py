"""Fixtures of the Python bindings' tests: the grasp-cli of the same build (GW_CLI, set by
CTest), the source tree's samples and the shared evaluation data (skipped when absent).

Under CTest (GW_REQUIRE_TEST_DEPS=1) a missing grasp-cli or Python package (Dask) fails the
tests that need it instead of skipping them: cmake/scripts/setup-deps.sh installs them all, so a
skip there would hide a broken set-up. Run by hand without it, they skip."""
import json
import os
import subprocess
from pathlib import Path

import pytest

SOURCE_DIR = Path(os.environ.get("GW_SOURCE_DIR", Path(__file__).resolve().parents[2]))
SAMPLE_IMAGES = sorted((SOURCE_DIR / "samples" / "images").glob("*.[pj][np]g"))
REQUIRE_DEPS = os.environ.get("GW_REQUIRE_TEST_DEPS") == "1"


def skip_or_fail(reason):
    """pytest.fail under CTest (GW_REQUIRE_TEST_DEPS=1), else pytest.skip."""
    if REQUIRE_DEPS:
        pytest.fail(f"{reason} (cmake/scripts/setup-deps.sh installs it)", pytrace=False)
    pytest.skip(reason, allow_module_level=True)


def require_module(name, package):
    """The module `name`, or skip_or_fail naming the Debian package."""
    try:
        return __import__(name)
    except ImportError:
        skip_or_fail(f"{package} is not installed (no module {name})")


@pytest.fixture(scope="session")
def cli():
    path = os.environ.get("GW_CLI")
    if not path or not os.access(path, os.X_OK):
        skip_or_fail("GW_CLI (the build's grasp-cli) is not set")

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


def ticks_while(call):
    """(result of call(), ticks): `call` runs on another thread while this one ticks (a
    1 ms sleep, then taking the GIL back) until it returns. A call that holds the GIL for
    its whole run lets this thread tick only before and after it (a few ticks); one that
    releases it, about once per millisecond of its run."""
    import threading
    import time
    out = {}
    worker = threading.Thread(target=lambda: out.setdefault("result", call()))
    ticks = 0
    worker.start()
    while worker.is_alive():
        time.sleep(0.001)
        ticks += 1
    worker.join()
    return out["result"], ticks


#: At least this many ticks of ticks_while for a call that releases the GIL and runs >= 1 s
#: (about 1000 on an idle machine, 100 on a loaded one); a call holding it gets under 10.
GIL_FREE_TICKS = 40
