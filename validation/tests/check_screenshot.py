#!/usr/bin/env python3
"""Exit 0 when a screenshot PNG is not blank: enough non-white pixels and
more than a handful of distinct colours. With --verdict-colours, the
screenshot (the report's first screen) must also show the claims matrix:
enough pixels in the verdict cells' background colours (report.cpp's
td.pass, td.fail, td.inconclusive). Used by tests/test_report.cpp."""
import sys

from PIL import Image

# td.pass, td.fail, td.inconclusive in report.cpp's style sheet.
VERDICT_BACKGROUNDS = {"pass": (0xC8, 0xEF, 0xC8), "fail": (0xF4, 0xC0, 0xC0),
                       "inconclusive": (0xFB, 0xE7, 0xA6)}
MIN_VERDICT_FRACTION = 0.005  # a matrix of a few rows covers several per cent


def near(p, q, tol=6):
    return all(abs(a - b) <= tol for a, b in zip(p, q))


def main(argv):
    img = Image.open(argv[1]).convert("RGB")
    small = img.resize((img.width // 4, img.height // 4))
    pixels = list(small.getdata())
    inked = sum(1 for p in pixels if min(p) < 240) / len(pixels)
    colours = len(set(pixels))
    ok = inked > 0.02 and colours > 50
    print(f"{'not-blank' if ok else 'BLANK'} inked {inked:.4f} colours {colours} "
          f"size {img.width}x{img.height}")
    if "--verdict-colours" in argv[2:]:
        # Full resolution: the cells' flat backgrounds survive no resampling blur.
        full = list(img.getdata())
        counts = {k: sum(1 for p in full if near(p, c)) for k, c in VERDICT_BACKGROUNDS.items()}
        fraction = sum(counts.values()) / len(full)
        found = fraction >= MIN_VERDICT_FRACTION
        print(f"{'verdict-colours' if found else 'NO-VERDICT-COLOURS'} fraction {fraction:.4f} "
              + " ".join(f"{k} {v}" for k, v in counts.items()))
        ok = ok and found
    return 0 if ok else 1


if __name__ == "__main__":
    sys.exit(main(sys.argv))
