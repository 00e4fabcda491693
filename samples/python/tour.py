#!/usr/bin/env python3
"""A tour of the grasp_workbench Python module, notebook style (each step a cell).

Loads a sample image, searches its grasps (thesis 5.2), draws the contour with every
candidate and the selected grasp, plots the curvature function along the contour with the
curvature threshold alpha, then runs the closed loop of chapter 6 on the default scene for
a few gains lambda and plots the image-point error against time (thesis fig. 6.9 style).

    python3 samples/python/tour.py OUT_DIR [--image IMAGE] [--scene SCENE] [--frames N]

Writes OUT_DIR/grasps.png, curvature.png and servo_lambda.png (matplotlib, Agg backend: no
display needed). From a build tree: PYTHONPATH=build/app/python; installed: nothing to set.
"""
import argparse
import os
import sys

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
import numpy as np  # noqa: E402

import grasp_workbench as gw  # noqa: E402

# %% Arguments: where to write, which image and scene (the installed or build tree's samples).
samples = os.path.join(gw.data_dir(), "samples")
parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
parser.add_argument("out_dir")
parser.add_argument("--image", default=os.path.join(samples, "images", "horse.png"))
parser.add_argument("--scene", default=os.path.join(samples, "scenes", "default.json"))
parser.add_argument("--frames", type=int, default=250, help="servo frames per gain")
parser.add_argument("--lambdas", default="0.15,0.3,0.6,1.2", help="gains lambda, 1/s")
args = parser.parse_args()
os.makedirs(args.out_dir, exist_ok=True)

# %% Search: the image as NumPy (BGR or gray), one call, typed result (the CLI's JSON names).
image = gw.read_image(args.image)
result = gw.search(image)
best = result.selected_grasp
print(f"{args.image}: {result.status}, {result.grasps_total} candidates, "
      f"{sum(g.stable for g in result.grasps)} stable")
if best is None:
    sys.exit(f"no grasp: {result.message}")
print(f"selected: p1 {best.p1} p2 {best.p2} quality {best.quality:.3f} "
      f"alpha {best.alpha} beta {best.beta} gamma {best.gamma:.2f} px")

# %% Draw the contours, every candidate (grey: stable, orange: failed) and the selected grasp.
fig, ax = plt.subplots(figsize=(7, 6))
rgb = image[..., ::-1] if image.ndim == 3 else image
ax.imshow(rgb, cmap="gray" if image.ndim == 2 else None)
for c in result.contours_px:
    closed = np.vstack([c, c[:1]])
    ax.plot(closed[:, 0], closed[:, 1], color="tab:blue", lw=1)
for g in result.grasps:
    ax.plot([g.p1[0], g.p2[0]], [g.p1[1], g.p2[1]], lw=0.8, alpha=0.6,
            color="0.6" if g.stable else "tab:orange")
ax.plot([best.p1[0], best.p2[0]], [best.p1[1], best.p2[1]], color="red", lw=2.5, label="selected grasp")
ax.scatter([best.p1[0], best.p2[0]], [best.p1[1], best.p2[1]], color="red", zorder=3)
r = best.rectangle
ax.set_title(f"{os.path.basename(args.image)}: {result.grasps_total} candidates, selected quality "
             f"{best.quality:.3f}\nrectangle {r.opening_px:.0f} x {r.jaw_px:.0f} px at {r.angle_deg:.1f} deg")
ax.legend(loc="lower right")
ax.set_axis_off()
fig.tight_layout()
fig.savefig(os.path.join(args.out_dir, "grasps.png"), dpi=90)

# %% Curvature function along the contour of the first grasp point (180 deg = flat), the
#    threshold alpha (table 5.2) and where the selected grasp's points lie.
contour = best.location["p1"]["contour"]
curv = result.curvature_deg[contour]
alpha = result.parameters["alpha_deg"]
fig, ax = plt.subplots(figsize=(8, 3.5))
ax.plot(curv, lw=1, label="curvature function")
ax.axhline(alpha, color="tab:green", ls="--", label=f"alpha = {alpha:g} deg")
for key, colour in (("p1", "red"), ("p2", "darkred")):
    loc = best.location[key]
    if loc["contour"] == contour:
        ax.axvline(loc["point"], color=colour, lw=1.5, label=f"{key} (point {loc['point']})")
ax.set_xlabel("contour point index")
ax.set_ylabel("deg")
ax.set_title(f"curvature ({result.parameters['curvature_function']}) on contour {contour}")
ax.legend(loc="lower left", fontsize=8)
fig.tight_layout()
fig.savefig(os.path.join(args.out_dir, "curvature.png"), dpi=90)

# %% Closed loop for a few gains: the max image-point error |p - p*| (px) against time.
lambdas = [float(x) for x in args.lambdas.split(",")]
fig, ax = plt.subplots(figsize=(8, 4))
for lam in lambdas:
    run = gw.servo(args.scene, frames=args.frames, seed=1, lambda_per_s=lam)
    t = [rec.time_s for rec in run.records]
    e = [rec.pixel_error_px for rec in run.records]
    ax.semilogy(t, e, label=f"lambda {lam:g} 1/s: {run.state} after {run.frames} frames")
    print(f"lambda {lam:g}: {run.state} after {run.frames} frames, final error {run.pixel_error_px:.2f} px"
          + (f" ({run.reason}: {run.reason_text})" if run.reason else ""))
ax.set_xlabel("time (s)")
ax.set_ylabel("max image-point error (px)")
ax.set_title(f"visual servoing on {os.path.basename(args.scene)}, {run.dof} d.o.f.")
ax.grid(True, which="both", alpha=0.3)
ax.legend(fontsize=8)
fig.tight_layout()
fig.savefig(os.path.join(args.out_dir, "servo_lambda.png"), dpi=90)
print("wrote", ", ".join(os.path.join(args.out_dir, f) for f in ("grasps.png", "curvature.png", "servo_lambda.png")))
