"""grasp_workbench.distributed on a 2-worker Dask LocalCluster: the same tables and CSV as
grasp-cli sweep / grasp-cli eval and the single-process run, also when a worker dies mid-run
or a task fails once."""
import dataclasses
import functools
import os
import re
import sys

import pytest

import grasp_workbench as gw
from conftest import require_module
from grasp_workbench import distributed as gwd
from synthetic_jacquard import make_dataset

distributed = require_module("distributed", "python3-distributed")
import cloudpickle  # noqa: E402  (a dependency of distributed)

# The fault-injecting tasks below are defined here: ship them to the workers by value.
cloudpickle.register_pickle_by_value(sys.modules[__name__])

SWEEP = dict(runs=2, noise=(0, 2), lambdas=(1.5,), frames=30, seed=7)


@pytest.fixture(scope="module")
def client():
    with gwd.connect(n_workers=2, threads_per_worker=1) as c:
        c.wait_for_workers(2, timeout=120)
        yield c


@pytest.fixture(scope="module")
def scene(source_dir):
    return source_dir / "samples" / "scenes" / "default.json"


@pytest.fixture(scope="module")
def dataset(tmp_path_factory):
    return make_dataset(tmp_path_factory.mktemp("jacquard"), objects=2, views=3)


def untimed_rows(rows):
    return [{k: v for k, v in (r if isinstance(r, dict) else dataclasses.asdict(r)).items() if k != "time_ms"}
            for r in rows]


def untimed_csv(text):
    """grasp-cli eval --csv without its time_ms column (a wall time)."""
    return [line.split(",")[:6] + line.split(",")[7:] for line in text.splitlines()]


def untimed_table(text):
    """grasp-cli eval's table without the time_ms column and the median time."""
    out = []
    for line in text.splitlines():
        if line.startswith("summary:"):
            out.append(re.sub(r"median [0-9.]+ ms/view", "", line))
        else:
            fields = line.split()
            out.append(fields[:6] + fields[7:])
    return out


def kill_worker_once(views, *args, marker, victim):
    """run_eval_chunk, but the first task holding view `victim` kills its worker process."""
    if any(v["name"] == victim for v in views) and not os.path.exists(marker):
        open(marker, "w").close()
        os._exit(1)
    return gwd.run_eval_chunk(views, *args)


def fail_once(indices, options, marker):
    """run_sweep_chunk, but the first task raises (Dask retries it: client.map(retries=))."""
    if not os.path.exists(marker):
        open(marker, "w").close()
        raise RuntimeError("injected failure")
    return gwd.run_sweep_chunk(indices, options)


def cli_sweep_args(scene):
    o = SWEEP
    return ["sweep", scene, "--runs", o["runs"], "--noise", ",".join(map(str, o["noise"])), "--lambda",
            ",".join(map(str, o["lambdas"])), "--frames", o["frames"], "--seed", o["seed"], "--csv", "-"]


def test_a_sweep_on_two_workers_prints_grasp_cli_sweeps_table_and_csv(cli, client, scene):
    want = cli(*cli_sweep_args(scene)).stdout
    local = gwd.sweep(scene, **SWEEP)
    spread = gwd.sweep(scene, **SWEEP, client=client)
    assert local.text() + local.csv == want
    assert spread.runs == local.runs and spread.table == local.table and spread.csv == local.csv
    assert [r["seed"] for r in spread.runs] == list(range(7, 7 + 4))
    # glibc's dynamic mmap threshold is left on in the workers (connect() drops Dask's setting)
    assert set(client.run(lambda: os.environ.get("MALLOC_TRIM_THRESHOLD_")).values()) == {None}


def test_a_failed_sweep_task_is_retried(client, scene, tmp_path):
    local = gwd.sweep(scene, **SWEEP)
    task = functools.partial(fail_once, marker=str(tmp_path / "failed"))
    spread = gwd.sweep(scene, **SWEEP, client=client, chunk_size=2, task=task)
    assert (tmp_path / "failed").exists()
    assert spread.csv == local.csv and spread.table == local.table


def test_an_evaluation_on_two_workers_is_grasp_cli_evals(cli, client, dataset, tmp_path):
    csv_file = tmp_path / "eval.csv"
    table = cli("eval", dataset, "--quiet", "--csv", csv_file).stdout
    local = gwd.evaluate(dataset)
    spread = gwd.evaluate(dataset, client=client, chunk_size=2)
    assert local.evaluation.summary.views == 6
    assert untimed_table(spread.table) == untimed_table(local.table) == untimed_table(table)
    assert untimed_csv(spread.csv) == untimed_csv(local.csv) == untimed_csv(csv_file.read_text())
    assert untimed_rows(spread.evaluation.views) == untimed_rows(local.evaluation.views) == \
        untimed_rows(gw.evaluate(dataset).views)
    assert local.evaluation.summary.success_top1 >= 1  # the synthetic views are graspable


def test_a_worker_killed_mid_run_loses_no_view(client, dataset, tmp_path):
    local = gwd.evaluate(dataset)
    views = gw._native.jacquard_views(str(dataset))
    pids_before = set(client.run(os.getpid).values())
    marker = tmp_path / "killed"
    task = functools.partial(kill_worker_once, marker=str(marker), victim=views[3]["name"])
    spread = gwd.evaluate(dataset, client=client, task=task)
    assert marker.exists(), "no task killed its worker"
    client.wait_for_workers(2, timeout=120)
    assert set(client.run(os.getpid).values()) != pids_before, "no worker was replaced"
    assert [v.view for v in spread.evaluation.views] == [v["name"] for v in views]
    assert untimed_rows(spread.evaluation.views) == untimed_rows(local.evaluation.views)
    assert untimed_csv(spread.csv) == untimed_csv(local.csv)


def test_bad_options_raise_the_clis_message(cli, scene, dataset):
    for cli_args, kwargs in [(["--runs", "0"], {"runs": 0}), (["--lambda", "-1"], {"lambdas": (-1,)}),
                             (["--dof", "5"], {"dof": 5})]:
        r = cli("sweep", scene, *cli_args, check=False)
        assert r.returncode == 2
        with pytest.raises(ValueError) as e:
            gwd.sweep(scene, **kwargs)
        want = r.stderr.strip().removeprefix("grasp-cli sweep: ").removesuffix(" (see grasp-cli sweep --help)")
        assert str(e.value) == want, cli_args
    with pytest.raises(OSError, match="nowhere.json"):
        gwd.sweep("/nowhere.json")
    with pytest.raises(ValueError, match="--top-k"):
        gwd.evaluate(dataset, top_k=0)
    with pytest.raises(OSError, match="nowhere"):
        gwd.evaluate("/nowhere")


def test_one_jacquard_object_on_two_workers_is_grasp_cli_evals(cli, client, shared_data, tmp_path):
    folder = shared_data / "jacquard_dev" / "ffe702c059d0fe5e6617a7fd9720002b"
    if not folder.is_dir():
        pytest.skip(f"no {folder}")
    csv_file = tmp_path / "eval.csv"
    table = cli("eval", folder, "--quiet", "--csv", csv_file).stdout
    spread = gwd.evaluate(folder, client=client)
    assert untimed_table(spread.table) == untimed_table(table)
    assert untimed_csv(spread.csv) == untimed_csv(csv_file.read_text())
