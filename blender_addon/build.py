"""Builds the installable extension zip (Blender: Edit > Preferences > Get Extensions >
Install from Disk).

    python blender_addon/build.py -o target/lightrig-addon.zip [--binary target/release/lightrig]

The zip holds blender_addon/lightrig/ at its root, as `blender --command extension build` would
make it. With --binary it also holds that lightrig program as bin/lightrig (bin/lightrig.exe for
Windows), and its manifest names the one platform the program runs on, as `extension build
--split-platforms` stamps it, so that Blender on any other refuses the zip instead of installing
an add-on that cannot run. Entries are sorted and dated 1980-01-01, so the same inputs give the
same zip.
"""

import argparse
import pathlib
import platform
import stat
import zipfile

HERE = pathlib.Path(__file__).resolve().parent / "lightrig"
EXCLUDE = ("__pycache__", ".pyc")
MANIFEST = "blender_manifest.toml"


def this_platform():
    """This machine as Blender names platforms (`platform_from_this_system` in Blender's
    extension tool): linux-x64, windows-x64, macos-arm64, ..."""
    system = platform.system().lower()
    machine = platform.machine().lower()
    machine = {"x86_64": "x64", "amd64": "x64", "aarch64": "arm64", "aarch32": "arm32"}.get(machine, machine)
    return "%s-%s" % ({"darwin": "macos"}.get(system, system), machine)


def stamped_manifest(text, platform_name):
    """The manifest with the section Blender's split-platform builds append to it."""
    return text + (
        "\n\n# BEGIN GENERATED CONTENT.\n"
        "# This must not be included in source manifests.\n"
        "[build.generated]\n"
        'platforms = ["%s"]\n'
        "wheels = []\n"
        "# END GENERATED CONTENT.\n" % platform_name
    )


def _entry(name, mode):
    info = zipfile.ZipInfo(name, date_time=(1980, 1, 1, 0, 0, 0))
    info.external_attr = (stat.S_IFREG | mode) << 16
    return info


def build(output, binary=None, platform_name=None):
    """Writes the zip to `output`; with `binary`, for `platform_name` (default: this machine's)."""
    output = pathlib.Path(output)
    output.parent.mkdir(parents=True, exist_ok=True)
    platform_name = platform_name or this_platform()
    files = sorted(p for p in HERE.rglob("*") if p.is_file() and not any(x in str(p) for x in EXCLUDE))
    with zipfile.ZipFile(output, "w", zipfile.ZIP_DEFLATED) as z:
        for path in files:
            name = str(path.relative_to(HERE))
            data = path.read_bytes()
            if binary and name == MANIFEST:
                data = stamped_manifest(data.decode("utf-8"), platform_name).encode("utf-8")
            z.writestr(_entry(name, 0o644), data)
        if binary:
            exe = "bin/lightrig.exe" if platform_name.startswith("windows") else "bin/lightrig"
            z.writestr(_entry(exe, 0o755), pathlib.Path(binary).read_bytes())
    return output


if __name__ == "__main__":
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("-o", "--output", required=True)
    parser.add_argument("--binary", help="the lightrig binary to bundle")
    parser.add_argument(
        "--platform", help="the platform the binary runs on, as Blender names it (default: this machine's, %s)" % this_platform()
    )
    args = parser.parse_args()
    print(build(args.output, args.binary, args.platform))
