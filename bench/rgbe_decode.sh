#!/usr/bin/env bash
# RGBE decode throughput of lumo, stb_image and OpenImageIO on the corpus's largest .hdr,
# single-threaded, and the ratios lumo/peer.
set -euo pipefail
bin=$1
corpus=$2
largest=$(ls -S "$corpus"/hdr/*.hdr | head -n 1)
echo "== RGBE decode: $(basename "$largest") ($(stat -c %s "$largest") bytes)"
json=$(mktemp)
trap 'rm -f "$json"' EXIT
"$bin/bench_rgbe_decode" "$largest" --benchmark_repetitions=5 \
    --benchmark_report_aggregates_only=true --benchmark_out="$json" --benchmark_out_format=json
python3 - "$json" <<'PY'
import json, sys
runs = {b["run_name"].split("/")[1]: b for b in json.load(open(sys.argv[1]))["benchmarks"]
        if b.get("aggregate_name") == "median"}
lumo = runs["lumo"]["MB/s"]
print(f"median MB/s: " + ", ".join(f"{k} {v['MB/s']:.0f}" for k, v in runs.items()))
for peer in ("stb_image", "openimageio"):
    if peer in runs:
        print(f"lumo / {peer}: {lumo / runs[peer]['MB/s']:.2f}x")
PY
