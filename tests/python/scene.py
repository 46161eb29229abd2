"""The canonical round-trip scene, defined once and built by every renderer's test: a camera
looking down at a white diffuse sphere (albedo 0.8) resting on a diffuse ground plane (albedo
0.8), so that both the sphere's shading and its shadow count. Rig frame (Blender's): +Z up."""

import os
import pathlib

import numpy as np

ALBEDO = 0.8
SPHERE_CENTRE = (0.0, 0.0, 1.0)
SPHERE_RADIUS = 1.0
CAMERA = (0.0, -4.2, 3.2)
TARGET = (0.0, 0.0, 0.6)
FOV_DEG = 40.0  # horizontal = vertical: square images
SIZE = 96
BLOCK = 8
# Half the side of the ground plane in the renderers that cannot make it infinite (Cycles,
# Mitsuba). POV-Ray's plane and lightrig's preview are infinite; at 100, light from up to 1.15°
# below the horizon passed under the edge to the sphere, and on blender-data_studio (lamps just
# above the horizon, a bright floor below it) the Cycles reference was 0.96% brighter than an
# infinite plane's, which the POV-Ray round trip compares with. At 10^4 the gap is 0.01°.
GROUND_HALF_SIZE = 1.0e4


def pov_from_rig(v):
    """<x, y, z>_pov = <x, z, y>_rig (REFERENCE.md)."""
    return (v[0], v[2], v[1])


def blocks(luminance):
    """8×8 block means of a luminance image."""
    h, w = luminance.shape
    return luminance[: h - h % BLOCK, : w - w % BLOCK].reshape(h // BLOCK, BLOCK, w // BLOCK, BLOCK).mean(axis=(1, 3))


def luminance(rgb):
    return 0.2126 * rgb[..., 0] + 0.7152 * rgb[..., 1] + 0.0722 * rgb[..., 2]


def compare(image, reference):
    """(mean luminance ratio, block error) of an RGB image against a reference: block error is
    mean |B − B_ref| over mean B_ref, on 8×8 block means of luminance."""
    a, b = blocks(luminance(image)), blocks(luminance(reference))
    return float(a.mean() / b.mean()), float(np.abs(a - b).mean() / b.mean())


def read_exr(path):
    import OpenEXR

    with OpenEXR.File(str(path)) as f:
        channels = f.channels()
        if "RGB" in channels:
            return np.asarray(channels["RGB"].pixels, dtype=np.float64)
        if "RGBA" in channels:
            return np.asarray(channels["RGBA"].pixels, dtype=np.float64)[..., :3]
        return np.stack([np.asarray(channels[c].pixels, dtype=np.float64) for c in "RGB"], axis=-1)


def srgb8(linear, white):
    """8-bit sRGB of linear values scaled so that `white` maps to 1."""
    l = np.clip(linear / white, 0.0, 1.0)
    s = np.where(l <= 0.0031308, 12.92 * l, 1.055 * np.power(l, 1 / 2.4) - 0.055)
    return (s * 255 + 0.5).astype(np.uint8)


def heat8(image, reference):
    """|Y − Y_ref| / mean(Y_ref) per pixel as RGB: black 0, red 5%, yellow 10% and over."""
    ref = luminance(reference)
    e = np.clip(np.abs(luminance(image) - ref) / ref.mean() / 0.10, 0.0, 1.0)
    return np.stack([np.minimum(2 * e, 1), np.maximum(2 * e - 1, 0), np.zeros_like(e)], axis=-1) * 255


def write_png(path, rgb):
    """A minimal PNG encoder (8-bit RGB), so that no imaging package is needed."""
    import struct
    import zlib

    rgb = np.asarray(rgb, dtype=np.uint8)
    h, w, _ = rgb.shape
    raw = b"".join(b"\x00" + rgb[y].tobytes() for y in range(h))

    def chunk(kind, data):
        return struct.pack(">I", len(data)) + kind + data + struct.pack(">I", zlib.crc32(kind + data) & 0xFFFFFFFF)

    png = b"\x89PNG\r\n\x1a\n" + chunk(b"IHDR", struct.pack(">IIBBBBB", w, h, 8, 2, 0, 0, 0))
    png += chunk(b"IDAT", zlib.compress(raw, 9)) + chunk(b"IEND", b"")
    pathlib.Path(path).write_bytes(png)


def contact_sheet(path, images, reference_key="reference"):
    """Renders in a row (reference first), each rig's error heatmap under it."""
    reference = images[reference_key]
    white = 2.0 * luminance(reference).mean()
    gap = 4
    keys = list(images)
    h, w, _ = reference.shape
    sheet = np.full((2 * h + 3 * gap, len(keys) * (w + gap) + gap, 3), 255, dtype=np.uint8)
    for i, key in enumerate(keys):
        x = gap + i * (w + gap)
        sheet[gap:gap + h, x:x + w] = srgb8(images[key], white)
        if key != reference_key:
            sheet[2 * gap + h:2 * gap + 2 * h, x:x + w] = heat8(images[key], reference)
    write_png(path, sheet)


THRESHOLDS = {"mean": 0.01, "block": 0.02}


def write_whole(path, text):
    """Writes `text` to `path` by renaming a finished file over it: the Cycles and Mitsuba round
    trips run side by side (tests/run.sh), and each reads the other's results for the report."""
    part = path.with_name(f".{path.name}.{os.getpid()}.part")
    part.write_text(text)
    os.replace(part, path)


def write_report(folder):
    """target/roundtrip/report.md from every result file there (Cycles, POV-Ray, Mitsuba)."""
    import json

    folder = pathlib.Path(folder)
    lines = [
        "# lightrig round trips",
        "",
        "Each rig rendered in a real renderer against the same scene lit by the original map;",
        "8×8 block means of luminance. mean = rig/reference mean luminance; block = mean |B − B_ref| / mean B_ref.",
        "Thresholds: mean within %.0f%%, block error under %.0f%%. `reference (seed 2)` is the reference's own noise."
        % (100 * THRESHOLDS["mean"], 100 * THRESHOLDS["block"]),
        "",
        "| map | renderer | rig | mean | block error | expected |",
        "|---|---|---|---|---|---|",
    ]
    for path in sorted(folder.glob("*.results.json")):
        data = json.loads(path.read_text())
        for variant, (mean, block) in data["results"].items():
            note = data.get("expected", {}).get(variant, "")
            lines.append(f"| {data['map']} | {data['renderer']} | {variant} | {mean:.4f} | {100 * block:.2f}% | {note} |")
    lines.append("")
    lines.append("Contact sheets: `<map>.<renderer>.png` (renders in a row, reference first; error heatmaps below, black 0, red 5%, yellow 10%).")
    write_whole(folder / "report.md", "\n".join(lines) + "\n")


def record(folder, map_name, renderer, images, expected=None):
    """Compares every image with images['reference'], writes the contact sheet, the results
    file and the report; returns {variant: (mean, block)}."""
    import json

    folder = pathlib.Path(folder)
    folder.mkdir(parents=True, exist_ok=True)
    reference = images["reference"]
    results = {k: compare(v, reference) for k, v in images.items() if k != "reference"}
    contact_sheet(folder / f"{map_name}.{renderer}.png", images)
    payload = {"map": map_name, "renderer": renderer, "results": results, "expected": expected or {}}
    write_whole(folder / f"{map_name}.{renderer}.results.json", json.dumps(payload, indent=2))
    write_report(folder)
    return results
