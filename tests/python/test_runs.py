"""grasp_workbench.track / servo / evaluate against grasp-cli, seeds."""
import csv
import io
import math
import pickle

import pytest

import grasp_workbench as gw


def same_number(a, b):
    if isinstance(a, float) and isinstance(b, float) and math.isnan(a) and math.isnan(b):
        return True
    return a == b


@pytest.fixture(scope="module")
def scene(source_dir):
    return source_dir / "samples" / "scenes" / "default.json"


def test_tracking_a_scene_is_grasp_cli_tracks(cli, scene):
    want = cli.json("track", scene, "--frames", 4, "--json", "-")
    got = gw.track(scene, frames=4)
    assert [f.status for f in got] == [w["status"] for w in want]
    assert [f.searched for f in got] == [w["searched"] for w in want]
    assert [f.left.p1 if f.left else None for f in got] == [w["left"]["p1"] if w["left"] else None for w in want]
    with pytest.raises(ValueError, match="--method expects moments"):
        gw.track(scene, method="teleport")
    assert pickle.loads(pickle.dumps(got)) == got


def test_the_servo_records_are_grasp_cli_servos_csv(cli, scene):
    text = cli("servo", scene, "--frames", 25, "--csv", "-").stdout
    rows = list(csv.reader(io.StringIO(text[text.index("time_s"):])))
    header, rows = rows[0], [r for r in rows[1:] if len(r) == len(rows[0])][:25]
    got = gw.servo(scene, frames=25)
    assert got.frames == 25 == len(got.records)
    for rec, row in zip(got.records, rows):
        for name, text_value in zip(header, row):
            try:
                want = float(text_value)
            except ValueError:
                want = text_value
            value = getattr(rec, name)
            if name == "total_ms":
                continue  # wall time
            assert same_number(value, want), (name, value, want)


def test_the_servo_is_reproducible_from_its_seed(scene):
    a, b = gw.servo(scene, frames=15, seed=11), gw.servo(scene, frames=15, seed=11)
    c = gw.servo(scene, frames=15, seed=12)
    key = lambda r: [(x.x1l, x.y1l, x.vx_mps) for x in r.records]  # noqa: E731
    assert key(a) == key(b)
    assert key(a) != key(c)
    assert pickle.loads(pickle.dumps(a)).records == a.records


def test_a_servo_lambda_out_of_range_raises_the_clis_message(cli, scene):
    r = cli("servo", scene, "--frames", 2, "--lambda", -1, check=False)
    assert r.returncode == 2
    with pytest.raises(ValueError) as e:
        gw.servo(scene, frames=2, lambda_per_s=-1)
    assert str(e.value) == r.stderr.strip().removeprefix("grasp-cli servo: ")
    with pytest.raises(OSError, match="nowhere.json"):
        gw.servo("/nowhere.json", frames=2)


def test_the_benchmark_is_grasp_cli_evals(cli, shared_data):
    dataset = shared_data / "jacquard_dev"
    if not dataset.is_dir():
        pytest.skip("no jacquard_dev")
    want = cli.json("eval", dataset, "--json", "-", "--jobs", 2, "--quiet")
    got = gw.evaluate(dataset, jobs=2)
    assert got.summary.views == want["summary"]["views"] > 0
    assert got.summary.success_top1 == want["summary"]["success_top1"]
    assert [v.view for v in got.views] == [v["view"] for v in want["views"]]
    assert [v.success_topk for v in got.views] == [v["success_topk"] for v in want["views"]]
    assert [v.iou for v in got.views] == pytest.approx([v["iou"] for v in want["views"]], rel=1e-12)
