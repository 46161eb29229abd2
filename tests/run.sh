#!/usr/bin/env bash
# Sets up everything the tests need on a fresh Debian 12 machine, then runs them all:
#   rustfmt, clippy and rustdoc (warnings are errors), the locked dependencies against
#   rust-version, cargo tests (unit, pipeline, loaders, CLI, writers, hostile input, samples), a
#   bounded fuzzing run of every loader (LIGHTRIG_FUZZ_SECONDS each, default 60), and the Python
#   tests that load every output in its real consumer (gltf-validator, usd-core, POV-Ray,
#   Mitsuba, bpy) and read maps a real tool wrote (exrenvmap), and those marked oldest_blender
#   again in Blender 4.2, the oldest the add-on supports.
# Installs: povray and openexr (apt; exrenvmap makes cube maps), gltf-validator (npm, into
# target/node), three virtual environments in target/venvs (bpy==5.0.1 and bpy==4.2.23 apart
# from usd-core, as REFERENCE.md advises). An intact venv from an earlier run is reused. With
# CI=true a missing tool fails the tests instead of skipping them.
# The installs wait on the network and the disk, so they run behind the Rust steps, which keep
# both cores busy, and the Python tests wait for them.
set -euo pipefail
cd "$(dirname "$0")/.."

# Each step says when it starts, in seconds since the run began, so a slow one shows in the log.
step() { printf '\n== [%4ds] %s\n' "$SECONDS" "$*"; }

install() {
    if ! command -v povray >/dev/null 2>&1 || ! command -v exrenvmap >/dev/null 2>&1; then
        step "installing povray and openexr's tools (apt)"
        apt-get update -qq
        DEBIAN_FRONTEND=noninteractive apt-get install -y -qq povray openexr >/dev/null
    fi

    if [ ! -d target/node/node_modules/gltf-validator ]; then
        step "installing gltf-validator (npm)"
        mkdir -p target/node
        npm install --prefix target/node --no-audit --no-fund --silent gltf-validator@2.0.0-dev.3.10
    fi

    # venv NAME "import check" packages...: (re)creates target/venvs/NAME unless it was made from
    # exactly these pinned packages and the check passes.
    venv() {
        local name=$1 check=$2
        shift 2
        local dir="target/venvs/$name"
        if [ -x "$dir/bin/python" ] && [ "$(cat "$dir/.lightrig-packages" 2>/dev/null)" = "$*" ] \
            && "$dir/bin/python" -c "$check" >/dev/null 2>&1; then
            return
        fi
        step "creating the $name environment: $*"
        rm -rf "$dir"
        python3 -m venv "$dir"
        "$dir/bin/pip" install -q --disable-pip-version-check "$@"
        echo "$*" > "$dir/.lightrig-packages"
    }
    venv bpy "import bpy, OpenEXR, numpy, pytest" bpy==5.0.1 OpenEXR==3.5.3 numpy==1.26.4 pytest==9.2.0
    # blender_manifest.toml's blender_version_min, the last 4.2 LTS.
    venv bpy-4.2 "import bpy, OpenEXR, numpy, pytest" bpy==4.2.23 OpenEXR==3.5.3 numpy==1.26.4 pytest==9.2.0
    venv tools "import pxr.UsdValidation, mitsuba, OpenEXR, numpy, jsonschema, pytest" \
        usd-core==26.11 mitsuba==3.9.1 OpenEXR==3.5.3 numpy==2.4.6 jsonschema==4.26.0 pytest==9.2.0
}
installs_log=$(mktemp)
install > "$installs_log" 2>&1 &
installs=$!

# join WHAT PID LOG: waits for a step run in the background, prints its output, and stops the run
# if it failed.
join() {
    local what=$1 pid=$2 log=$3 status=0
    wait "$pid" || status=$?
    cat "$log"
    [ "$status" = 0 ] || { echo "$what failed" >&2; exit 1; }
}

step "lint: rustfmt (rustfmt.toml), clippy and rustdoc, warnings as errors"
cargo fmt --check
cargo clippy --release --all-targets --quiet -- -D warnings
# --release: rustdoc reads the dependencies clippy has just checked instead of checking them again.
RUSTDOCFLAGS="-D warnings" cargo doc --release --no-deps --quiet
# Cargo.toml's rust-version says which Rust builds lightrig, and clippy holds the code to it;
# this machine's Rust is newer than any dependency needs, so only this sees a locked dependency
# that needs a newer one than lightrig says.
cargo metadata --format-version 1 --locked | python3 -c '
import json, sys
version = lambda v: tuple(int(n) for n in (v + ".0.0").split(".")[:3])
packages = json.load(sys.stdin)["packages"]
ours = next(p for p in packages if p["name"] == "lightrig")["rust_version"]
newer = ["%s %s needs Rust %s" % (p["name"], p["version"], p["rust_version"])
         for p in packages if p["rust_version"] and version(p["rust_version"]) > version(ours)]
sys.exit("rust-version = %s in Cargo.toml, but %s" % (ours, "; ".join(newer)) if newer else 0)'

# The fuzz targets build beside the tests: rustc checks each crate on one core, so either
# leaves a core idle much of the time.
fuzz_log=$(mktemp)
bash tests/fuzz/run.sh build > "$fuzz_log" 2>&1 &
fuzz_build=$!

# cargo test builds target/release/lightrig, which the Python tests run: a `cargo build` first
# would compile lightrig and clap a second time, as tempfile (a dev-dependency) changes
# rustix's features under clap's terminal_size.
step "cargo tests"
cargo test --release

step "fuzzing: every loader and the rig parser, ${LIGHTRIG_FUZZ_SECONDS:-60}s each"
join "building the fuzz targets" "$fuzz_build" "$fuzz_log"
bash tests/fuzz/run.sh "${LIGHTRIG_FUZZ_SECONDS:-60}"

step "waiting for the installs"
join "installing what the Python tests need" "$installs" "$installs_log"

# Blender's tests keep 1.8 of the 2 cores busy and the other consumers' 1.4, so the two run side
# by side; only the POV-Ray round trip waits, as it compares with Blender's Cycles references.
pytest_tools=(target/venvs/tools/bin/python -m pytest -c tests/python/pytest.ini)
roundtrip_povray=tests/python/tools/test_roundtrip_povray.py
tools_log=$(mktemp)
"${pytest_tools[@]}" tests/python/tools --ignore="$roundtrip_povray" > "$tools_log" 2>&1 &
tools=$!

step "consumer tests: Blender (bpy $(target/venvs/bpy/bin/python -c 'import bpy; print(bpy.app.version_string)'))"
blender=0
target/venvs/bpy/bin/python -m pytest -c tests/python/pytest.ini tests/python/blender || blender=$?

step "consumer tests, run beside Blender's: usd-core, mitsuba, povray, gltf-validator, jsonschema, exrenvmap"
join "the consumer tests beside Blender's" "$tools" "$tools_log"
[ "$blender" = 0 ] || { echo "Blender's consumer tests failed" >&2; exit 1; }

# The POV-Ray round trip keeps 1.5 of the cores busy and Blender 4.2's tests 1.7, so the two run
# side by side too (alone: 60 and 65 s).
povray_log=$(mktemp)
"${pytest_tools[@]}" "$roundtrip_povray" > "$povray_log" 2>&1 &
povray=$!

step "consumer tests: the add-on and the Blender script in Blender $(target/venvs/bpy-4.2/bin/python -c 'import bpy; print(bpy.app.version_string)'), the oldest the add-on supports"
oldest=0
target/venvs/bpy-4.2/bin/python -m pytest -c tests/python/pytest.ini tests/python/blender -m oldest_blender || oldest=$?

step "consumer tests, run beside Blender 4.2's: the POV-Ray round trip (after Blender 5's: it compares with the Cycles references)"
join "the POV-Ray round trip" "$povray" "$povray_log"
[ "$oldest" = 0 ] || { echo "the tests in Blender 4.2 failed" >&2; exit 1; }
