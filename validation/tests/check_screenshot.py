#!/usr/bin/env python3
"""Exit 0 when a screenshot PNG is not blank: enough non-white pixels and
more than a handful of distinct colours. Used by tests/test_report.cpp."""
import sys

from PIL import Image

img = Image.open(sys.argv[1]).convert("RGB")
small = img.resize((img.width // 4, img.height // 4))
pixels = list(small.getdata())
inked = sum(1 for p in pixels if min(p) < 240) / len(pixels)
colours = len(set(pixels))
ok = inked > 0.02 and colours > 50
print(f"{'not-blank' if ok else 'BLANK'} inked {inked:.4f} colours {colours} "
      f"size {img.width}x{img.height}")
sys.exit(0 if ok else 1)
