"""The figures of plot_report.py, one function each: the paper's Figs. 2a to
5b from every engine's runs and fits, and the rigidity figure (z, φ and
μ_eff against I coloured by κ; I_c, β and φ(I_c) against κ).
"""

# plot_report_style first: importing it selects matplotlib's Agg backend.
from plot_report_style import (COLOURS, all_values, empty_note, excluded_points, finish,
                               finite, geomspace, log_if_wide, phi_inset, points,
                               verdict_notes, verdict_of, vs, vs_eq7, vs_err, vs_trad,
                               z_model, mu_model, label_inset)
import matplotlib.pyplot as plt
from matplotlib.ticker import FuncFormatter, NullFormatter


def fig2a(engines, path):
    fig, ax = plt.subplots(figsize=(8.0, 4.8))
    n = sum(points(ax, e, COLOURS[k % len(COLOURS)], "gbar", vs, yerr=vs_err) for k, e in enumerate(engines))
    ax.set_xlabel("γ̄ = γ̇ sqrt(d/g)")
    ax.set_ylabel("v̄_s = v_s / sqrt(g d)")
    ax.set_title("Fig. 2a: segregation velocity against shear rate")
    empty_note(ax, n)
    phi_inset(ax, engines, (0.1, 0.55, 0.32, 0.3))
    finish(fig, ax, path)


def fig2b(engines, path):
    fig, ax = plt.subplots(figsize=(8.0, 4.8))
    n = sum(points(ax, e, COLOURS[k % len(COLOURS)], "I", vs, yerr=vs_err) for k, e in enumerate(engines))
    excluded_points(ax, engines, "I", vs)
    verdict_notes(ax, engines, [("i_collapse", "I-collapse")])
    ax.set_xlabel("I = γ̇ d sqrt(ρ_l / P)")
    ax.set_ylabel("v̄_s")
    ax.set_title("Fig. 2b: segregation velocity against inertia number")
    empty_note(ax, n)
    finish(fig, ax, path)


FIXED_MARKERS = ["^", "D", "s", "v", "o", "P"]


def fig3(engines, path):
    fig, ax = plt.subplots(figsize=(8.0, 4.8))
    ins = ax.inset_axes((0.66, 0.1, 0.31, 0.25))
    n = 0
    for k, e in enumerate(engines):
        c = COLOURS[k % len(COLOURS)]
        for j, f in enumerate(e["fixed"]):
            if not f["x"]:
                continue
            m = FIXED_MARKERS[j % len(FIXED_MARKERS)]
            ax.errorbar(f["x"], f["y"], yerr=f["y_err"], marker=m, color=c, linestyle="none",
                        markersize=5, label=f'{e["name"]}, I={f["I"]:.4g}')
            n += len(f["x"])
            if finite(f.get("slope")):
                xmax = max(f["x"]) * 1.1
                ax.plot([0, xmax], [0, f["slope"] * xmax], color=c, linewidth=0.8)
            dm1 = [r - 1.0 for r in f["rho"]]
            ins.plot(dm1, f["y"], marker=m, color=c, linestyle="none", markersize=3)
            if f.get("trad_ok") and finite(f.get("trad_n"), f.get("trad_c")):
                lo, hi = min(dm1), max(dm1)
                xs = [lo * (hi / lo) ** (t / 20) for t in range(21)]
                ins.plot(xs, [f["trad_c"] * x ** f["trad_n"] for x in xs], color=c, linewidth=0.6)
    ax.set_xlim(left=0)
    ax.set_ylim(bottom=0)
    ax.set_xlabel("(ρ̄ − 1) / sqrt(ρ̄)")
    ax.set_ylabel("v̄_s at fixed I")
    ax.set_title("Fig. 3: density scaling at fixed inertia number")
    label_inset(ins, "ρ̄ − 1", "v̄_s", log=True)
    empty_note(ax, n)
    finish(fig, ax, path)


def fig4(engines, path):
    fig, ax = plt.subplots(figsize=(8.0, 4.8))
    n = sum(points(ax, e, COLOURS[k % len(COLOURS)], "gbar", vs_trad) for k, e in enumerate(engines))
    ax.set_xlabel("γ̄")
    ax.set_ylabel("v̄_s / (ρ̄ − 1)")
    ax.set_title("Fig. 4: traditional density scaling")
    empty_note(ax, n)
    finish(fig, ax, path)


def fig5a(engines, path):
    fig, ax = plt.subplots(figsize=(8.0, 4.8))
    ins = ax.inset_axes((0.6, 0.12, 0.36, 0.32))
    n = 0
    i_all = [x for x in all_values(engines, "I") if finite(x) and x > 0]
    for k, e in enumerate(engines):
        c = COLOURS[k % len(COLOURS)]
        n += points(ax, e, c, "I", lambda r: r.get("mu"), yerr=lambda r: r.get("mu_err"))
        points(ins, e, c, "I", lambda r: r.get("z"), label=False)
        m = e["mu_fit"]
        if m["ok"] and i_all:
            xs = geomspace(min(i_all), max(i_all))
            ax.plot(xs, [mu_model(m, x) for x in xs], color=c, linewidth=0.8)
            ax.axvline(m["i_sat"], color=c, linewidth=0.5, linestyle=":")
        t = e["transition"]
        if t["ok"] and i_all:
            xs = geomspace(min(i_all), max(i_all))
            # Dashed: a fit the data cannot locate, drawn only to show it.
            ins.plot(xs, [z_model(t, x) for x in xs], color=c, linewidth=0.8,
                     linestyle="-" if t.get("located") else "--")
            ins.axvline(t["i_c"], color=c, linewidth=0.5, linestyle=":")
    verdict_notes(ax, engines, [("transition_breakpoint", "z breakpoint"),
                                ("mu_saturation", "μ_eff saturation")])
    ax.set_xlabel("I")
    ax.set_ylabel("μ_eff = τ / P")
    ax.set_title("Fig. 5a: effective friction (inset: coordination number)")
    log_if_wide(ax, i_all)
    label_inset(ins, "I", "z", log=True)
    empty_note(ax, n)
    finish(fig, ax, path)


def fig5b(engines, path):
    fig, ax = plt.subplots(figsize=(8.0, 4.8))
    n = 0
    i_all = [x for x in all_values(engines, "I") if finite(x) and x > 0]
    for k, e in enumerate(engines):
        c = COLOURS[k % len(COLOURS)]
        n += points(ax, e, c, "I", vs_eq7)
        t = e["transition"]
        if t["ok"] and i_all:
            xs = geomspace(min(i_all), max(i_all))
            # Eq. 9 divided by the density scaling: z(I) I / (6 beta).
            ax.plot(xs, [z_model(t, x) * x / 6.0 for x in xs], color=c, linewidth=1.0,
                    label=f'{e["name"]}: Eq. 9, β = 1')
            b = e["beta"]
            if b["ok"]:
                ax.plot(xs, [z_model(t, x) * x / (6.0 * b["beta"]) for x in xs], color=c,
                        linewidth=0.8, linestyle="--",
                        label=f'{e["name"]}: fitted β = {b["beta"]:.3g} ± {b["beta_err"]:.2g} '
                              f'({verdict_of(e, "beta")})')
    ax.set_xlabel("I")
    ax.set_ylabel("v̄_s sqrt(ρ̄) / (ρ̄ − 1)")
    ax.set_title("Fig. 5b: Eq. 7 scaling against I (inset: packing fraction)")
    empty_note(ax, n)
    phi_inset(ax, engines, (0.62, 0.1, 0.34, 0.3))
    finish(fig, ax, path)


ENGINE_MARKERS = ["o", "s", "^", "D", "v", "P"]


def kappa_colours(series):
    """One colour per distinct kappa (over every engine), ordered by kappa."""
    kappas = sorted({g["kappa"] for e in series for g in e["groups"] if finite(g["kappa"])})
    cmap = plt.get_cmap("viridis")
    n = max(1, len(kappas) - 1)
    # The top of viridis is too pale on white: stop at 0.85.
    return {k: cmap(0.85 * j / n) for j, k in enumerate(kappas)}


def kappa_label(g):
    scales = ", ".join(f"{s:.3g}" for s in g["stiffness_scales"])
    return f'κ = {g["kappa"]:.3g}' + (f" (scale {scales})" if scales else "")


def against_kappa(ax, series, value, error, label=None, marker_of=None, offset=1.0):
    """Per engine, value(group) against kappa with error bars; returns points drawn."""
    drawn = 0
    for k, e in enumerate(series):
        xs, ys, es = [], [], []
        for g in e["groups"]:
            v, u = value(g), error(g)
            if finite(g["kappa"], v):
                xs.append(g["kappa"] * offset)
                ys.append(v)
                es.append(u if finite(u) else 0.0)
        if not xs:
            continue
        m = marker_of(k) if marker_of else ENGINE_MARKERS[k % len(ENGINE_MARKERS)]
        lab = f'{e["name"]}{": " + label if label else ""}'
        ax.errorbar(xs, ys, yerr=es, marker=m, linestyle="-", linewidth=0.7, markersize=5,
                    capsize=2, color=COLOURS[k % len(COLOURS)], label=lab)
        drawn += len(xs)
    return drawn


def rigidity_runs(series, colour, az, aphi, amu):
    """Per κ group: the runs' z, φ, μ_eff against I with the group's fits."""
    i_all = [r["I"] for e in series for g in e["groups"] for r in g["runs"]
             if finite(r.get("I")) and r["I"] > 0]
    for k, e in enumerate(series):
        m = ENGINE_MARKERS[k % len(ENGINE_MARKERS)]
        for g in e["groups"]:
            c = colour.get(g["kappa"], "0.5")
            lab = f'{e["name"]}, {kappa_label(g)}'
            for ax, key in ((az, "z"), (aphi, "phi"), (amu, "mu")):
                pts = [(r["I"], r[key], r.get(key + "_err")) for r in g["runs"]
                       if finite(r.get("I"), r.get(key))]
                if not pts:
                    continue
                ax.errorbar([p[0] for p in pts], [p[1] for p in pts],
                            yerr=[p[2] if finite(p[2]) else 0.0 for p in pts], color=c,
                            marker=m, markersize=3.5, linestyle="none", linewidth=0.5,
                            alpha=0.85, label=lab if ax is az else None)
            if i_all:
                rigidity_fits(g, c, geomspace(min(i_all), max(i_all)), az, aphi, amu)


def rigidity_fits(g, c, xs, az, aphi, amu):
    t = g["transition"]
    if t["ok"]:
        az.plot(xs, [z_model(t, x) for x in xs], color=c, linewidth=0.9)
        for ax in (az, aphi, amu):
            ax.axvline(t["i_c"], color=c, linewidth=0.6, linestyle=":")
        if finite(g.get("phi_at_ic")):
            aphi.plot([t["i_c"]], [g["phi_at_ic"]], marker="*", color=c, markersize=10,
                      markeredgecolor="k", markeredgewidth=0.5, linestyle="none")
    mf = g["mu_fit"]
    if mf["ok"]:
        amu.plot(xs, [mu_model(mf, x) for x in xs], color=c, linewidth=0.9)


def rigidity_against_kappa(series, colour, aic, abeta, aphic):
    """I_c, β and φ(I_c) against κ, one point per group."""
    # μ_eff's line is broken at the same I_c, so only the z breakpoint is drawn.
    n = against_kappa(aic, series, lambda g: g["transition"]["i_c"] if g["transition"]["ok"] else None,
                      lambda g: g["transition"].get("i_c_se"), label="I_c (z)")
    aic.axhline(0.5, color="0.5", linewidth=0.6, linestyle="--")
    aic.set_ylabel("I at the transition")
    aic.set_title("z breakpoint I_c")
    empty_note(aic, n)
    n = against_kappa(abeta, series, lambda g: g["beta"]["beta"] if g["beta"]["ok"] else None,
                      lambda g: g["beta"].get("beta_err"))
    abeta.axhline(1.0, color="0.5", linewidth=0.6, linestyle="--")
    abeta.set_ylabel("β (Eq. 9)")
    abeta.set_title("β fitted per κ")
    empty_note(abeta, n)
    n = against_kappa(aphic, series, lambda g: g.get("phi_at_ic"), lambda g: g.get("phi_at_ic_err"))
    aphic.axhline(0.52, color="0.5", linewidth=0.6, linestyle="--")
    aphic.set_ylabel("φ(I_c)")
    aphic.set_title("packing fraction at the transition")
    empty_note(aphic, n)
    kappas = sorted(colour)
    for ax in (aic, abeta, aphic):
        ax.set_xscale("log")
        ax.set_xlabel("κ = (Y*/P)^(2/3)")
        # κ often spans less than a decade: label the measured κ themselves.
        if kappas:
            ax.set_xticks(kappas)
            ax.set_xticklabels([f"{k:.4g}" for k in kappas], fontsize=7)
            ax.set_xlim(kappas[0] / 1.3, kappas[-1] * 1.3)
        if ax.get_legend_handles_labels()[0]:
            ax.legend(fontsize=6)


def rigidity(series, path):
    """z(I), phi(I), mu_eff(I) coloured by kappa; I_c, beta and phi(I_c) against kappa."""
    fig, axes = plt.subplots(2, 3, figsize=(13.0, 7.5))
    (az, aphi, amu), (aic, abeta, aphic) = axes
    colour = kappa_colours(series)
    rigidity_runs(series, colour, az, aphi, amu)
    for ax, name in ((az, "z"), (aphi, "φ"), (amu, "μ_eff")):
        ax.set_xlabel("I")
        ax.set_ylabel(name)
        ax.set_xscale("log")
    az.set_yscale("log")
    az.set_title("coordination number (dotted: I_c per κ)")
    aphi.axhline(0.52, color="0.5", linewidth=0.6, linestyle="--")
    aphi.set_title("packing fraction (star: φ at I_c)")
    amu.set_title("effective friction with two-segment fits")
    rigidity_against_kappa(series, colour, aic, abeta, aphic)
    if az.get_legend_handles_labels()[0]:
        fig.legend(*az.get_legend_handles_labels(), fontsize=7, loc="upper center",
                   ncol=min(4, len(az.get_legend_handles_labels()[0])),
                   bbox_to_anchor=(0.5, 1.0))
    for a in fig.axes:
        if a.get_xscale() == "log":
            a.xaxis.set_minor_formatter(NullFormatter())
    # I often spans less than a decade, with no major tick inside: label the
    # minor ticks of the I axes then, in plain numbers.
    for a in (az, aphi, amu):
        lo, hi = a.get_xlim()
        if lo > 0 and hi / lo < 10:
            a.xaxis.set_minor_formatter(FuncFormatter(lambda v, _: f"{v:.2g}"))
            a.tick_params(axis="x", which="minor", labelsize=7)
    # z spans about one decade: label its minor ticks too, in plain numbers.
    plain = FuncFormatter(lambda v, _: f"{v:.2g}")
    az.yaxis.set_major_formatter(plain)
    az.yaxis.set_minor_formatter(plain)
    az.tick_params(axis="y", which="minor", labelsize=7)
    fig.tight_layout(rect=(0, 0, 1, 0.93))
    fig.savefig(path, dpi=100)
    plt.close(fig)
