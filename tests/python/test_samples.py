"""The scripts of samples/python run as a user runs them (a child python3, the build's module
on PYTHONPATH): the tour draws its three figures, the Dask scripts print what grasp-cli sweep
and grasp-cli eval print, on their default LocalCluster and on a scheduler given by address."""
import os
import subprocess
import sys

import pytest

import grasp_workbench as gw
from conftest import require_module
from synthetic_jacquard import make_dataset

require_module("matplotlib", "python3-matplotlib")
require_module("distributed", "python3-distributed")
from grasp_workbench import distributed as gwd  # noqa: E402
from test_distributed import untimed_csv, untimed_table  # noqa: E402

PNG = b"\x89PNG"


def run_script(source_dir, name, *args):
    r = subprocess.run([sys.executable, str(source_dir / "samples" / "python" / name), *map(str, args)],
                       capture_output=True, text=True, timeout=400, env=dict(os.environ, MPLBACKEND="Agg"))
    assert r.returncode == 0, f"{name}: exit {r.returncode}\n{r.stdout}\n{r.stderr}"
    return r


@pytest.fixture(scope="module")
def scheduler():
    """The address of a 2-worker LocalCluster's scheduler, as a remote one would be given."""
    with gwd.connect(n_workers=2) as client:
        client.wait_for_workers(2, timeout=120)
        yield client.scheduler.address


def test_the_tour_searches_and_draws_its_three_figures(source_dir, tmp_path):
    r = run_script(source_dir, "tour.py", tmp_path, "--frames", 20, "--lambdas", "0.6,1.2")
    for name in ("grasps", "curvature", "servo_lambda"):
        assert (tmp_path / f"{name}.png").read_bytes()[:4] == PNG, name
    best = gw.search(source_dir / "samples" / "images" / "horse.png").selected_grasp
    assert f"selected: p1 {best.p1} p2 {best.p2} quality {best.quality:.3f}" in r.stdout, r.stdout
    assert sum(line.startswith("lambda ") for line in r.stdout.splitlines()) == 2, r.stdout


SWEEP = ["--runs", 2, "--noise", "0,2", "--lambda", "1.5", "--frames", 30, "--seed", 7]


def test_distributed_sweep_prints_grasp_cli_sweeps_table_and_csv(cli, source_dir, scheduler, tmp_path):
    scene = source_dir / "samples" / "scenes" / "default.json"
    want = cli("sweep", scene, *SWEEP, "--csv", "-").stdout
    local_cluster = run_script(source_dir, "distributed_sweep.py", scene, *SWEEP, "--csv", "-")
    assert local_cluster.stdout == want
    csv_file, png = tmp_path / "runs.csv", tmp_path / "sweep.png"
    remote = run_script(source_dir, "distributed_sweep.py", scene, *SWEEP, "--scheduler", scheduler,
                        "--csv", csv_file, "--png", png)
    assert remote.stdout + csv_file.read_text() == want
    assert png.read_bytes()[:4] == PNG


def test_distributed_eval_prints_grasp_cli_evals_table_and_csv(cli, source_dir, scheduler, tmp_path):
    dataset = make_dataset(tmp_path / "jacquard", objects=2, views=3)
    want_csv = tmp_path / "cli.csv"
    want = cli("eval", dataset, "--quiet", "--csv", want_csv).stdout
    got_csv, png = tmp_path / "script.csv", tmp_path / "eval.png"
    local_cluster = run_script(source_dir, "distributed_eval.py", dataset, "--csv", got_csv, "--png", png)
    assert untimed_table(local_cluster.stdout) == untimed_table(want)
    assert untimed_csv(got_csv.read_text()) == untimed_csv(want_csv.read_text())
    assert png.read_bytes()[:4] == PNG
    remote = run_script(source_dir, "distributed_eval.py", dataset, "--scheduler", scheduler, "--chunk", 2)
    assert untimed_table(remote.stdout) == untimed_table(want)
    bad = subprocess.run([sys.executable, str(source_dir / "samples" / "python" / "distributed_eval.py"),
                          str(tmp_path / "nowhere"), "--local"], capture_output=True, text=True, timeout=120)
    assert bad.returncode == 1 and "distributed_eval: " in bad.stderr and "nowhere" in bad.stderr, bad.stderr
