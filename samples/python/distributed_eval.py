#!/usr/bin/env python3
"""The grasp benchmark (grasp-cli eval) on Dask, split by view.

Evaluates every view of a Jacquard-format dataset (perception + grasp search, scored with
the rectangle metric: top-1 / top-k success, IoU, angle error), one task per chunk of views,
on the Dask scheduler given by --scheduler or on a LocalCluster of --workers processes, and
prints the table grasp-cli eval prints; --csv and --json write its --csv and --json, --png
plots the per-view IoU and the success per object. Same rows as `grasp-cli eval DATASET`
but for the wall times (time_ms).

    python3 samples/python/distributed_eval.py DATASET [--input rgb|mask] [--top-k K]
        [--predictor workbench|naive] [--param NAME=VALUE ...]
        [--scheduler tcp://HOST:8786 | --workers N] [--chunk N] [--csv FILE|-] [--json FILE|-] [--png FILE]

From a build tree: PYTHONPATH=build/app/python (the workers inherit it); installed: nothing.
"""
import argparse
import json

from grasp_workbench import distributed as gwd


def param(text):
    name, sep, value = text.partition("=")
    if not sep or not name:
        raise argparse.ArgumentTypeError(f"--param expects NAME=VALUE, got '{text}'")
    return name, value


def plot(path, ev):
    """Per view the IoU of the first-ranked rectangle (green: top-1 success); per object the
    top-1 and top-k successes."""
    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
    views = ev.views
    fig, (a, b) = plt.subplots(1, 2, figsize=(12, 4.2), gridspec_kw={"width_ratios": [2, 1]})
    a.bar(range(len(views)), [v.iou for v in views],
          color=["tab:green" if v.success_top1 else "tab:red" for v in views])
    a.axhline(0.25, color="k", ls="--", lw=1, label="IoU threshold 0.25")
    a.set(xlabel="view (dataset order)", ylabel="IoU of the first-ranked grasp", ylim=(0, 1),
          title=f"{ev.summary.views} views: top-1 {ev.summary.success_top1}, "
                f"top-{ev.top_k} {ev.summary.success_topk} (green: top-1 success)")
    a.legend()
    objects = {}
    for v in views:
        o = objects.setdefault(v.view.split("_", 1)[-1][:8], [0, 0, 0])
        o[0] += 1
        o[1] += v.success_top1
        o[2] += v.success_topk
    names = list(objects)
    x = range(len(names))
    b.bar([i - 0.2 for i in x], [objects[n][1] for n in names], 0.4, label="top-1")
    b.bar([i + 0.2 for i in x], [objects[n][2] for n in names], 0.4, label=f"top-{ev.top_k}")
    b.plot(list(x), [objects[n][0] for n in names], "k_", ms=20, label="views")
    b.set_xticks(list(x), names, rotation=30)
    b.set(ylabel="successful views", title="per object", ylim=(0, 1.35 * max(o[0] for o in objects.values())))
    b.legend(loc="upper center", ncol=3)
    for ax in (a, b):
        ax.grid(alpha=0.3, axis="y")
    fig.tight_layout()
    fig.savefig(path, dpi=100)
    plt.close(fig)


def main():
    p = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    p.add_argument("dataset")
    p.add_argument("--input", default="rgb", choices=["rgb", "mask"])
    p.add_argument("--top-k", type=int, default=5)
    p.add_argument("--predictor", default="workbench", choices=["workbench", "naive"])
    p.add_argument("--param", type=param, action="append", default=[], metavar="NAME=VALUE")
    gwd.add_cluster_arguments(p, "views")
    p.add_argument("--csv", help="one CSV row per view to FILE (- for stdout)")
    p.add_argument("--json", help="rows + summary as JSON to FILE (- for stdout)")
    p.add_argument("--png", help="the plots to FILE (PNG)")
    a = p.parse_args()
    kw = dict(input=a.input, top_k=a.top_k, params=dict(a.param) or None, predictor=a.predictor,
              chunk_size=a.chunk)
    report = gwd.run_from_arguments(a, lambda client: gwd.evaluate(a.dataset, client=client, **kw),
                                    "distributed_eval")
    if a.json != "-":
        print(report.table, end="")
    if a.json:
        gwd.write_output(a.json, json.dumps(report.document, indent=2) + "\n")
    if a.csv:
        gwd.write_output(a.csv, report.csv)
    if a.png:
        plot(a.png, report.evaluation)


if __name__ == "__main__":
    main()
