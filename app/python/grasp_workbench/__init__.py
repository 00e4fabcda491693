"""Grasp Workbench from Python: perception, grasp search, quality map, tracking, the grasp
benchmark, visual servoing (Recatala 2003) and the grasp-execution simulator, on the code
paths of grasp-cli. grasp_workbench.distributed runs the benchmark and the servo sweep on
Dask.

Images are NumPy uint8 arrays, 8-bit gray (H, W) or BGR (H, W, 3) as OpenCV orders them,
shared without a copy when each row's pixels are contiguous. Parameters are a dict
{name: value} with grasp-cli's names (``parameters()`` lists them with their defaults);
a bad value raises ValueError with the CLI's message, an unreadable file OSError naming
it. Results are typed dataclasses (grasp_workbench.results) named as the CLI's JSON keys,
picklable. Every call releases the GIL; long calls (track, evaluate, servo, execute and the
sweep's runs) stop on Ctrl-C with KeyboardInterrupt (tests/python/test_threads.py,
test_interrupt.py). read_image and quality_map hand OpenCV's buffers to NumPy without a copy.
"""
from __future__ import annotations

import os
from typing import Optional, Union

import numpy as np

from . import _native
from .results import (Evaluation, EvaluationSummary, Execution, ExecutionContact, FailedCriterion, FrameRecord,
                      Grasp, Perception, QualityMapResult, QualityTerms, Rectangle, SearchResult, ServoResult,
                      TrackFrame, ViewEvaluation)

__version__: str = _native.__version__
InputError = _native.InputError  # an OSError: a file could not be read or written

__all__ = [
    "__version__", "read_image", "parameters", "data_dir", "perceive", "search", "quality_map", "track",
    "evaluate", "servo", "execute", "Perception", "SearchResult", "Grasp", "FailedCriterion", "QualityTerms",
    "Rectangle", "QualityMapResult", "TrackFrame", "ViewEvaluation", "EvaluationSummary", "Evaluation",
    "FrameRecord", "ServoResult", "Execution", "ExecutionContact", "InputError",
]

Image = Union[np.ndarray, str, os.PathLike]


def _image(image):
    return os.fspath(image) if isinstance(image, (str, os.PathLike)) else image


def read_image(path: Union[str, os.PathLike], gray: bool = False) -> np.ndarray:
    """The image file as grasp-cli reads it (PNG, JPEG, PGM, GIF, ...): as stored, or 8-bit gray."""
    return _native.read_image(os.fspath(path), gray)


def parameters(kind: str = "search") -> dict:
    """{name: default} of the parameters of "search" (perception 4.2 + grasp search 5.2, also
    quality_map and evaluate), "track" (+ tracking 5.4), "servo" (the whole task) or
    "execute" (perception + grasp search + the execution simulator)."""
    return _native.parameters(kind)


def data_dir() -> str:
    """The folder holding samples/ and resources/ (installed or the build tree's)."""
    return _native.data_dir()


def perceive(image: Image, params: Optional[dict] = None) -> Perception:
    """Primary visual perception (thesis 4.2) of an image array or file."""
    doc, native = _native.perceive(_image(image), params)
    return Perception(**doc, _native=native)


def search(image_or_perception: Union[Image, Perception], params: Optional[dict] = None) -> SearchResult:
    """Perception + grasp search (thesis 5.2), as ``grasp-cli search --json``. Given a
    Perception, its perception parameters are kept and `params` may change the search's."""
    x = image_or_perception
    native = x._native if isinstance(x, Perception) else _image(x)
    return SearchResult.from_dict(_native.search(native, params))


def quality_map(image: Image, params: Optional[dict] = None, max_samples: int = 300,
                cell_px: int = 2) -> QualityMapResult:
    """The quality of every pair of contour points (``grasp-cli qualitymap``), gray input."""
    return QualityMapResult.from_dict(_native.quality_map(_image(image), params, max_samples, cell_px))


def track(sequence_dir: Union[str, os.PathLike], method: str = "moments", params: Optional[dict] = None,
          frames: Optional[int] = None, stereo: bool = False) -> list:
    """Grasp tracking along a sequence folder or a scene (``grasp-cli track``): one TrackFrame
    per frame. method: moments, bspline, homography-first or homography-previous."""
    rows = _native.track(os.fspath(sequence_dir), method, params, -1 if frames is None else frames, stereo)
    return [TrackFrame.from_dict(r) for r in rows]


def evaluate(dataset_dir: Union[str, os.PathLike], input: str = "rgb", top_k: int = 5,
             params: Optional[dict] = None, predictor: str = "workbench", jobs: int = 0) -> Evaluation:
    """The grasp benchmark on a Jacquard-format dataset (``grasp-cli eval --json``)."""
    return Evaluation.from_dict(_native.evaluate(os.fspath(dataset_dir), input, top_k, params, predictor, jobs))


def servo(scene_path: Union[str, os.PathLike], dof: Optional[int] = None, frames: int = 1500,
          seed: Optional[int] = None, params: Optional[dict] = None,
          lambda_per_s: Optional[float] = None) -> ServoResult:
    """The closed loop on a simulated scene (``grasp-cli servo``), one FrameRecord per frame.
    seed replaces the scene's sensor-noise seed; dof 4 or 6."""
    if seed is not None and seed < 0:
        raise ValueError("seed must be >= 0")
    if lambda_per_s is not None:  # as grasp-cli servo --lambda: the parameter lambda_per_s
        params = dict(params or {}, lambda_per_s=lambda_per_s)
    return ServoResult.from_dict(_native.servo(os.fspath(scene_path), "" if dof is None else str(dof), frames,
                                               -1 if seed is None else seed, params))


def execute(image_or_perception: Union[Image, Perception], params: Optional[dict] = None, *,
            grasp: Optional[int] = None, center: Optional[tuple] = None, angle_deg: Optional[float] = None,
            opening_px: Optional[float] = None, friction: Optional[float] = None, samples: Optional[int] = None,
            seed: Optional[int] = None, gripper: Union[str, os.PathLike, None] = None,
            px_per_mm: Optional[float] = None, trace: bool = False) -> Execution:
    """Perception, grasp search, then the planar execution simulator closes the gripper on a
    grasp (``grasp-cli execute --json``): the search's candidate `grasp` (default: the
    selected one) or the grasp centred at `center` (u, v) px closing at `angle_deg` (deg from
    +u towards +v). opening_px: the pre-grasp opening (default: contact distance + 2
    clearance_px); friction, samples, seed: the parameters friction_mu, robust_samples,
    robust_seed (as the CLI's --friction, --samples, --seed); gripper: a gripper profile file
    (samples/grippers/*.json), px_per_mm its image scale when it is in mm. Given a Perception,
    it is not perceived again. The CLI's checks and messages: ValueError, OSError."""
    params = dict(params or {})
    for name, value in (("friction_mu", friction), ("robust_samples", samples), ("robust_seed", seed)):
        if value is not None:
            params[name] = value
    x = image_or_perception
    native = x._native if isinstance(x, Perception) else _image(x)
    doc = _native.execute(native, params, -1 if grasp is None else grasp, center, angle_deg, opening_px,
                          "" if gripper is None else os.fspath(gripper), 0.0 if px_per_mm is None else px_per_mm,
                          trace)
    return Execution.from_dict(doc)
