#!/usr/bin/env python3
"""The closed loop's robustness sweep (grasp-cli sweep) on Dask, split by seed.

Runs N seeded closed loops (thesis ch. 6) per setting noise x lambda from random start poses
around the scene's start, one task per chunk of seeds, on the Dask scheduler given by
--scheduler or on a LocalCluster of --workers processes, and prints the table grasp-cli sweep
prints; --csv writes its --csv (one row per run), --png plots convergence against noise and
the frames to converge. Same seeds, same text as `grasp-cli sweep SCENE ... --seed S`.

    python3 samples/python/distributed_sweep.py SCENE [--runs N] [--noise A,B] [--lambda L,..]
        [--start-range x,y,z,yaw] [--dof 4|6] [--blur B] [--frames N] [--seed S]
        [--scheduler tcp://HOST:8786 | --workers N] [--chunk N] [--csv FILE|-] [--png FILE]

From a build tree: PYTHONPATH=build/app/python (the workers inherit it); installed: nothing.
"""
import argparse

from grasp_workbench import distributed as gwd


def numbers(text):
    return [float(x) for x in text.split(",") if x]


def plot(path, report):
    """Convergence rate against noise, one line per lambda; histogram of frames to converge."""
    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
    runs = report.runs
    lambdas = sorted({r["lambda_per_s"] for r in runs})
    fig, (a, b) = plt.subplots(1, 2, figsize=(11, 4.2))
    for lam in lambdas:
        noise = sorted({r["noise_gray"] for r in runs if r["lambda_per_s"] == lam})
        rate = [100 * sum(r["outcome"] == "converged" for r in runs if r["lambda_per_s"] == lam and
                          r["noise_gray"] == n) /
                sum(1 for r in runs if r["lambda_per_s"] == lam and r["noise_gray"] == n) for n in noise]
        a.plot(noise, rate, "o-", label=f"lambda = {lam:g} 1/s")
        frames = [r["frames"] for r in runs if r["lambda_per_s"] == lam and r["outcome"] == "converged"]
        b.hist(frames, bins=15, alpha=0.6, label=f"lambda = {lam:g} 1/s")
    a.set(xlabel="image noise sigma (gray levels)", ylabel="converged runs (%)", ylim=(-5, 105),
          title=f"{len(runs)} seeded runs, {report.options['dof']} d.o.f.")
    b.set(xlabel="frames to converge", ylabel="runs", title="converged runs")
    b.yaxis.get_major_locator().set_params(integer=True)
    for ax in (a, b):
        ax.grid(alpha=0.3)
        ax.legend()
    fig.tight_layout()
    fig.savefig(path, dpi=100)
    plt.close(fig)


def main():
    p = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    p.add_argument("scene")
    p.add_argument("--runs", type=int, default=20, help="runs per setting (default 20)")
    p.add_argument("--noise", default="0,2", help="image noise sigmas, gray levels (default 0,2)")
    p.add_argument("--lambda", dest="lambdas", default="1", help="gains, 1/s (default 1)")
    p.add_argument("--start-range", default="0.03,0.03,0.02,60", help="x_m,y_m,z_m,yaw_deg")
    p.add_argument("--dof", type=int, default=4)
    p.add_argument("--blur", type=float, default=None, help="camera blur sigma, px (default 0.7)")
    p.add_argument("--frames", type=int, default=0, help="frame budget per run (default 200 + 300/lambda)")
    p.add_argument("--seed", type=int, default=1)
    gwd.add_cluster_arguments(p, "seeds")
    p.add_argument("--csv", help="every run, one row each, to FILE (- for stdout)")
    p.add_argument("--png", help="the plots to FILE (PNG)")
    a = p.parse_args()
    kw = dict(runs=a.runs, noise=numbers(a.noise), lambdas=numbers(a.lambdas),
              start_range=numbers(a.start_range), dof=a.dof, blur=a.blur, frames=a.frames, seed=a.seed,
              chunk_size=a.chunk)
    report = gwd.run_from_arguments(a, lambda client: gwd.sweep(a.scene, client=client, **kw),
                                    "distributed_sweep")
    print(report.text(), end="")
    if a.csv:
        gwd.write_output(a.csv, report.csv)
    if a.png:
        plot(a.png, report)


if __name__ == "__main__":
    main()
