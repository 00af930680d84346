#!/usr/bin/env bash
# Whole process: grace_probe.hdr (angular map, 1000x1000) to a 512x256 lat-long, lumo against
# pfstools (`pfsin | pfspanoramic angular+polar | pfsout`), timed by hyperfine; then each output's
# log-luminance correlation with HDR Shop's own conversion, grace_latlong_512x256.hdr.
set -euo pipefail
bin=$1
corpus=$2
probe=$corpus/hdr/grace_probe.hdr
reference=$corpus/hdr/grace_latlong_512x256.hdr
out=$(mktemp -d)
trap 'rm -rf "$out"' EXIT
echo "== grace_probe.hdr angular -> 512x256 lat-long: lumo vs pfspanoramic"
pfs="pfsin $probe | pfspanoramic angular+polar -w 512 -h 256 | pfsout $out/pfs.hdr"
pfs_interp="pfsin $probe | pfspanoramic angular+polar -w 512 -h 256 --interpolate --oversample 4 \
| pfsout $out/pfs_interp.hdr"
hyperfine --warmup 2 --runs 10 --export-json "$out/times.json" \
    -n lumo "$bin/lumo hdr project $probe $out/lumo.hdr --to latlong --size 512" \
    -n "lumo --samples 1" "$bin/lumo hdr project $probe $out/lumo1.hdr --to latlong --size 512 --samples 1" \
    -n pfspanoramic "$pfs" \
    -n "pfspanoramic --interpolate --oversample 4" "$pfs_interp"
/usr/bin/python3 - "$out/times.json" <<'PY'
import json, sys
r = {x["command"]: x["median"] for x in json.load(open(sys.argv[1]))["results"]}
for mine in ("lumo", "lumo --samples 1"):
    print(f"median s: {mine} {r[mine]:.4f}; " +
          "; ".join(f"{name} {t:.4f} ({t / r[mine]:.2f}x)" for name, t in r.items()
                    if not name.startswith("lumo")))
PY
for f in lumo lumo1 pfs pfs_interp; do
    corr=$("$bin/lumo" compare "$out/$f.hdr" "$reference" --json |
        /usr/bin/python3 -c 'import json,sys; print(json.load(sys.stdin)["log_luminance_correlation"])')
    echo "$f: log-luminance correlation with HDR Shop's lat-long: $corr"
done
