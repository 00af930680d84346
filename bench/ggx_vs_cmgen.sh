#!/usr/bin/env bash
# GGX prefiltered mip chain from 256-pixel faces: `lumo hdr convolve MAP OUT --ggx-chain --size 256`
# against Filament's `cmgen -s 256 --ibl-ld=DIR` (both their default sample counts), whole
# processes timed by hyperfine; then each level's error against a brute-force integral of the
# lobe at that level's roughness (bench/ggx_chain_error.cpp). The input is grace_probe.hdr
# turned into a 1024 x 512 HDR Shop lat-long by lumo, so both tools read the same file.
set -euo pipefail
bin=$1
corpus=$2
out=$(mktemp -d)
trap 'rm -rf "$out"' EXIT
map=$out/grace.hdr
"$bin/lumo" hdr project "$corpus/hdr/grace_probe.hdr" "$map" --to latlong --size 1024 >/dev/null
echo "== GGX chain of grace (1024x512 lat-long), 256-pixel faces: lumo vs cmgen"
hyperfine --warmup 1 --runs 3 --export-json "$out/times.json" \
    -n lumo "$bin/lumo hdr convolve $map $out/lumo.hdr --ggx-chain --size 256" \
    -n cmgen "cmgen -q -s 256 -f hdr --ibl-ld=$out/cmgen $map"
/usr/bin/python3 - "$out/times.json" <<'PY'
import json, sys
r = {x["command"]: x["median"] for x in json.load(open(sys.argv[1]))["results"]}
print(f"median s: lumo {r['lumo']:.4f}, cmgen {r['cmgen']:.4f}; "
      f"cmgen / lumo: {r['cmgen'] / r['lumo']:.2f}x")
PY
ls "$out"
"$bin/ggx_chain_error" "$map" "$out/cmgen/grace" "$out/lumo"
