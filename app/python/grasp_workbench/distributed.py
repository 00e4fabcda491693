"""Runs larger than one process on Dask (python3-dask, python3-distributed): the grasp
benchmark split by view and the closed-loop robustness sweep split by seed, gathered into the
same table, CSV and JSON as ``grasp-cli eval`` and ``grasp-cli sweep``.

Each task runs a chunk of views (or of seeded runs) in a worker process through the native
module; the rows come back as plain dicts and the reports are written by the CLI's own C++
functions (app/cli/eval_report.hpp, core/pipeline/robustness_sweep.hpp), so a distributed run
gives the CLI's text byte for byte (but for the wall times ``time_ms``). A run's result is a
function of its view or seed alone, so the split, the worker count and a retried task change
nothing.

    with gw.distributed.connect("tcp://scheduler:8786") as client:   # or connect(): LocalCluster
        report = gw.distributed.sweep("samples/scenes/default.json", runs=100, client=client)
    print(report.text(), end="")

Workers need grasp_workbench importable (the Debian package, or PYTHONPATH at the build's
app/python) and the same files (scene, dataset) at the same paths.
"""
from __future__ import annotations

import contextlib
import os
import sys
import tempfile
import time
from dataclasses import dataclass
from typing import Callable, Iterator, Optional, Sequence

from . import _native
from .results import Evaluation

__all__ = [
    "connect", "worker_environ", "chunks", "map_gather", "sweep_options", "run_sweep_chunk", "sweep", "SweepReport",
    "run_eval_chunk", "evaluate", "EvaluationReport", "write_output", "add_cluster_arguments",
    "run_from_arguments",
]


@contextlib.contextmanager
def connect(scheduler: Optional[str] = None, n_workers: int = 2, threads_per_worker: int = 1,
            **cluster_kwargs) -> Iterator["distributed.Client"]:  # noqa: F821
    """A dask.distributed Client: of the scheduler at `scheduler` ("tcp://host:8786"), or of a
    LocalCluster of `n_workers` worker processes with `threads_per_worker` threads each (the
    native calls hold no GIL, but one thread per process keeps OpenCV's and the loop's timing
    apart). Closes what it opened."""
    import dask
    from distributed import Client, LocalCluster
    if scheduler:
        with Client(scheduler) as client:
            yield client
        return
    cluster_kwargs.setdefault("dashboard_address", ":0")
    with dask.config.set({WORKER_ENVIRON_KEY: worker_environ()}), \
            LocalCluster(n_workers=n_workers, threads_per_worker=threads_per_worker, processes=True,
                         **cluster_kwargs) as cluster, Client(cluster) as client:
        yield client


#: The Dask setting holding the environment its nannies give a worker process before it starts.
WORKER_ENVIRON_KEY = "distributed.nanny.pre-spawn-environ"


def worker_environ() -> dict:
    """Dask's worker environment without MALLOC_TRIM_THRESHOLD_: setting it (Dask's default
    65536) turns off glibc's dynamic mmap threshold, so every image-sized buffer of the closed
    loop is mapped and unmapped again, which made a servo run 6-9 times slower in a worker
    (measured, docs/distributed.md). The thread limits (OMP_NUM_THREADS=1, ...) are kept: one
    thread per worker process."""
    import dask
    environ = dict(dask.config.get(WORKER_ENVIRON_KEY, default={}))
    environ.pop("MALLOC_TRIM_THRESHOLD_", None)
    return environ


def chunks(items: Sequence, size: int) -> list:
    """`items` cut into consecutive lists of at most `size` (>= 1) items, in order."""
    if size < 1:
        raise ValueError(f"chunk size must be >= 1, got {size}")
    return [list(items[i:i + size]) for i in range(0, len(items), size)]


def map_gather(client, task: Callable, parts: list, *args, retries: int = 3) -> list:
    """task(part, *args) for every part: on the client's workers when `client` is given
    (client.map, each task retried up to `retries` times when it raises; a task whose worker
    dies is rescheduled by the scheduler), else here one after the other. The results
    concatenated in the order of `parts`."""
    if client is None:
        results = [task(p, *args) for p in parts]
    else:
        n = len(parts)
        futures = client.map(task, parts, *[[a] * n for a in args], retries=retries, pure=False)
        results = client.gather(futures)
    return [row for part in results for row in part]


def write_output(path: str, text: str) -> None:
    """`text` to stdout for "-", else to the file atomically (a temporary file beside it,
    renamed), so a stopped run leaves no half-written file."""
    if path == "-":
        sys.stdout.write(text)
        return
    folder = os.path.dirname(os.path.abspath(path))
    fd, tmp = tempfile.mkstemp(prefix=".tmp-", dir=folder)
    try:
        with os.fdopen(fd, "w") as f:
            f.write(text)
        os.replace(tmp, path)
    except BaseException:
        with contextlib.suppress(OSError):
            os.unlink(tmp)
        raise


def add_cluster_arguments(parser, unit: str) -> None:
    """The options of a script that runs on Dask: --scheduler, --workers, --chunk (`unit`s per
    task: "seeds", "views") and --local (no Dask)."""
    parser.add_argument("--scheduler", help="Dask scheduler address (default: a LocalCluster)")
    parser.add_argument("--workers", type=int, default=2, help="LocalCluster worker processes (default 2)")
    parser.add_argument("--chunk", type=int, default=1, help=f"{unit} per task (default 1)")
    parser.add_argument("--local", action="store_true", help=f"no Dask: every one of the {unit} in this process")


def run_from_arguments(args, run: Callable, program: str):
    """run(client=...) as the options of add_cluster_arguments say: client None with --local,
    else a client of connect(args.scheduler, args.workers). A ValueError or OSError ends the
    program with "program: message" (exit 1); the wall time goes to stderr. Returns run's result."""
    t0 = time.monotonic()
    try:
        if args.local:
            result = run(client=None)
        else:
            with connect(args.scheduler, n_workers=args.workers) as client:
                result = run(client=client)
    except (ValueError, OSError) as e:
        sys.exit(f"{program}: {e}")
    print(f"wall time {time.monotonic() - t0:.1f} s", file=sys.stderr)
    return result


# ---------------------------------------------------------------- the servo sweep, by seed

def sweep_options(scene, runs: int = 20, noise: Sequence[float] = (0, 2), lambdas: Sequence[float] = (1,),
                  start_range: Sequence[float] = (0.03, 0.03, 0.02, 60), dof: int = 4,
                  blur: Optional[float] = None, frames: int = 0, seed: int = 1) -> dict:
    """The options of ``grasp-cli sweep SCENE --runs --noise --lambda --start-range --dof
    --blur --frames --seed`` as the dict the native calls take (checked there, with the
    CLI's messages)."""
    return {"scene": os.fspath(scene), "runs": runs, "noise_gray": list(noise), "lambdas_per_s": list(lambdas),
            "start_range": list(start_range), "dof": dof, "blur_sigma_px": blur, "frame_budget": frames,
            "seed": seed}


def run_sweep_chunk(indices: list, options: dict) -> list:
    """The runs of the cases `indices` (one dict per run, its seed's closed loop): the task
    a worker runs."""
    return _native.sweep_runs(options, indices)


@dataclass
class SweepReport:
    """A gathered sweep: the runs (dicts in case order, full precision) and grasp-cli
    sweep's texts: header (its first line), table (one row per noise x lambda setting), csv
    (its --csv, one row per run)."""
    options: dict
    runs: list
    header: str
    table: str
    csv: str

    def text(self) -> str:
        """What grasp-cli sweep prints."""
        return self.header + self.table


def sweep(scene, runs: int = 20, noise: Sequence[float] = (0, 2), lambdas: Sequence[float] = (1,),
          start_range: Sequence[float] = (0.03, 0.03, 0.02, 60), dof: int = 4, blur: Optional[float] = None,
          frames: int = 0, seed: int = 1, client=None, chunk_size: int = 1, retries: int = 3,
          task: Callable = run_sweep_chunk) -> SweepReport:
    """``grasp-cli sweep SCENE`` (the closed loop's Monte-Carlo robustness sweep, thesis ch. 6:
    `runs` seeded start poses per noise x lambda setting) with its runs split by seed into
    chunks of `chunk_size` over the client's workers (None: in this process). `task` is the
    function run per chunk (run_sweep_chunk, or a wrapper of it)."""
    options = sweep_options(scene, runs, noise, lambdas, start_range, dof, blur, frames, seed)
    indices = [c["index"] for c in _native.sweep_cases(options)]
    rows = map_gather(client, task, chunks(indices, chunk_size), options, retries=retries)
    got = sorted(r["index"] for r in rows)
    if got != indices:
        raise RuntimeError(f"the sweep gathered runs {got}, expected {indices}")
    report = _native.sweep_report(options, rows)
    return SweepReport(options, sorted(rows, key=lambda r: r["index"]), **report)


# ---------------------------------------------------------------- the benchmark, by view

def run_eval_chunk(views: list, input: str, top_k: int, params: Optional[dict], predictor: str) -> list:
    """The rows (grasp-cli eval --json's "views" items) of `views` (items of the dataset's
    view list): the task a worker runs."""
    return _native.evaluate_views(views, input, top_k, params, predictor)


@dataclass
class EvaluationReport:
    """A gathered benchmark: evaluation (as grasp_workbench.evaluate returns), and grasp-cli
    eval's texts: table (what it prints), csv (its --csv), document (its --json, a dict)."""
    evaluation: Evaluation
    document: dict
    table: str
    csv: str


def evaluate(dataset, input: str = "rgb", top_k: int = 5, params: Optional[dict] = None,
             predictor: str = "workbench", client=None, chunk_size: int = 1, retries: int = 3,
             task: Callable = run_eval_chunk) -> EvaluationReport:
    """``grasp-cli eval DATASET`` (the grasp benchmark on a Jacquard-format dataset) with its
    views split into chunks of `chunk_size` over the client's workers (None: in this
    process), gathered in the dataset's order."""
    dataset = os.fspath(dataset)
    views = _native.jacquard_views(dataset)
    _native.evaluate_views([], input, top_k, params, predictor)  # the options' errors, here
    rows = map_gather(client, task, chunks(views, chunk_size), input, top_k, params, predictor,
                      retries=retries)
    names = [r["view"] for r in rows]
    if names != [v["name"] for v in views]:
        raise RuntimeError(f"the evaluation gathered {len(rows)} rows for {len(views)} views")
    report = _native.evaluation_report(dataset, rows, input, top_k, params, predictor)
    return EvaluationReport(Evaluation.from_dict(report["document"]), **report)
