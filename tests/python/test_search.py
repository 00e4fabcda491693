"""grasp_workbench.search / perceive / quality_map against grasp-cli on the sample images."""
import pickle

import numpy as np
import pytest

import grasp_workbench as gw
from conftest import SAMPLE_IMAGES

assert len(SAMPLE_IMAGES) >= 4, SAMPLE_IMAGES


def approx_equal(a, b):
    """Equal JSON-like values, floats to 1e-9 relative (both sides print the same doubles)."""
    if isinstance(a, float) or isinstance(b, float):
        return a == pytest.approx(b, rel=1e-9, abs=1e-12)
    if isinstance(a, (list, tuple)):
        return len(a) == len(b) and all(approx_equal(x, y) for x, y in zip(a, b))
    if isinstance(a, dict):
        return a.keys() == b.keys() and all(approx_equal(a[k], b[k]) for k in a)
    return a == b


@pytest.mark.parametrize("image", SAMPLE_IMAGES, ids=lambda p: p.name)
def test_the_selected_grasp_is_grasp_cli_searchs(cli, image):
    want = cli.json("search", image, "--json", "-")
    got = gw.search(image)
    assert got.status == want["status"] and got.grasp_status == want["grasp_status"]
    assert got.selected == want["selected"]
    assert got.grasps_total == want["grasps_total"]
    if want["selected"] is None:
        assert got.selected_grasp is None
        return
    w = want["grasps"][want["selected"]]
    g = got.selected_grasp
    for key in w:  # every key of the CLI's grasp, with its value
        value = getattr(g, key)
        if key in ("quality_terms", "rectangle"):
            value = vars(value)
        elif key == "failed":
            value = [vars(c) for c in value]
        assert approx_equal(value, w[key]), key
    assert approx_equal(got.parameters, want["parameters"])


def write_pgm(path, gray):
    """An 8-bit binary PGM (P5) of a 2-D uint8 array."""
    with open(path, "wb") as f:
        f.write(b"P5\n%d %d\n255\n" % (gray.shape[1], gray.shape[0]))
        f.write(np.ascontiguousarray(gray, np.uint8).tobytes())


def test_a_photo_above_the_working_resolution_is_refined_as_grasp_clis(cli, tmp_path):
    # 2400 x 1600 px = 3.84 MP: perceived at the working resolution (about 1 MP), the grasp
    # points refined on the full image by both.
    h, w = 1600, 2400
    yy, xx = np.mgrid[0:h, 0:w].astype(np.float64)
    c, s = np.cos(np.radians(20)), np.sin(np.radians(20))
    u, v = (xx - 1150) * c + (yy - 820) * s, -(xx - 1150) * s + (yy - 820) * c
    gray = np.where((u / 700) ** 2 + (v / 380) ** 2 <= 1, 50.0, 205.0)
    gray += np.random.default_rng(3).normal(0, 4, gray.shape)
    path = tmp_path / "photo.pgm"
    write_pgm(path, np.clip(gray, 0, 255).astype(np.uint8))
    want = cli.json("search", path, "--json", "-")
    got = gw.search(path)
    assert 0 < want["image"]["working_scale"] < 1
    assert "refined at full resolution" in want["message"], want["message"]
    assert got.message == want["message"]
    assert got.selected == want["selected"] is not None
    w = want["grasps"][want["selected"]]
    assert approx_equal(list(got.selected_grasp.p1), w["p1"])
    assert approx_equal(list(got.selected_grasp.p2), w["p2"])
    assert got.selected_grasp.quality == pytest.approx(w["quality"], rel=1e-9)


def test_an_array_an_array_view_and_a_file_give_the_same_search():
    path = next(p for p in SAMPLE_IMAGES if p.suffix == ".jpg")
    image = gw.read_image(path)
    assert image.dtype == np.uint8 and image.ndim == 3 and image.shape[2] == 3
    padded = np.zeros((image.shape[0], image.shape[1] + 7, 3), np.uint8)
    padded[:, 3:3 + image.shape[1]] = image
    view = padded[:, 3:3 + image.shape[1]]  # rows of contiguous pixels, longer row stride: shared
    reversed_copy = np.ascontiguousarray(image[:, ::-1])[:, ::-1]  # negative strides: copied
    results = [gw.search(x) for x in (path, image, view, reversed_copy)]
    assert results[0].file == str(path) and results[1].file is None
    for r in results[1:]:
        assert r.selected == results[0].selected
        assert r.selected_grasp.p1 == results[0].selected_grasp.p1
        assert r.selected_grasp.quality == results[0].selected_grasp.quality


def test_a_perception_searched_later_equals_one_search():
    path = SAMPLE_IMAGES[0]
    per = gw.perceive(path)
    assert per.status == "ok" and per.mask.dtype == np.uint8 and per.mask.shape == gw.read_image(path).shape[:2]
    assert len(per.contours_px) == len(per.selected_object["contours"])
    for c, meta in zip(per.contours_px, per.selected_object["contours"]):
        assert c.shape == (meta["points"], 2)
    a, b = gw.search(per), gw.search(path)
    assert a.selected == b.selected and a.selected_grasp == b.selected_grasp
    assert len(a.curvature_deg) == len(a.contours_px)
    assert len(a.curvature_deg[0]) == len(a.contours_px[0]) > 0  # the outer contour
    assert all(len(k) in (0, len(c)) for k, c in zip(a.curvature_deg, a.contours_px))


def test_a_bad_parameter_raises_value_error_with_the_clis_message(cli):
    image = SAMPLE_IMAGES[0]
    r = cli(("search"), image, "--param", "alpha_deg=500", check=False)
    assert r.returncode == 2
    message = r.stderr.strip().removeprefix("grasp-cli search: ")
    with pytest.raises(ValueError) as e:
        gw.search(image, {"alpha_deg": 500})
    assert str(e.value) == message
    r = cli("search", image, "--param", "threshold_method=sideways", check=False)
    with pytest.raises(ValueError) as e:
        gw.search(image, {"threshold_method": "sideways"})
    assert str(e.value) == r.stderr.strip().removeprefix("grasp-cli search: ")
    with pytest.raises(ValueError, match="unknown parameter 'no_such_parameter'"):
        gw.perceive(image, {"no_such_parameter": 1})
    with pytest.raises(TypeError):
        gw.search(image, {"alpha_deg": [1, 2]})


def test_parameters_are_applied_as_the_clis(cli):
    image = SAMPLE_IMAGES[0]
    want = cli.json("search", image, "--json", "-", "--param", "alpha_deg=170", "--param", "use_holes=false")
    got = gw.search(image, {"alpha_deg": 170, "use_holes": False})
    assert got.parameters["alpha_deg"] == 170 and got.parameters["use_holes"] is False
    assert got.selected == want["selected"] and got.grasps_total == want["grasps_total"]
    assert set(gw.parameters()) == set(want["parameters"])


def test_an_unreadable_image_raises_os_error_naming_the_file(tmp_path):
    missing = tmp_path / "missing.png"
    with pytest.raises(OSError) as e:
        gw.search(missing)
    assert str(missing) in str(e.value) and e.value.filename == str(missing)
    assert str(e.value) == f"{missing}: file does not exist"  # the CLI's message, no "[Errno None]"
    assert isinstance(e.value, gw.InputError)
    again = pickle.loads(pickle.dumps(e.value))  # as Dask sends a worker's error
    assert str(again) == str(e.value) and again.filename == str(missing)
    junk = tmp_path / "junk.png"
    junk.write_bytes(b"not an image at all")
    with pytest.raises(OSError) as e:
        gw.read_image(junk)
    assert str(junk) in str(e.value)
    with pytest.raises(TypeError):
        gw.search(np.zeros((10, 10), np.float32))
    with pytest.raises(ValueError):
        gw.search(np.zeros((10, 10, 4), np.uint8))


def test_results_survive_pickling():
    r = gw.search(SAMPLE_IMAGES[0])
    back = pickle.loads(pickle.dumps(r))
    assert back.selected_grasp == r.selected_grasp and back.grasps == r.grasps
    assert all(np.array_equal(x, y) for x, y in zip(back.curvature_deg, r.curvature_deg))
    per = gw.perceive(SAMPLE_IMAGES[0])
    per_back = pickle.loads(pickle.dumps(per))
    assert np.array_equal(per_back.mask, per.mask)
    assert gw.search(per_back).selected_grasp == gw.search(per).selected_grasp


def test_the_quality_map_is_grasp_cli_qualitymaps(cli):
    image = next(p for p in SAMPLE_IMAGES if p.name == "horse.png")
    want = cli.json("qualitymap", image, "--json", "-", "--max-samples", 60)
    got = gw.quality_map(image, max_samples=60)
    assert got.samples == want["samples"] == got.quality.shape[0]
    assert got.pairs_evaluated == want["pairs_evaluated"]
    assert got.optimum.quality == pytest.approx(want["optimum"]["quality"], rel=1e-12)
    assert got.optimum.p1 == want["optimum"]["p1"]
    assert got.map_image.ndim == 3
    assert pickle.loads(pickle.dumps(got)).optimum == got.optimum


def test_search_of_a_perception_refuses_perception_parameters():
    per = gw.perceive(SAMPLE_IMAGES[0])
    with pytest.raises(ValueError, match="smoothing_sigma_px is a perception parameter"):
        gw.search(per, {"smoothing_sigma_px": 2.0})
    assert gw.search(per, {"alpha_deg": 170}).parameters["alpha_deg"] == 170


def data_address(a):
    return a.__array_interface__["data"][0]


def test_arrays_whose_rows_hold_contiguous_pixels_are_shared_not_copied():
    image = gw.read_image(next(p for p in SAMPLE_IMAGES if p.suffix == ".jpg"))
    gray = np.ascontiguousarray(image[..., 1])
    padded = np.zeros((image.shape[0] + 4, image.shape[1] + 7, 3), np.uint8)
    shared = {
        "BGR": image, "gray": gray, "rows of an image": image[10:-10], "columns of an image": padded[2:-2, 3:-4],
        "columns of a gray image": gray[:, 5:-5],
    }
    for name, a in shared.items():
        assert gw._native._mat_data_address(a) == data_address(a), name
    copied = {"reversed columns": image[:, ::-1], "every other column": image[:, ::2],
              "a channel of BGR": image[..., 1], "Fortran order": np.asfortranarray(gray)}
    for name, a in copied.items():
        assert gw._native._mat_data_address(a) != data_address(a), name


def test_images_come_out_without_a_copy():
    a = gw.read_image(SAMPLE_IMAGES[0])
    assert not a.flags.owndata and type(a.base).__name__ == "PyCapsule"  # OpenCV's buffer itself
    assert a.flags.writeable and a.flags.c_contiguous
    b = gw.read_image(SAMPLE_IMAGES[0])
    assert np.array_equal(a, b) and not np.shares_memory(a, b)  # each read its own buffer
    a[:] = 0  # writing to one changes nothing else
    assert b.any()
    q = gw.quality_map(next(p for p in SAMPLE_IMAGES if p.name == "horse.png"), max_samples=40)
    assert type(q.quality.base).__name__ == "PyCapsule" and q.quality.dtype == np.float32
    assert type(q.map_image.base).__name__ == "PyCapsule" and q.map_image.shape[2] == 3
