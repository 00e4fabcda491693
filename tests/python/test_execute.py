"""grasp_workbench.execute (the planar grasp-execution simulator) against grasp-cli execute."""
import dataclasses
import pickle

import pytest

import grasp_workbench as gw
from conftest import SAMPLE_IMAGES
from test_search import approx_equal

IMAGE = next(p for p in SAMPLE_IMAGES if p.name == "horse.png")


def as_json(execution):
    """The Execution as the CLI's document: its fields, absent optional keys dropped."""
    d = dataclasses.asdict(execution)
    return {k: v for k, v in d.items() if v is not None or k == "file"}


@pytest.mark.parametrize("cli_args, kwargs", [
    ([], {}),
    (["--samples", "12", "--seed", "4"], {"samples": 12, "seed": 4}),
    (["--grasp", "3", "--friction", "0.3", "--trace"], {"grasp": 3, "friction": 0.3, "trace": True}),
    (["--grasp-center", "150,170", "--grasp-angle", "80", "--opening", "120"],
     {"center": (150, 170), "angle_deg": 80, "opening_px": 120}),
    (["--gripper", "GRIPPER", "--param", "execution_step_px=0.25"],
     {"gripper": "GRIPPER", "params": {"execution_step_px": 0.25}}),
], ids=["selected", "robust", "candidate-trace", "given", "gripper"])
def test_the_execution_is_grasp_cli_executes(cli, source_dir, cli_args, kwargs):
    gripper = str(source_dir / "samples" / "grippers" / "single_image_px.json")
    cli_args = [gripper if a == "GRIPPER" else a for a in cli_args]
    kwargs = {k: (gripper if v == "GRIPPER" else v) for k, v in kwargs.items()}
    want = cli.json("execute", IMAGE, *cli_args, "--json", "-")
    got = gw.execute(IMAGE, **kwargs)
    assert got.outcome in ("holds", "slips", "blocked", "misses")
    assert approx_equal(as_json(got), want)
    assert ("success_probability" in want) == ("samples" in kwargs)
    assert ("trace" in want) == kwargs.get("trace", False)


def test_an_array_and_a_perception_execute_as_the_file():
    image = gw.read_image(IMAGE)
    a, b = gw.execute(IMAGE, samples=5), gw.execute(image, samples=5)
    c = gw.execute(gw.perceive(image), samples=5)
    assert a.file == str(IMAGE) and b.file is None and c.file is None
    assert dataclasses.replace(a, file=None) == b == c
    with pytest.raises(ValueError, match="perception parameter"):
        gw.execute(gw.perceive(image), {"threshold_method": "otsu"})


def test_bad_input_raises_the_clis_message(cli):
    for cli_args, kwargs in [
        (["--friction", "-2"], {"friction": -2}),
        (["--grasp", "9999"], {"grasp": 9999}),
        (["--grasp-center", "1,2"], {"center": (1, 2)}),
        (["--opening", "-4"], {"opening_px": -4}),
        (["--grasp", "1", "--grasp-center", "1,2", "--grasp-angle", "3"], {"grasp": 1, "center": (1, 2),
                                                                          "angle_deg": 3}),
    ]:
        r = cli("execute", IMAGE, *cli_args, check=False)
        assert r.returncode == 2, cli_args
        with pytest.raises(ValueError) as e:
            gw.execute(IMAGE, **kwargs)
        # the CLI's message, without the pointer to its --help
        want = r.stderr.strip().removeprefix("grasp-cli execute: ").removesuffix(" (see grasp-cli execute --help)")
        assert str(e.value) == want, cli_args
    with pytest.raises(OSError, match="nowhere.png") as e:
        gw.execute("/nowhere.png")
    assert e.value.filename == "/nowhere.png"
    with pytest.raises(OSError, match="nowhere.json"):
        gw.execute(IMAGE, gripper="/nowhere.json")


def test_an_execution_pickles():
    r = gw.execute(IMAGE, samples=3, trace=True)
    assert pickle.loads(pickle.dumps(r)) == r
    assert r.contacts and isinstance(r.contacts[0], gw.ExecutionContact)
