#!/usr/bin/env bash
# Accuracy of the automatic B-spline setup (thesis 4.4.2) on the shipped scenes
# (first left frame rendered by grasp-cli render) and on MPEG-7 silhouettes.
# Usage: cmake/scripts/bspline-accuracy.sh BUILD_DIR [MPEG7_DIR] [STRIDE] [ACCURACIES]
#   prints: contour  accuracy_asked  contour_points  achieved_px  control_points  iterations  stop_reason  time_ms
#   then, per accuracy, how many MPEG-7 files met it. STRIDE: every STRIDE-th file (default 25).
set -euo pipefail
build="$1"
mpeg7="${2:-}"
stride="${3:-25}"
accuracies="${4:-2 1}"
cli="$build/app/cli/grasp-cli"
tmp="$(mktemp -d)"
trap 'rm -rf "$tmp"' EXIT
fit() {  # fit FILE NAME E
  "$cli" bspline "$1" --accuracy "$3" --json - | python3 -c '
import json, sys
j = json.load(sys.stdin)
print("%s %s %d %.2f %d %d %s %.0f" % (sys.argv[1], sys.argv[2], j["n_points"], j["achieved_accuracy_px"],
      len(j["control_points"]), j["iterations"], j["stop_reason"].replace(" ", "_"), j["time_ms"]))' "$2" "$3"
}
here="$(dirname "$0")/../.."
for scene in "$here"/samples/scenes/*.json; do
  name="$(basename "$scene" .json)"
  "$cli" render "$scene" --frames 1 --out "$tmp/$name" > /dev/null
  for e in $accuracies; do fit "$tmp/$name/left/000000.png" "$name" "$e"; done
done
[ -n "$mpeg7" ] || exit 0
files=$(ls "$mpeg7"/*.gif | sort | awk -v s="$stride" 'NR % s == 1')
for e in $accuracies; do
  for f in $files; do fit "$f" "$(basename "$f" .gif)" "$e"; done | tee "$tmp/m$e"
  echo "MPEG-7 at $e px: $(grep -c ' converged ' "$tmp/m$e") / $(wc -l < "$tmp/m$e") met"
done
