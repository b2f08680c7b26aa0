#!/usr/bin/env bash
# Renders the pictures of docs/src/10_pbr.md into docs/images/ with a built chapter 10:
#   scripts/doc_images_10.sh [BUILD_DIR]   (default build/ci)
# Panels are put side by side with numpy and matplotlib from Debian (python3-matplotlib).
set -euo pipefail
root=$(cd "$(dirname "$0")/.." && pwd)
build=${1:-$root/build/ci}
ch=$build/bin/10_pbr
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
out=$root/docs/images
r() { "$ch" --headless --validation strict "$@" >/dev/null; }
r --size 960x540 --output "$out/10_pbr.png"
r --size 960x540 --scene "$build/assets/scenes/environment.json" --output "$out/10_environment.png"
for v in diffuse specular D G F normal; do r --size 480x270 --show "$v" --tonemap reinhard --output "$tmp/show_$v.png"; done
r --size 480x160 --scene "$root/tests/data/scenes/furnace.json" --tonemap none --output "$out/10_furnace.png"
for b in ours guide; do
    r --size 321x181 --scene "$build/assets/scenes/hard/mirror_highlight.json" --brdf "$b" --tonemap reinhard --output "$tmp/mirror_$b.png"
    r --size 321x181 --scene "$build/assets/scenes/hard/sun_fp16.json" --brdf "$b" --output "$tmp/sun_$b.png"
done
/usr/bin/python3 - "$tmp" "$out" <<'PY'
import sys
import matplotlib.image as mpimg
import numpy as np
tmp, out = sys.argv[1], sys.argv[2]
load = lambda name: mpimg.imread(f"{tmp}/{name}.png")[..., :3]
def grid(rows, path, gap=4):
    padded = [np.concatenate([np.pad(load(n), ((0, 0), (0, gap if i < len(r) - 1 else 0), (0, 0)), constant_values=1)
                              for i, n in enumerate(r)], axis=1) for r in rows]
    mpimg.imsave(path, np.concatenate([np.pad(p, ((0, gap), (0, 0), (0, 0)), constant_values=1) for p in padded])[:-gap])
grid([["show_diffuse", "show_specular"], ["show_D", "show_G"], ["show_F", "show_normal"]], f"{out}/10_terms.png")
# The centre of the mirror, enlarged 8x, so that the single non-finite pixel shows.
def crop(name):
    img = load(name)
    c = img[90 - 10:90 + 11, 160 - 10:160 + 11]
    return np.kron(c, np.ones((8, 8, 1)))
mpimg.imsave(f"{out}/10_guards.png", np.concatenate([crop("mirror_ours"), np.ones((168, 4, 3)), crop("mirror_guide"),
                                                    np.ones((168, 4, 3)), load("sun_ours")[6:174, 80:248],
                                                    np.ones((168, 4, 3)), load("sun_guide")[6:174, 80:248]], axis=1))
PY
echo "wrote docs/images/10_*.png"
