#!/usr/bin/env bash
# The default method against the four baselines on maps that no choice in lightrig was made on:
# the HDRIs of the npm package @pmndrs/assets 1.7.0 (CC0, "a selection of Polyhaven HDRIs",
# base64 in hdri/NAME.exr.js) that ../shared/hdri does not hold. Each map is compared twice:
# on the metric's own 4000 occlusion cases and on 262144 cases of seed 99, the expected error
# to about 1%. Prints a Markdown table; README.md ("Maps we have not seen") holds its figures.
#
#   bash tests/benches/unseen_maps.sh [DIR]      (DIR defaults to target/unseen; ~10 min)
set -euo pipefail
cd "$(dirname "$0")/../.."
out=${1:-target/unseen}
mkdir -p "$out/maps"

if [ ! -f "$out/pmndrs-assets-1.7.0.tgz" ]; then
    (cd "$out" && npm pack --silent @pmndrs/assets@1.7.0 > /dev/null)
fi
tar -xzf "$out/pmndrs-assets-1.7.0.tgz" -C "$out" package/hdri
python3 - "$out" <<'EOF'
import base64, pathlib, re, sys
out = pathlib.Path(sys.argv[1])
shared = {p.name for p in pathlib.Path("../shared/hdri").glob("pmndrs-assets_*.exr")}
for js in sorted((out / "package/hdri").glob("*.exr.js")):
    name = "pmndrs-assets_" + js.name[: -len(".exr.js")] + ".exr"
    if name in shared:
        continue
    data = re.search(r"base64,([A-Za-z0-9+/=]+)", js.read_text()).group(1)
    (out / "maps" / name).write_bytes(base64.b64decode(data))
EOF

cargo build --release --quiet
for map in "$out"/maps/*.exr; do
    name=$(basename "$map" .exr)
    echo "comparing $name" >&2
    ./target/release/lightrig -q compare "$map" -o "$out/$name/published"
    ./target/release/lightrig -q compare "$map" --occlusion-cases 262144 --occlusion-seed 99 -o "$out/$name/held-out"
done

python3 - "$out" <<'EOF'
import json, pathlib, sys
out = pathlib.Path(sys.argv[1])
def rows(path):
    return {(r["method"], r["lights_requested"]): r["metrics"] for r in json.loads(path.read_text())["rows"]}
print("| map | N | occlusion %: default, best baseline (held out) | ratio | unshadowed %: default, best baseline |")
print("|---|---|---|---|---|")
ratios, unshadowed_ratios = [], []
for run in sorted(p for p in out.iterdir() if (p / "held-out").is_dir()):
    published, held = rows(run / "published/report.json"), rows(run / "held-out/report.json")
    for n in sorted({n for _, n in held}):
        baselines = [m for m, k in held if k == n and m != "sis"]
        best = min(baselines, key=lambda m: held[(m, n)]["occlusion"])
        best_unshadowed = min(baselines, key=lambda m: held[(m, n)]["unshadowed"])
        ours, theirs = held[("sis", n)], held[(best, n)]
        ratio = ours["occlusion"] / theirs["occlusion"]
        unshadowed_ratio = ours["unshadowed"] / held[(best_unshadowed, n)]["unshadowed"]
        ratios.append(ratio)
        unshadowed_ratios.append(unshadowed_ratio)
        print(f"| {run.name.removeprefix('pmndrs-assets_')} | {n} "
              f"| {100 * published[('sis', n)]['occlusion']:.2f} ({100 * ours['occlusion']:.2f}), "
              f"{best} {100 * published[(best, n)]['occlusion']:.2f} ({100 * theirs['occlusion']:.2f}) "
              f"| {ratio:.2f} | {100 * ours['unshadowed']:.3f}, {best_unshadowed} "
              f"{100 * held[(best_unshadowed, n)]['unshadowed']:.3f} |")
print(f"\n{len(ratios)} cells; held-out occlusion of the default / the best baseline's: "
      f"{min(ratios):.2f}–{max(ratios):.2f} (mean {sum(ratios) / len(ratios):.2f}); "
      f"unshadowed against the best baseline's: {min(unshadowed_ratios):.2f}–{max(unshadowed_ratios):.2f}")
EOF
