"""Typed, picklable results of grasp_workbench.

One dataclass per JSON object that grasp-cli writes (app/cli/grasp_json.hpp,
result_json.hpp, track_run.hpp, core/pipeline/frame_csv.hpp), its fields named as the
JSON keys, so a script reads ``result.grasps[0].quality_terms.torque`` where a shell
pipeline reads ``.grasps[0].quality_terms.torque`` with jq. Pixels are (u, v) pairs,
u right, v down; angles in degrees. Building a record from a document with a key it does
not declare (or without one it needs) raises TypeError: the tests catch a drift from
the CLI's JSON that way.
"""
from __future__ import annotations

import csv
import io
from dataclasses import dataclass, field, fields, make_dataclass
from typing import Any, Optional

import numpy as np

from . import _native

__all__ = [
    "FailedCriterion", "QualityTerms", "Rectangle", "Grasp", "Perception", "SearchResult",
    "QualityMapResult", "TrackFrame", "ViewEvaluation", "EvaluationSummary", "Evaluation",
    "FrameRecord", "ServoResult", "ExecutionContact", "Execution",
]


def _record(cls, doc: dict, **convert):
    """cls(**doc) with the values of `convert`'s keys passed through their functions."""
    names = {f.name for f in fields(cls) if not f.name.startswith("_")}
    unknown = set(doc) - names
    if unknown:
        raise TypeError(f"{cls.__name__}: keys not declared: {sorted(unknown)}")
    values = {k: (convert[k](v) if k in convert and v is not None else v) for k, v in doc.items()}
    return cls(**values)


def _grasps(items):
    return [Grasp.from_dict(g) for g in items]


@dataclass(frozen=True)
class FailedCriterion:
    """A stability criterion a grasp fails (thesis table 5.1) and by how much."""
    criterion: str
    value: Optional[float]
    threshold: Optional[float]
    excess: Optional[float]


@dataclass(frozen=True)
class QualityTerms:
    """The terms of the grasp quality (grasp/grasp_quality.hpp), each in [0, 1]."""
    alpha: Optional[float]
    beta: Optional[float]
    gamma: Optional[float]
    opening: Optional[float]
    torque: Optional[float]
    jaw: Optional[float]
    range: Optional[float]
    ends: Optional[float]
    gap: Optional[float]


@dataclass(frozen=True)
class Rectangle:
    """The grasp rectangle (grasp/grasp_rectangle.hpp): centre [u, v] px, angle, opening, jaw."""
    center: list
    angle_deg: Optional[float]
    opening_px: Optional[float]
    jaw_px: Optional[float]


@dataclass(frozen=True)
class Grasp:
    """A candidate grasp: points p1, p2 [u, v] px, alpha (curvature at each point, deg), beta
    (angle between normal and grasp line, deg), gamma (centroid distance to the line, px),
    opening (px), quality, the failed criteria with their reasons, where the points lie on the
    contours and the rectangle."""
    p1: list
    p2: list
    type: str
    alpha: list
    beta: list
    gamma: Optional[float]
    opening: Optional[float]
    quality: Optional[float]
    failed_criteria: int
    failed: list
    reasons: str
    normals: list
    location: dict
    rrp: dict
    relative: dict
    regions: list
    quality_terms: QualityTerms
    rectangle: Rectangle
    refinement: Optional[dict] = None
    """How the search's exact branch-and-bound ended on this pair: {"pruned": bool, "reason": str}."""

    @property
    def stable(self) -> bool:
        """No stability criterion failed."""
        return self.failed_criteria == 0

    @classmethod
    def from_dict(cls, d: dict) -> "Grasp":
        return _record(cls, d, failed=lambda v: [FailedCriterion(**c) for c in v],
                       quality_terms=lambda v: QualityTerms(**v), rectangle=lambda v: Rectangle(**v))


@dataclass(eq=False)
class Perception:
    """Primary visual perception of one image (thesis 4.2): the perception keys of
    ``grasp-cli search --json``, the binary mask (uint8, 255 = object class) and the selected
    object's contours (float64 N x 2 arrays of [u, v] px). Pass it to search() to search
    without perceiving again."""
    image: dict
    threshold: dict
    segmentation: dict
    objects: int
    selected_object: Optional[dict]
    perception_status: str
    status: str
    message: str
    mask: np.ndarray
    contours_px: list
    _native: Any = field(default=None, repr=False)


@dataclass(eq=False)
class SearchResult:
    """``grasp-cli search --json`` of one image (thesis 4.2 + 5.2), plus the curvature
    function of each contour of the selected object (deg, 180 = flat, index-aligned with
    contours_px)."""
    image: dict
    threshold: dict
    segmentation: dict
    objects: int
    selected_object: Optional[dict]
    regions: list
    pairs: list
    grasps: list
    grasps_total: int
    selected: Optional[int]
    status: str
    perception_status: str
    grasp_status: str
    message: str
    file: Optional[str]
    parameters: dict
    time_us: float
    curvature_deg: list
    contours_px: list

    @property
    def selected_grasp(self) -> Optional[Grasp]:
        return None if self.selected is None else self.grasps[self.selected]

    @classmethod
    def from_dict(cls, d: dict) -> "SearchResult":
        return _record(cls, d, grasps=_grasps)


@dataclass(eq=False)
class QualityMapResult:
    """``grasp-cli qualitymap --json``: the quality of every pair of sampled contour points,
    the exhaustive optimum and the search's choice; quality is the samples x samples matrix
    (NaN on the diagonal), map_image the heat map (BGR)."""
    step: int
    samples: int
    admissible_points: int
    pairs_evaluated: int
    blocks: list
    sampled_pairs_by_label: dict
    optimum: Optional[Grasp]
    search: dict
    quality_ratio: Optional[float]
    exhaustive_ms: float
    search_ms: float
    time_ratio: Optional[float]
    file: Optional[str]
    quality: np.ndarray
    map_image: np.ndarray
    search_miss: Optional[dict] = None
    search_finds_optimum: Optional[bool] = None
    """The search's choice is the exhaustive optimum (equal quality to 1e-12)."""

    @classmethod
    def from_dict(cls, d: dict) -> "QualityMapResult":
        def search(s):
            return dict(s, selected=None if s["selected"] is None else Grasp.from_dict(s["selected"]))
        return _record(cls, d, optimum=Grasp.from_dict, search=search)


@dataclass(frozen=True)
class ExecutionContact:
    """A contact between a jaw (1 or 2) and the object at the end of the closing: the point
    [u, v] px, the object's outward unit normal there, on a pad face or at a pad's end."""
    jaw: int
    point: list
    normal: list
    on_pad_face: bool


@dataclass(frozen=True)
class Execution:
    """``grasp-cli execute --json``: the planar execution simulator (core/execution) closing
    the gripper on a grasp. outcome holds | slips | blocked | misses; rotation_deg and
    translation_px the object's pose change; epsilon the Ferrari-Canny quality of the final
    contacts; with samples > 0 success_probability and robust {samples, seed, holds,
    by_outcome}; blocked_by only when blocked; trace (with trace=True) every step."""
    grasp: dict
    gripper: dict
    mu: float
    outcome: str
    message: str
    rotation_deg: float
    translation_px: list
    contacts: list
    first_touch: list
    final_opening_px: float
    epsilon: float
    steps: int
    file: Optional[str]
    blocked_by: Optional[str] = None
    success_probability: Optional[float] = None
    robust: Optional[dict] = None
    trace: Optional[list] = None

    @classmethod
    def from_dict(cls, d: dict) -> "Execution":
        return _record(cls, d, contacts=lambda v: [ExecutionContact(**c) for c in v])


@dataclass(frozen=True)
class TrackFrame:
    """One frame of ``grasp-cli track --json`` (thesis 5.4, algorithm 5.2)."""
    frame: int
    status: str
    message: str
    searched: bool
    window_entry: int
    left: Optional[Grasp]
    right: Optional[Grasp] = None
    right_status: Optional[str] = None
    right_message: Optional[str] = None

    @classmethod
    def from_dict(cls, d: dict) -> "TrackFrame":
        return _record(cls, d, left=Grasp.from_dict, right=Grasp.from_dict)


@dataclass(frozen=True)
class ViewEvaluation:
    """One view of ``grasp-cli eval --json``: success at top-1 / top-k (rectangle metric)."""
    view: str
    success_top1: bool
    success_topk: bool
    iou: float
    angle_error_deg: float
    segmentation_iou: Optional[float]
    time_ms: float
    predictions: int
    status: str
    message: str
    top: list

    @classmethod
    def from_dict(cls, d: dict) -> "ViewEvaluation":
        return _record(cls, d, top=lambda v: [Rectangle(**r) for r in v])


@dataclass(frozen=True)
class EvaluationSummary:
    views: int
    success_top1: int
    success_topk: int
    rate_top1: float
    rate_topk: float
    mean_iou: float
    failed_views: int
    mean_segmentation_iou: Optional[float]
    min_segmentation_iou: Optional[float]
    median_time_ms: float


@dataclass(frozen=True)
class Evaluation:
    """``grasp-cli eval --json``: the rows and the summary."""
    dataset: str
    format: str
    input: str
    predictor: str
    top_k: int
    summary: EvaluationSummary
    parameters: dict
    views: list

    @classmethod
    def from_dict(cls, d: dict) -> "Evaluation":
        return _record(cls, d, summary=lambda v: EvaluationSummary(**v),
                       views=lambda v: [ViewEvaluation.from_dict(r) for r in v])


def _csv_value(text: str):
    try:
        return float(text)
    except ValueError:
        return text


#: One row of ``grasp-cli servo --csv`` (core/pipeline/frame_csv.hpp): its columns as fields,
#: numbers as float (NaN where the CSV has nan), text as str ("" where the CSV is empty).
FrameRecord = make_dataclass(
    "FrameRecord", [(name, Any) for name in _native.frame_csv_header().strip().split(",")],
    frozen=True)
FrameRecord.__module__ = __name__  # pickled by reference: grasp_workbench.results.FrameRecord


def frame_records(text: str) -> list:
    rows = csv.reader(io.StringIO(text))
    header = next(rows)
    names = [f.name for f in fields(FrameRecord)]
    if header != names:
        raise TypeError(f"FrameRecord: CSV columns {header} are not the declared {names}")
    return [FrameRecord(*[_csv_value(v) for v in row]) for row in rows]


@dataclass(eq=False)
class ServoResult:
    """The closed loop of ``grasp-cli servo`` (thesis ch. 6) on a simulated scene: the summary
    the CLI prints and one FrameRecord per frame."""
    scene: str
    scene_name: str
    dof: str
    lambda_per_s: float
    frames: int
    grasp_searches: int
    state: str
    converged: bool
    reason: Optional[str]
    reason_text: str
    pixel_error_px: float
    error_norm: float
    position_error_m: Optional[float]
    yaw_error_deg: Optional[float]
    records: list

    @classmethod
    def from_dict(cls, d: dict) -> "ServoResult":
        d = dict(d)
        records = frame_records(d.pop("csv"))
        return _record(cls, dict(d, records=records))
