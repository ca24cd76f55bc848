#!/usr/bin/env python3
"""Draw the paper's figures for `dembench report` with matplotlib.

Usage: plot_report.py SERIES.json OUTDIR

SERIES.json is written by the C++ report (validation/src/report.cpp): per
engine, its runs' dimensionless observables and the fits the checks made.
This script only draws; every number comes from the suite. It writes
OUTDIR/<name>.png for every name in series["figures"]. Engines are told
apart by colour, density ratios by marker (circle 2, triangle 3, square 6, as
in the paper); constant-volume runs are drawn open, full-gravity runs with a
cross. Runs excluded from the claims (unhealthy or not judged) are drawn as
grey crosses in Fig. 2b only. Each fit is labelled with its check's verdict
(green pass, red fail, amber inconclusive); a z(I) fit whose breakpoint the
data cannot locate is drawn dashed. The "rigidity" figure (only when the runs
hold several rigidities κ, from series["rigidity"]) colours by κ and tells
engines apart by marker. Each entry of series["run_pictures"] (runs whose
trajectory could be read) gets its small pictures from plot_report_runs.py.
"""
import json
import os
import sys

# Run by path (dembench report), so its sibling modules are imported from this
# script's folder whatever the working directory and sys.path hold; without
# bytecode files, so that a report run writes nothing into the source tree.
sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
sys.dont_write_bytecode = True
from plot_report_figures import fig2a, fig2b, fig3, fig4, fig5a, fig5b, rigidity  # noqa: E402
import plot_report_runs  # noqa: E402


# Each figure reads the part of the series it draws.
FIGURES = {
    "fig2a": lambda s, p: fig2a(s["engines"], p),
    "fig2b": lambda s, p: fig2b(s["engines"], p),
    "fig3": lambda s, p: fig3(s["engines"], p),
    "fig4": lambda s, p: fig4(s["engines"], p),
    "fig5a": lambda s, p: fig5a(s["engines"], p),
    "fig5b": lambda s, p: fig5b(s["engines"], p),
    "rigidity": lambda s, p: rigidity(s.get("rigidity", []), p),
}


def main(argv):
    if len(argv) != 3:
        print(__doc__, file=sys.stderr)
        return 2
    with open(argv[1], encoding="utf-8") as f:
        series = json.load(f)
    out = argv[2]
    os.makedirs(out, exist_ok=True)
    for name in series["figures"]:
        if name not in FIGURES:
            print(f"plot_report.py: unknown figure '{name}'", file=sys.stderr)
            return 2
        FIGURES[name](series, os.path.join(out, name + ".png"))
    for run in series.get("run_pictures", []):
        plot_report_runs.draw(run, out)
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv))
