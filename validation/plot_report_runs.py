"""The per-run pictures of plot_report.py, small PNGs (a few tens of kB) for
the report's per-engine details: NAME-side.png (the cell seen along z at the
start and the end of production, particles coloured by kind, intruders drawn
larger), NAME-heights.png (the intruders' heights in the bed's frame against
strain, with the extractor's window and v_s) and NAME-profile.png (the
time-averaged velocity profile with the extractor's shear rate). Every number
comes from the report (validation/src/report_runs.cpp); lengths are in d.
"""
import os
import sys

# plot_report_style first: importing it selects matplotlib's Agg backend.
from plot_report_style import finite
import matplotlib.pyplot as plt
from matplotlib.collections import EllipseCollection

DPI = 100
# ParticleKind of common/include/dembench/trajectory.hpp: bed, intruder, bottom wall, top wall.
KIND_COLOURS = {0: "#c9c2b0", 1: "#c62828", 2: "#555555", 3: "#555555"}
INTRUDER_SCALE = 1.6  # intruders drawn larger, so that eight of them stand out among thousands


def save_small(fig, path):
    """Saves at a low resolution, then as an adaptive 64-colour palette when
    Pillow is there: flat-coloured plots lose nothing and shrink several-fold."""
    fig.savefig(path, dpi=DPI)
    plt.close(fig)
    try:
        from PIL import Image
    except ImportError:
        return
    with Image.open(path) as img:
        small = img.convert("RGB").quantize(colors=64)
    small.save(path, optimize=True)


def discs(ax, xs, ys, radius, kinds, kind_filter, scale, edge):
    sel = [i for i, k in enumerate(kinds) if k in kind_filter]
    if not sel:
        return
    d = [2.0 * radius[i] * scale for i in sel]
    ax.add_collection(EllipseCollection(
        d, d, [0.0] * len(sel), units="xy", offsets=[(xs[i], ys[i]) for i in sel],
        offset_transform=ax.transData, facecolors=[KIND_COLOURS[kinds[i]] for i in sel],
        edgecolors=edge, linewidths=0.25))


def side(run, path):
    kinds, radius = run["kind"], run["radius"]
    frames = [("start", run["start"]), ("end", run["end"])]
    ys = run["start"]["y"] + run["end"]["y"]
    lo, hi = min(ys) - 1.0, max(ys) + 1.0
    lx = run["lx"] if finite(run.get("lx")) else max(run["start"]["x"]) + 1.0
    aspect = (hi - lo) / max(lx, 1e-9)
    height = 2.6
    width = min(8.0, max(3.0, 2 * height / max(aspect, 0.3) + 0.6))
    fig, axes = plt.subplots(1, 2, figsize=(width, height), sharey=True)
    for ax, (label, f) in zip(axes, frames):
        # Thin darker rims: a dense bed of touching discs would read as one block.
        discs(ax, f["x"], f["y"], radius, kinds, (0,), 1.0, "#8a826c")
        discs(ax, f["x"], f["y"], radius, kinds, (2, 3), 1.0, "none")
        discs(ax, f["x"], f["y"], radius, kinds, (1,), INTRUDER_SCALE, "black")
        ax.set_xlim(0.0, lx)
        ax.set_ylim(lo, hi)
        ax.set_aspect("equal")
        ax.set_title(f'{label}: {run["strain_unit"]} {f["strain"]:.3g}', fontsize=7)
        ax.set_xlabel("x / d", fontsize=7)
        ax.tick_params(labelsize=6)
    axes[0].set_ylabel("y / d", fontsize=7)
    fig.suptitle(run["title"], fontsize=7)
    fig.tight_layout()
    save_small(fig, path)


def heights(run, path):
    h = run["heights"]
    fig, ax = plt.subplots(figsize=(4.0, 2.6))
    x = h["strain"]
    for s in h["s"]:
        ax.plot(x, s, color="#c62828", linewidth=0.7, alpha=0.6)
    if h["s"]:
        mean = [sum(col) / len(col) for col in zip(*h["s"])]
        ax.plot(x, mean, color="black", linewidth=1.2, label="mean")
    w0, w1 = h["window"]
    if finite(w0, w1):
        ax.axvspan(w0, w1, color="#2e7d32", alpha=0.08, label="window")
        fit = h["fit"]
        if finite(fit["slope"], fit["at"], fit["s"]):
            xs = [w0, w1]
            ax.plot(xs, [fit["s"] + fit["slope"] * (v - fit["at"]) for v in xs], "--",
                    color="#1565c0", linewidth=1.0, label="extractor's v_s")
    ax.set_xlabel(run["strain_unit"] + " since the end of the pre-shear", fontsize=7)
    ax.set_ylabel("height in the bed's frame / d", fontsize=7)
    ax.set_title("intruders: " + run["title"], fontsize=7)
    ax.tick_params(labelsize=6)
    ax.legend(fontsize=6, loc="best")
    fig.tight_layout()
    save_small(fig, path)


def profile(run, path):
    p = run["profile"]
    fig, ax = plt.subplots(figsize=(3.2, 2.6))
    ax.plot(p["v"], p["h"], "o", color="0.3", markersize=2.5, label="bins")
    lo, hi = p["central"]
    top = run["gap"] if finite(run.get("gap")) else (max(p["h"]) if p["h"] else hi)
    ax.axhspan(0.0, lo, color="0.85", alpha=0.6)
    ax.axhspan(hi, top, color="0.85", alpha=0.6)
    fit = p["fit"]
    if finite(fit["slope"], fit["intercept"]) and hi > lo:
        ax.plot([fit["intercept"] + fit["slope"] * y for y in (lo, hi)], [lo, hi], "-",
                color="#1565c0", linewidth=1.2, label="fit (extractor's γ̇)")
    ax.set_xlabel("v_x / " + p["velocity_unit"], fontsize=7)
    ax.set_ylabel("height above the bottom wall / d", fontsize=7)
    ax.set_title("velocity profile", fontsize=7)
    ax.tick_params(labelsize=6)
    ax.legend(fontsize=6, loc="upper left")
    fig.tight_layout()
    save_small(fig, path)


PICTURES = {"side": side, "heights": heights, "profile": profile}


def draw(run, outdir):
    """Draws a run's pictures; one that fails is reported and left out, so
    one odd run costs its picture, not the report."""
    for kind, fun in PICTURES.items():
        path = os.path.join(outdir, f'{run["name"]}-{kind}.png')
        try:
            fun(run, path)
        except Exception as e:  # noqa: BLE001 - any failure of one picture
            plt.close("all")
            if os.path.exists(path):
                os.remove(path)
            print(f'plot_report_runs.py: {run["name"]} {kind}: {type(e).__name__}: {e}',
                  file=sys.stderr)
