#!/usr/bin/env python3
"""Plots a closed-loop run as thesis figs. 6.8-6.10 (python3-matplotlib).

Usage: cmake/scripts/plot-servo.py SERVO.csv RENDER_DIR OUT_PREFIX
  SERVO.csv   grasp-cli servo SCENE --csv SERVO.csv (core/pipeline/frame_csv.hpp columns;
              grasp points in normalised image coordinates x = (u - u0) / f_u)
  RENDER_DIR  grasp-cli render SCENE --frames 1 --out RENDER_DIR (first stereo frame, calibration)
Writes OUT_PREFIX_initial_view.png (fig. 6.8: the first frame with the grasp points and their
targets), OUT_PREFIX_velocity.png (fig. 6.9: the velocity screw) and OUT_PREFIX_grasp_points.png
(fig. 6.10: the grasp points' image coordinates against their targets).
"""
import csv
import json
import sys

import matplotlib

matplotlib.use("Agg")
import matplotlib.image as mpimg  # noqa: E402
import matplotlib.pyplot as plt  # noqa: E402

SIDES = (("l", "left"), ("r", "right"))


def read_rows(path):
    with open(path, newline="") as f:
        return list(csv.DictReader(f))


def to_px(calib, side, x, y):
    k = calib[side]["intrinsics"]
    fu = k["f_m"] * k["ku"] / k["du_m"]
    fv = k["f_m"] * k["kv"] / k["dv_m"]
    return x * fu + k["u0_px"], y * fv + k["v0_px"]


def series(rows, key):
    return [float(r[key]) if r[key] not in ("", "nan") else float("nan") for r in rows]


def initial_view(rows, render_dir, calib, out):
    fig, axes = plt.subplots(1, 2, figsize=(11, 4.4))
    first = rows[0]
    for ax, (s, side) in zip(axes, SIDES):
        ax.imshow(mpimg.imread(f"{render_dir}/{side}/000000.png"), cmap="gray")
        for i, colour in ((1, "tab:red"), (2, "tab:blue")):
            u, v = to_px(calib, side, float(first[f"x{i}{s}"]), float(first[f"y{i}{s}"]))
            us, vs = to_px(calib, side, float(first[f"x{i}{s}_star"]), float(first[f"y{i}{s}_star"]))
            ax.plot(u, v, "o", color=colour, ms=7, label=f"p{i}")
            ax.plot(us, vs, "s", mfc="none", color=colour, ms=9, mew=2, label=f"p{i}* (target)")
            ax.plot([u, us], [v, vs], "--", color=colour, lw=1)
        ax.set_title(f"{side} image, frame 0")
        ax.set_xlabel("u (px)")
        ax.set_ylabel("v (px)")
    axes[0].legend(loc="lower left", fontsize=8)
    fig.tight_layout()
    fig.savefig(out, dpi=110)


def velocity(rows, out):
    t = series(rows, "time_s")
    fig, (ax1, ax2) = plt.subplots(2, 1, figsize=(8, 5.5), sharex=True)
    for key, label in (("vx_mps", "$V_x$"), ("vy_mps", "$V_y$"), ("vz_mps", "$V_z$")):
        ax1.plot(t, series(rows, key), label=label)
    ax1.set_ylabel("linear velocity (m/s)")
    ax1.legend()
    ax1.grid(alpha=0.3)
    ax2.plot(t, series(rows, "wz_radps"), color="tab:purple", label=r"$\omega_z$")
    ax2.set_ylabel("angular velocity (rad/s)")
    ax2.set_xlabel("time (s)")
    ax2.legend()
    ax2.grid(alpha=0.3)
    fig.suptitle("Velocity screw of the gripper (end-effector frame)")
    fig.tight_layout()
    fig.savefig(out, dpi=110)


def grasp_points(rows, calib, out):
    t = series(rows, "time_s")
    fig, axes = plt.subplots(2, 2, figsize=(10, 6), sharex=True)
    for col, (s, side) in enumerate(SIDES):
        for i, colour in ((1, "tab:red"), (2, "tab:blue")):
            xs, ys = series(rows, f"x{i}{s}"), series(rows, f"y{i}{s}")
            xt, yt = series(rows, f"x{i}{s}_star"), series(rows, f"y{i}{s}_star")
            px = [to_px(calib, side, x, y) for x, y in zip(xs, ys)]
            pt = [to_px(calib, side, x, y) for x, y in zip(xt, yt)]
            for row, (k, name) in enumerate(((0, "u"), (1, "v"))):
                ax = axes[row][col]
                ax.plot(t, [p[k] for p in px], color=colour, label=f"p{i}")
                ax.plot(t, [p[k] for p in pt], "--", color=colour, label=f"p{i}*")
                ax.set_ylabel(f"{name} (px)")
                ax.grid(alpha=0.3)
        axes[0][col].set_title(f"{side} image")
        axes[1][col].set_xlabel("time (s)")
    axes[0][0].legend(fontsize=8)
    fig.suptitle("Grasp points (solid) and their targets (dashed)")
    fig.tight_layout()
    fig.savefig(out, dpi=110)


def main():
    if len(sys.argv) != 4:
        sys.exit(__doc__)
    rows = read_rows(sys.argv[1])
    with open(f"{sys.argv[2]}/calibration.json") as f:
        calib = json.load(f)
    prefix = sys.argv[3]
    initial_view(rows, sys.argv[2], calib, f"{prefix}_initial_view.png")
    velocity(rows, f"{prefix}_velocity.png")
    grasp_points(rows, calib, f"{prefix}_grasp_points.png")


if __name__ == "__main__":
    main()
