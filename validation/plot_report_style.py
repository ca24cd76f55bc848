"""Shared drawing pieces of plot_report.py's figures: markers and colours, an
engine's runs as points, verdict notes, the excluded runs, axis scales and
the finishing of a figure, and the quantities the figures plot (v̄_s and its
scalings, the fitted z(I) model). Importing it selects matplotlib's Agg
backend before pyplot loads.
"""
import math

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
from matplotlib.ticker import NullFormatter  # noqa: E402

MARKERS = {2.0: "o", 3.0: "^", 6.0: "s"}
VERDICT_COLOURS = {"pass": "#2e7d32", "fail": "#c62828", "inconclusive": "#e0a000"}
COLOURS = plt.rcParams["axes.prop_cycle"].by_key()["color"]


def finite(*values):
    return all(v is not None and math.isfinite(v) for v in values)


def marker(rho):
    for key, m in MARKERS.items():
        if rho is not None and abs(rho - key) < 0.05:
            return m
    return "D"


def points(ax, engine, colour, xkey, yfun, xerr=None, yerr=None, label=True):
    """Scatter every run of an engine; returns how many points were drawn."""
    drawn = 0
    seen = set()
    for r in engine["runs"]:
        x = r.get(xkey)
        y = yfun(r)
        if not finite(x, y):
            continue
        m = marker(r.get("rho"))
        face = "none" if r.get("constant_volume") else colour
        lab = None
        if label and m not in seen:
            lab = f'{engine["name"]}, ρ̄={r.get("rho"):.3g}'
            seen.add(m)
        ax.plot(x, y, linestyle="none", marker=m, markerfacecolor=face, markeredgecolor=colour,
                markersize=5, label=lab)
        if r.get("full_gravity"):
            ax.plot(x, y, linestyle="none", marker="x", color=colour, markersize=4)
        if yerr is not None and finite(yerr(r)):
            ax.errorbar(x, y, yerr=yerr(r), color=colour, linestyle="none", linewidth=0.6)
        drawn += 1
    return drawn


def verdict_of(engine, check_id):
    return engine.get("verdicts", {}).get(check_id, {}).get("status", "inconclusive")


def verdict_notes(ax, engines, checks, y0=0.97):
    """One line per engine and check, coloured by verdict, top left in the axes."""
    y = y0
    for e in engines:
        for check_id, label in checks:
            v = verdict_of(e, check_id)
            ax.text(0.02, y, f'{e["name"]}: {label} {v}', transform=ax.transAxes, fontsize=6,
                    va="top", color=VERDICT_COLOURS.get(v, "0.3"))
            y -= 0.045


def excluded_points(ax, engines, xkey, yfun):
    """The runs no claim used, as grey crosses; returns how many were drawn."""
    xs, ys = [], []
    for e in engines:
        for r in e.get("excluded", []):
            x, y = r.get(xkey), yfun(r)
            if finite(x, y):
                xs.append(x)
                ys.append(y)
    if xs:
        ax.plot(xs, ys, linestyle="none", marker="x", color="0.6", markersize=5,
                label="excluded (unhealthy or not judged)")
    return len(xs)


def log_if_wide(ax, values, axis="x"):
    v = [x for x in values if finite(x) and x > 0]
    if len(v) >= 2 and max(v) / min(v) > 20:
        (ax.set_xscale if axis == "x" else ax.set_yscale)("log")


def empty_note(ax, drawn):
    if drawn == 0:
        ax.text(0.5, 0.5, "no runs with these observables", transform=ax.transAxes,
                ha="center", va="center", color="0.4")


def finish(fig, ax, path, legend=True):
    # The legend sits outside the axes so it never hides points or an inset.
    if legend and ax.get_legend_handles_labels()[0]:
        ax.legend(fontsize=6, loc="upper left", bbox_to_anchor=(1.01, 1.0), borderaxespad=0)
    every = list(fig.axes)
    for a in fig.axes:
        every.extend(getattr(a, "child_axes", []))
    for a in every:
        if a.get_xscale() == "log":
            a.xaxis.set_minor_formatter(NullFormatter())
        if a.get_yscale() == "log":
            a.yaxis.set_minor_formatter(NullFormatter())
    fig.tight_layout()
    fig.savefig(path, dpi=100)
    plt.close(fig)


def all_values(engines, key):
    return [r.get(key) for e in engines for r in e["runs"]]


def vs(r):
    return r.get("vs")


def vs_err(r):
    return r.get("vs_err")


def vs_trad(r):
    rho, v = r.get("rho"), r.get("vs")
    return v / (rho - 1.0) if finite(rho, v) and rho > 1.0 else None


def vs_eq7(r):
    rho, v = r.get("rho"), r.get("vs")
    return v * math.sqrt(rho) / (rho - 1.0) if finite(rho, v) and rho > 1.0 else None


def phi_inset(ax, engines, loc=(0.62, 0.12, 0.34, 0.3)):
    ins = ax.inset_axes(loc)
    for k, e in enumerate(engines):
        points(ins, e, COLOURS[k % len(COLOURS)], "I", lambda r: r.get("phi"), label=False)
    ins.axhline(0.52, color="0.5", linewidth=0.6, linestyle=":")
    label_inset(ins, "I", "φ")
    log_if_wide(ins, all_values(engines, "I"))


def label_inset(ins, xlabel, ylabel, log=False):
    """An inset's small labels, on log axes when `log`."""
    if log:
        ins.set_xscale("log")
        ins.set_yscale("log")
    ins.set_xlabel(xlabel, fontsize=6)
    ins.set_ylabel(ylabel, fontsize=6)
    ins.tick_params(labelsize=5)


def geomspace(lo, hi, n=60):
    return [lo * (hi / lo) ** (t / (n - 1)) for t in range(n)]


def z_model(t, i):
    return t["z_c"] * (i / t["i_c"]) ** (-(t["a_lo"] if i < t["i_c"] else t["a_hi"]))


def mu_model(m, i):
    """The two-segment line mu_eff(ln I) of the mu_saturation check, broken at i_sat."""
    u = math.log(i) - math.log(m["i_sat"])
    return m["level"] + (m["slope_lo"] if u < 0 else m["slope_hi"]) * u
