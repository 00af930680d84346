#!/usr/bin/env bash
# Whole process: `lumo hdr convert a.hdr b.exr` against `oiiotool a.hdr -o b.exr` (both write
# 32-bit float, ZIP compression), timed by hyperfine.
set -euo pipefail
bin=$1
corpus=$2
largest=$(ls -S "$corpus"/hdr/*.hdr | head -n 1)
out=$(mktemp -d)
trap 'rm -rf "$out"' EXIT
echo "== convert $(basename "$largest") to EXR: lumo vs oiiotool"
hyperfine --warmup 2 --runs 15 --export-json "$out/times.json" \
    -n lumo "$bin/lumo hdr convert $largest $out/lumo.exr" \
    -n oiiotool "oiiotool $largest -o $out/oiio.exr"
python3 - "$out/times.json" <<'PY'
import json, sys
r = {x["command"]: x for x in json.load(open(sys.argv[1]))["results"]}
print(f"median s: lumo {r['lumo']['median']:.4f}, oiiotool {r['oiiotool']['median']:.4f}; "
      f"oiiotool / lumo: {r['oiiotool']['median'] / r['lumo']['median']:.2f}x")
PY
"$bin/lumo" compare "$out/lumo.exr" "$out/oiio.exr" | head -n 3
