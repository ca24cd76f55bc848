#!/usr/bin/env python3
"""Plot of `dembench bench` results: cost per step and particle-steps/s
against N, one line per engine. Usage: plot_bench.py bench.json out.png"""
import json
import sys

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402


def main(src, dst):
    with open(src) as f:
        data = json.load(f)
    by_engine = {}
    for r in data["results"]:
        by_engine.setdefault(r["engine"], []).append(r)
    fig, (a, b) = plt.subplots(1, 2, figsize=(10, 4))
    for engine, rows in sorted(by_engine.items()):
        rows.sort(key=lambda r: r["n"])
        n = [r["n"] for r in rows]
        per_step = [r["median_loop_seconds"] / r["steps"] for r in rows]
        rate = [r["particle_steps_per_second"] for r in rows]
        exp = data.get("exponents", {}).get(engine, {}).get("value")
        label = engine if exp is None else f"{engine} (N^{exp:.2f})"
        a.loglog(n, per_step, "o-", label=label)
        b.semilogx(n, rate, "o-", label=engine)
    a.set_xlabel("particles N")
    a.set_ylabel("wall-clock seconds per step")
    a.legend()
    a.grid(True, which="both", alpha=0.3)
    b.set_xlabel("particles N")
    b.set_ylabel("particle-steps per second")
    b.set_yscale("log")
    b.grid(True, which="both", alpha=0.3)
    env = data.get("environment", {})
    fig.suptitle(f"dembench bench: {env.get('cpu', '')}, {env.get('threads', 1)} thread(s)", fontsize=9)
    fig.tight_layout()
    fig.savefig(dst, dpi=110)


if __name__ == "__main__":
    main(sys.argv[1], sys.argv[2])
