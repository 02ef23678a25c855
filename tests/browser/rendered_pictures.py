"""Every committed picture and report, rendered by a real browser (docs/testing.md, "browser"):
each gallery SVG (and the plots under docs/) and each report.html under examples/ is opened in
Debian's `chromium --headless`: a picture's screenshot must not be blank (and the picture hold
its elements), a report's rendered DOM must hold its plots (inline SVG) and tables.
Screenshots go to a temporary directory. Exit 77 (skipped) with a message when chromium is not
installed; CI installs it (scripts/install-deps.sh).

    python3 tests/browser/rendered_pictures.py SOURCE_DIR
"""

import concurrent.futures
import pathlib
import re
import shutil
import struct
import subprocess
import sys
import tempfile
import zlib

DRAWN = re.compile(r"<(circle|line|polygon|polyline|path|rect|text)\b")


def chromium():
    for name in ("chromium", "chromium-browser"):
        if shutil.which(name):
            return name
    return None


def run(browser, *args):
    command = [browser, "--headless", "--no-sandbox", "--disable-gpu", "--hide-scrollbars", *args]
    return subprocess.run(command, capture_output=True, text=True, timeout=120, check=False).stdout


def png_pixels(path):
    """The (r, g, b) pixels of an 8-bit RGB or RGBA PNG, row by row (filters undone)."""
    data = path.read_bytes()
    assert data[:8] == b"\x89PNG\r\n\x1a\n", f"{path}: not a PNG"
    at, idat, width, height, kind = 8, b"", 0, 0, 0
    while at < len(data):
        length, tag = struct.unpack(">I4s", data[at:at + 8])
        body = data[at + 8:at + 8 + length]
        if tag == b"IHDR":
            width, height, depth, kind = struct.unpack(">IIBB", body[:10])
            assert depth == 8 and kind in (2, 6), f"{path}: PNG of depth {depth}, colour type {kind}"
        elif tag == b"IDAT":
            idat += body
        at += 12 + length
    step = 3 if kind == 2 else 4
    raw, stride, rows, previous = zlib.decompress(idat), width * step, [], bytearray(width * step)
    for y in range(height):
        kind_of_filter, line = raw[y * (stride + 1)], bytearray(raw[y * (stride + 1) + 1:(y + 1) * (stride + 1)])
        for x in range(stride):
            a = line[x - step] if x >= step else 0
            b, c = previous[x], previous[x - step] if x >= step else 0
            line[x] = (line[x] + (0, a, b, (a + b) // 2, paeth(a, b, c))[kind_of_filter]) & 0xFF
        rows.append([tuple(line[x:x + 3]) for x in range(0, stride, step)])
        previous = line
    return rows


def paeth(a, b, c):
    p = a + b - c
    pa, pb, pc = abs(p - a), abs(p - b), abs(p - c)
    return a if pa <= pb and pa <= pc else b if pb <= pc else c


def inked(path):
    """The share of pixels that are not white."""
    rows = png_pixels(path)
    ink = sum(1 for row in rows for pixel in row if min(pixel) < 240)
    return ink / max(1, sum(len(row) for row in rows))


def main(source):
    browser = chromium()
    if browser is None:
        print("skipped: chromium is not installed (Debian's chromium; scripts/install-deps.sh installs it)")
        return 77
    failures = []
    gallery = sorted((source / "examples" / "gallery").glob("*.svg")) + sorted((source / "docs").glob("**/*.svg"))
    reports = sorted((source / "examples" / "results").glob("*/report.html"))
    with tempfile.TemporaryDirectory(prefix="regrasp-browser-") as scratch:
        def picture(svg):
            # Its elements counted in the file, its rendering judged by the screenshot's ink (one
            # browser start a picture: CI's time is counted).
            drawn = len(DRAWN.findall(svg.read_text()))
            shot = pathlib.Path(scratch) / (svg.stem + ".png")
            run(browser, f"--screenshot={shot}", "--window-size=800,600", svg.as_uri())
            share = inked(shot) if shot.exists() else 0
            print(f"{svg.relative_to(source)}: {drawn} elements drawn, {100 * share:.1f} % of the screenshot inked")
            return None if drawn >= 20 and share >= 0.02 else f"{svg.relative_to(source)}: {drawn} elements, " \
                f"{100 * share:.1f} % inked"

        def report(html):
            dom = run(browser, "--dump-dom", html.as_uri())
            plots, drawn = dom.count("<svg"), len(DRAWN.findall(dom))
            print(f"{html.relative_to(source)}: {plots} plots, {drawn} elements drawn in them")
            ok = plots >= 1 and drawn >= 20 and "<table" in dom
            return None if ok else f"{html.relative_to(source)}: {plots} plots, {drawn} elements"

        # Two browsers at a time (a CI runner has two cores).
        with concurrent.futures.ThreadPoolExecutor(2) as pool:
            found = list(pool.map(picture, gallery)) + list(pool.map(report, reports))
        failures += [f for f in found if f]
    if not gallery or not reports:
        failures.append(f"found {len(gallery)} gallery pictures and {len(reports)} reports")
    for failure in failures:
        print("FAILED:", failure)
    return 1 if failures else 0


if __name__ == "__main__":
    sys.exit(main(pathlib.Path(sys.argv[1]).resolve()))
