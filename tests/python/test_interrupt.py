"""Ctrl-C during a long call: a SIGINT raised while servo, evaluate, track, the sweep's runs or
execute runs raises KeyboardInterrupt within a few seconds, not when the call would have ended,
and the module works again afterwards.

Each call runs in a child Python whose own thread sends SIGINT to its process 2.5 s into the
call (what Ctrl-C in a terminal does): late enough that the call is in its long native part
(perception, scene loading and the dataset listing take under a second; a signal before the
native part begins is seen by Python itself and proves nothing). Every call is sized to run for many minutes if it is not
stopped; the parent waits at most CHILD_TIMEOUT_S, so a call that is not interrupted fails the
test by timing out instead of hanging the suite."""
import os
import subprocess
import sys
import textwrap

import pytest

from synthetic_jacquard import make_dataset

CHILD_TIMEOUT_S = 90
#: Seconds from the signal to KeyboardInterrupt, at most: the calls look for a signal every
#: 50 ms and stop between frames, views or runs (a run of the sweep is a whole closed loop of at
#: most 60 frames here). Generous for a loaded 2-core machine; an uninterrupted call takes minutes.
LATENCY_BOUND_S = 10

CHILD = textwrap.dedent(r"""
    import os, signal, sys, threading, time
    import grasp_workbench as gw
    from grasp_workbench import distributed as gwd
    kind, path = sys.argv[1], sys.argv[2]
    calls = {
        # lambda 0.01/s: the error decays by 1 % per simulated second, no convergence for
        # hours of frames
        "servo": lambda: gw.servo(path, frames=10**7, lambda_per_s=0.01),
        "evaluate": lambda: gw.evaluate(path, jobs=1),
        "track": lambda: gw.track(path, frames=10**7),
        "sweep": lambda: gwd.sweep(path, runs=10**5, noise=(0,), lambdas=(1,), frames=60),
        "execute": lambda: gw.execute(path, samples=1000000),
    }
    def interrupt():
        os.kill(os.getpid(), signal.SIGINT)
        interrupt.at = time.monotonic()
    threading.Timer(2.5, interrupt).start()
    try:
        calls[kind]()
    except KeyboardInterrupt:
        print(f"latency_s {time.monotonic() - interrupt.at:.3f}", flush=True)
        again = gw.search(os.path.join(gw.data_dir(), "samples", "images", "horse.png"))
        print(f"again {again.status}", flush=True)
        sys.exit(0)
    print("returned", flush=True)
    sys.exit(3)
""")


@pytest.fixture(scope="module")
def big_dataset(tmp_path_factory):
    """One synthetic Jacquard view and 40000 hard links to it (each a view of its own):
    minutes of evaluation, a second to make."""
    root = make_dataset(tmp_path_factory.mktemp("big_jacquard"), objects=1, views=1, size_px=160)
    folder = root / "synthetic00"
    stem = folder / "0_synthetic00"
    for i in range(1, 40000):
        for suffix in ("_RGB.png", "_mask.png", "_grasps.txt"):
            os.link(f"{stem}{suffix}", folder / f"{i}_synthetic00{suffix}")
    return root


@pytest.mark.parametrize("kind", ["servo", "evaluate", "track", "sweep", "execute"])
def test_ctrl_c_stops_a_long_call_promptly(kind, source_dir, big_dataset):
    path = {"evaluate": big_dataset, "execute": source_dir / "samples" / "images" / "horse.png"}.get(
        kind, source_dir / "samples" / "scenes" / "default.json")
    try:
        r = subprocess.run([sys.executable, "-c", CHILD, kind, str(path)], capture_output=True, text=True,
                           timeout=CHILD_TIMEOUT_S)
    except subprocess.TimeoutExpired:
        pytest.fail(f"{kind}: SIGINT did not stop the call within {CHILD_TIMEOUT_S} s")
    assert r.returncode == 0, f"{kind}: exit {r.returncode}\n{r.stdout}\n{r.stderr}"
    lines = dict(line.split(" ", 1) for line in r.stdout.splitlines())
    assert float(lines["latency_s"]) < LATENCY_BOUND_S, r.stdout
    assert lines["again"] == "ok", r.stdout
