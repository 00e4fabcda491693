#!/usr/bin/env bash
# Measurement: the grasp search's selected grasp against the exhaustive
# optimum over all contour-point pairs (grasp-cli qualitymap) on the MPEG-7
# silhouettes of ../shared/data/mpeg7, read as GIFs by grasp-cli and shrunk to a
# longer side <= 256 px (--max-side 256, area averaging), as tests/grasp/mpeg7_test.cpp.
# Usage: [STRIDE=k] cmake/scripts/qualitymap-mpeg7.sh [BUILD_DIR] [DATA_DIR] [EXTRA qualitymap options...]
# (STRIDE=k: every k-th file in name order; default 1 = all). Times are thread CPU times.
# Prints: shapes, shapes whose exhaustive optimum exists (a stable pair), share of
# those where the search's selection has the optimum's quality (search_finds_optimum), and
# the median / 5th-percentile of exhaustive time / search time.
set -euo pipefail
build=${1:-build}
data=${2:-../shared/data/mpeg7}
shift $(( $# > 2 ? 2 : $# )) || true
cli="$build/app/cli/grasp-cli"
[ -x "$cli" ] || { echo "no $cli (build grasp-cli first)" >&2; exit 2; }
[ -d "$data" ] || { echo "no data folder $data" >&2; exit 2; }
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
i=0
for f in "$data"/*.gif; do
  i=$((i + 1))
  [ $(( (i - 1) % ${STRIDE:-1} )) -eq 0 ] || continue
  b=$(basename "$f" .gif)
  "$cli" qualitymap "$f" --max-side 256 --max-samples 60 --json "$tmp/$b.json" "$@" >/dev/null 2>"$tmp/$b.err" ||
    echo "{\"file\": \"$b\", \"error\": true}" >"$tmp/$b.json"
done
python3 - "$tmp" <<'PY'
import glob, json, statistics, sys
rows = [json.load(open(p)) for p in sorted(glob.glob(sys.argv[1] + "/*.json"))]
errors = [r for r in rows if r.get("error")]
ok = [r for r in rows if not r.get("error")]
stable = [r for r in ok if r["optimum"] is not None]
found = [r for r in stable if r["search"]["selected"] is not None]
within = [r for r in found if r["search_finds_optimum"]]
ratios = sorted(r["time_ratio"] for r in ok if r["time_ratio"])
print(f"shapes {len(rows)} (no object / error {len(errors)}), with a stable pair (exhaustive) {len(stable)}")
print(f"search selects a stable grasp on {len(found)} of them; equal to the optimum: {len(within)} "
      f"= {100.0 * len(within) / max(1, len(stable)):.2f} %")
q = sorted(r["quality_ratio"] for r in found)
print(f"quality ratio search/optimum: median {statistics.median(q):.4f}, worst {q[-1]:.4f}")
print(f"time exhaustive/search: median {statistics.median(ratios):.0f}x, 5th percentile {ratios[len(ratios)//20]:.0f}x")
miss = sorted(((r["quality_ratio"] or 0), r["file"]) for r in found if not r["search_finds_optimum"])
nosel = [r["file"] for r in stable if r["search"]["selected"] is None]
print("misses (ratio search/optimum):", " ".join(f"{f.split('/')[-1]}:{q:.3f}" for q, f in miss[-15:]))
causes = {}
for r in stable:
    c = (r.get("search_miss") or {}).get("cause", "none")
    if c != "none": causes[c] = causes.get(c, 0) + 1
print("where the search loses the optimum:", ", ".join(f"{k} {v}" for k, v in sorted(causes.items())) or "nowhere")
print("stable pair exists but the search selects none:", len(nosel), " ".join(f.split('/')[-1] for f in nosel[:15]))
PY
