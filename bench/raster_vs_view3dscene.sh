#!/usr/bin/env bash
# Frames per second of lumo's real-time renderer against view3dscene (Castle Game Engine 7.0,
# Debian 12) on the same scenes, in one run, measured the same way: a 1280x720 window on one
# Xvfb server (Mesa llvmpipe), frames per wall-clock second while it redraws continuously.
#  - view3dscene: ../shared/peers/v3d_fps_interactive.sh reads the FPS view3dscene writes into
#    its caption about once a second (the median of 10 readings after 6 s of settling).
#  - lumo: raster_passes SCENE --window 10 (HDR frame with lighting per pixel, tone map drawn
#    into the window, swap; no vsync), after 5 warm-up frames, twice: with lumo's default 16x
#    anisotropic texture filtering, and with --anisotropy 1, trilinear only, as view3dscene
#    filters textures (Castle Game Engine applies anisotropy only where an X3D
#    TextureProperties node asks for it; these scenes have none).
# Prints one line per scene and filtering, with the ratio lumo / view3dscene (> 1: lumo draws
# more frames).
#   bench/raster_vs_view3dscene.sh BUILD_BIN_DIR [SCENE...]
# Default scenes: the corpus's cubes_mesh_large.wrl (4096 cubes) and lights.x3dv (point, spot
# and directional lights). view3dscene redraws continuously only in EXAMINE navigation, which
# both scenes use; a scene in WALK or FLY reads "no FPS numbers".
set -euo pipefail
bin=${1:?usage: bench/raster_vs_view3dscene.sh BUILD_BIN_DIR [SCENE...]}
shift
here=$(cd "$(dirname "$0")" && pwd)
corpus=${LUMO_CORPUS:-$here/../../shared/corpus}
peers=${LUMO_PEERS:-$here/../../shared/peers}
for tool in view3dscene Xvfb xwininfo; do
    command -v "$tool" > /dev/null || {
        echo "raster_vs_view3dscene: $tool not installed (scripts/install-deps --bench)" >&2
        exit 1
    }
done
[ -x "$peers/v3d_fps_interactive.sh" ] || {
    echo "raster_vs_view3dscene: $peers/v3d_fps_interactive.sh not found (set LUMO_PEERS)" >&2
    exit 1
}
if [ $# -eq 0 ]; then
    set -- "$corpus/vrml/castle-engine-demo-models/lights_materials/cubes_mesh_large.wrl" \
        "$corpus/vrml/castle-engine-demo-models/lights_materials/lights.x3dv"
fi
work=$(mktemp -d)
Xvfb -displayfd 3 -screen 0 1600x900x24 -nolisten tcp 3> "$work/display" 2> /dev/null &
xvfb=$!
trap 'kill $xvfb 2> /dev/null; rm -rf "$work"' EXIT
for _ in $(seq 50); do [ -s "$work/display" ] && break; sleep 0.1; done
display=:$(cat "$work/display")
echo "raster_vs_view3dscene: Xvfb $display, $(nproc) CPUs, load: $(cut -d' ' -f1-3 /proc/loadavg)"
for scene in "$@"; do
    # view3dscene logs to $XDG_CONFIG_HOME/view3dscene/, not into the user's folder.
    v3d=$(XDG_CONFIG_HOME=$work/config "$peers/v3d_fps_interactive.sh" "$display" "$xvfb" "$scene")
    echo "view3dscene: $v3d"
    v3d_fps=$(sed -n 's/.*real FPS median \([0-9.]*\).*/\1/p' <<< "$v3d")
    for anisotropy in 16 1; do
        ours=$(DISPLAY=$display "$bin/raster_passes" "$scene" --window 10 --anisotropy $anisotropy)
        echo "lumo:        $ours"
        lumo_fps=$(sed -n 's/.* = \([0-9.]*\) frames\/s.*/\1/p' <<< "$ours")
        if [ -n "$v3d_fps" ] && [ -n "$lumo_fps" ]; then
            awk -v a="$lumo_fps" -v b="$v3d_fps" -v s="$(basename "$scene")" -v f="$anisotropy" \
                'BEGIN { printf "%s (lumo %sx anisotropy): lumo %.2f frames/s, view3dscene %.2f: ratio lumo/view3dscene %.2f\n", s, f, a, b, a / b }'
        fi
    done
done
echo "raster_vs_view3dscene: load after: $(cut -d' ' -f1-3 /proc/loadavg)"
