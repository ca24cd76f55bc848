#!/usr/bin/env python3
"""Sweep plots of the Chung & Ooi (2011) verification suite, every engine
overlaid: usage plot_verification.py RESULTS.json OUT_DIR.

Test 3: restitution (and contact time / Hertz) against the nominal e.
Tests 4-8: tangential restitution of the centre velocity, normalised spin
R w' / (mu (1+e) v_n) and normalised rebound slip (Maw et al.) against the
incidence (test 4: angle in degrees; others: normalised slip
psi = s / (mu (1+e) v_n)), with rigid-body gross-sliding theory dashed.
Writes one PNG per test, atomically (temporary name, then renamed)."""
import json
import math
import os
import sys

import matplotlib
matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402

MARKERS = {"reference": "o", "liggghts": "s", "yade": "^"}


def save(fig, path):
    tmp = path + ".partial.png"
    fig.savefig(tmp, dpi=110, bbox_inches="tight")
    plt.close(fig)
    os.replace(tmp, path)


def incidence(job, test):
    if test == 4:
        return math.degrees(math.atan2(abs(job["theory"]["slip"]), job["theory"]["normal_speed"]))
    return job["normalised"]["incidence"]


def plot_restitution(jobs, engines, out):
    fig, (ax1, ax2) = plt.subplots(1, 2, figsize=(10, 4))
    for eng in engines:
        js = sorted((j for j in jobs if j["engine"] == eng), key=lambda j: j["theory"]["restitution"])
        e = [j["theory"]["restitution"] for j in js]
        ax1.plot(e, [j["measured"]["restitution"] for j in js], MARKERS.get(eng, "x"), label=eng, fillstyle="none")
        ax2.plot(e, [j["measured"]["contact_time"] / j["theory"]["contact_time"] for j in js],
                 MARKERS.get(eng, "x") + "-", label=eng, fillstyle="none")
    ax1.plot([0, 1], [0, 1], "k--", lw=0.8, label="nominal e")
    ax1.set_xlabel("nominal e")
    ax1.set_ylabel("measured restitution")
    ax2.axhline(1.0, color="k", ls="--", lw=0.8, label="Hertz (e = 1)")
    ax2.set_xlabel("nominal e")
    ax2.set_ylabel("contact time / Hertz t_c")
    for ax in (ax1, ax2):
        ax.legend(fontsize=8)
        ax.grid(alpha=0.3)
    fig.suptitle("Chung & Ooi test 3: normal impact with different restitution")
    save(fig, os.path.join(out, "test3_restitution.png"))


def plot_oblique(test, title, jobs, engines, out):
    fig, axes = plt.subplots(1, 3, figsize=(14, 4))
    xlabel = "incidence angle (deg)" if test == 4 else "normalised incidence s / (mu (1+e) v_n)"
    for eng in engines:
        js = sorted((j for j in jobs if j["engine"] == eng), key=lambda j: incidence(j, test))
        x = [incidence(j, test) for j in js]
        et, spin, reb = [], [], []
        for j in js:
            th, me = j["theory"], j["measured"]
            vt0 = th["slip"] if test in (4, 5) else float("nan")
            et.append(me["velocity_a"][1] / vt0 if vt0 and not math.isnan(vt0) else float("nan"))
            spin.append(th["radius_a"] * me["angular_velocity_a"][2] / th["maw_scale"])
            reb.append(j["normalised"]["rebound"])
        m = MARKERS.get(eng, "x")
        axes[0].plot(x, et, m + "-", label=eng, fillstyle="none")
        axes[1].plot(x, spin, m + "-", label=eng, fillstyle="none")
        axes[2].plot(x, reb, m + "-", label=eng, fillstyle="none")
    # Gross-sliding theory at the sweep points (exact where sliding_ratio >= 1).
    ref = sorted((j for j in jobs if j["engine"] == engines[0]), key=lambda j: incidence(j, test))
    x = [incidence(j, test) for j in ref]
    th_et, th_spin, th_reb = [], [], []
    for j in ref:
        th = j["theory"]
        if th["sliding_ratio"] < 1.0:  # the theory holds under gross sliding only
            th_et.append(float("nan"))
            th_spin.append(float("nan"))
            th_reb.append(float("nan"))
            continue
        vt0 = th["slip"] if test in (4, 5) else float("nan")
        th_et.append(th["sliding_velocity_a_y"] / vt0 if vt0 and not math.isnan(vt0) else float("nan"))
        th_spin.append(th["radius_a"] * th["sliding_spin_a_z"] / th["maw_scale"])
        th_reb.append(th["sliding_slip_after"] / th["maw_scale"])
    for ax, y in zip(axes, (th_et, th_spin, th_reb)):
        ax.plot(x, y, "k--", lw=0.8, label="rigid body, gross sliding")
        ax.set_xlabel(xlabel)
        ax.grid(alpha=0.3)
        ax.legend(fontsize=8)
    axes[0].set_ylabel("tangential restitution v_t' / v_t")
    axes[1].set_ylabel("normalised spin R w' / (mu (1+e) v_n)")
    axes[2].set_ylabel("normalised rebound slip s' / (mu (1+e) v_n)")
    fig.suptitle(f"Chung & Ooi test {test}: {title}")
    save(fig, os.path.join(out, f"test{test}_sweep.png"))


def main():
    if len(sys.argv) != 3:
        sys.exit("usage: plot_verification.py RESULTS.json OUT_DIR")
    with open(sys.argv[1], encoding="utf-8") as f:
        results = json.load(f)
    out = sys.argv[2]
    os.makedirs(out, exist_ok=True)
    engines = results["engines"]
    for test in results["tests"]:
        jobs = [j for j in results["jobs"] if j["test"] == test["number"]]
        if not jobs:
            continue
        if test["sweep"] == "restitution":
            plot_restitution(jobs, engines, out)
        elif test["sweep"] == "incidence":
            plot_oblique(test["number"], test["title"], jobs, [e for e in engines if any(j["engine"] == e for j in jobs)], out)


if __name__ == "__main__":
    main()
