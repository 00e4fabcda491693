"""Long calls release the GIL: while one runs on a thread, another Python thread goes on
(conftest.ticks_while counts how often it got the GIL back). The probe's own check: a builtin
that holds the GIL for seconds lets the other thread tick only a few times."""
import pytest

import grasp_workbench as gw
from conftest import GIL_FREE_TICKS, ticks_while
from synthetic_jacquard import make_dataset


def test_the_probe_sees_a_call_that_holds_the_gil():
    total, ticks = ticks_while(lambda: sum(range(3 * 10**7)))  # one C call, the GIL held throughout
    assert total == 3 * 10**7 * (3 * 10**7 - 1) // 2
    assert ticks < GIL_FREE_TICKS, ticks


@pytest.fixture(scope="module")
def dataset(tmp_path_factory):
    return make_dataset(tmp_path_factory.mktemp("gil_jacquard"), objects=2, views=12, size_px=192)


@pytest.mark.parametrize("kind", ["servo", "evaluate", "track", "execute", "quality_map"])
def test_a_long_call_lets_other_threads_run(kind, source_dir, dataset):
    scene = source_dir / "samples" / "scenes" / "default.json"
    horse = source_dir / "samples" / "images" / "horse.png"
    call = {
        "servo": lambda: gw.servo(scene, frames=150),
        "evaluate": lambda: gw.evaluate(dataset, jobs=1),
        "track": lambda: gw.track(scene, frames=400),
        "execute": lambda: gw.execute(horse, samples=600),
        "quality_map": lambda: gw.quality_map(horse, max_samples=800),
    }[kind]
    result, ticks = ticks_while(call)
    assert result  # the call did its work
    assert ticks >= GIL_FREE_TICKS, f"{kind} let the other thread run {ticks} times only"
