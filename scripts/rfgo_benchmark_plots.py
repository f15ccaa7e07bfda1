#!/usr/bin/python3
"""Figures of an rfgo_benchmark run (Debian's /usr/bin/python3 with python3-matplotlib and python3-numpy).

  rfgo_benchmark_plots.py report --input-dir DIR [--title T]
reads errors.csv, trajectories.csv, metrics.csv, satellites.csv and draws
  trajectory.png     all trajectories over the reference (east/north, equal scale, legend outside)
  enu_errors.png     east, north, up error over time of the main methods
  error_2d_time.png  2D error over time, one panel per method (same axes), all methods
  error_2d_pdf.png   density (Gaussian KDE, reflected at 0) of the 2D error, x up to the 99th percentile
  error_2d_cdf.png   empirical CDF of the 2D error
  satellites.png     satellites received / used / down-weighted over time (RFGO and RFGO adaptive)
  alpha.png          the Barron alpha over time of the adaptive run, and the epochs where it chose Huber
  stanford_RFGO.png, stanford_RFGO+TDCP.png  Stanford plots (rfgo_eval_plots.py) of the rows with protection levels
  rfgo_benchmark_plots.py grid --input-dir DIR [--title T]
reads grid.csv and draws grid_search.png (objective and 2D RMSE heat maps, the choice and the paper's point).
"""
import argparse
import csv
import math
import os

import matplotlib

matplotlib.use("Agg")
import matplotlib.colors  # noqa: E402
import matplotlib.pyplot as plt  # noqa: E402
import numpy as np  # noqa: E402

from rfgo_eval_plots import stanford_plot  # noqa: E402  (beside this script)

MAIN = ["WLS", "RTKLIB SPP", "EKF", "LC FGO", "SFGO", "RFGO", "RFGO adaptive", "batch RFGO"]


TEXT_COLUMNS = {"loss"}  # kept as strings; every other column is numeric (NaN where it is not)


def read_groups(path):
    groups, order = {}, []
    with open(path, newline="") as handle:
        for row in csv.DictReader(handle):
            method = row.pop("method")
            if method not in groups:
                groups[method] = {key: [] for key in row}
                order.append(method)
            for key, value in row.items():
                if key in TEXT_COLUMNS:
                    groups[method][key].append(value or "")
                    continue
                try:
                    groups[method][key].append(float(value))
                except (TypeError, ValueError):
                    groups[method][key].append(np.nan)
    return order, {m: {k: np.asarray(v) for k, v in cols.items()} for m, cols in groups.items()}


def with_gaps(t, *series):
    """Inserts NaN where the time step exceeds 3x the median step, so that lines do not bridge outages."""
    t = np.asarray(t, dtype=float)
    if t.size < 3:
        return (t,) + tuple(np.asarray(y, dtype=float) for y in series)
    steps = np.diff(t)
    cut = np.where(steps > 3.0 * np.median(steps))[0] + 1
    return (np.insert(t, cut, np.nan),) + tuple(np.insert(np.asarray(y, dtype=float), cut, np.nan) for y in series)


def styles(methods):
    # Saturated colours only: tab10, then Dark2's eight, so that up to 18 methods get distinct colours; the
    # line style also changes after every ten methods (the 16 rows of a benchmark used to repeat colours).
    colours = [plt.get_cmap("tab10")(i) for i in range(10)] + [plt.get_cmap("Dark2")(i) for i in range(8)]
    dashes = ["-", "--", "-.", ":"]
    return {m: dict(color=colours[i % len(colours)], linestyle=dashes[(i // 10) % 4]) for i, m in enumerate(methods)}


def save(fig, directory, name):
    fig.savefig(os.path.join(directory, name), dpi=90, bbox_inches="tight")
    plt.close(fig)


def trajectory_plot(directory, title, order, tracks, style):
    fig, ax = plt.subplots(figsize=(9, 7))
    ref = tracks.get("reference")
    if ref is not None:
        ax.plot(ref["east_m"], ref["north_m"], color="black", linewidth=2.5, label="reference", zorder=1)
    for m in order:
        if m == "reference" or m not in tracks:  # a method that did not run (e.g. RTKLIB without RINEX)
            continue
        _, east, north = with_gaps(tracks[m]["gps_tow_s"], tracks[m]["east_m"], tracks[m]["north_m"])
        ax.plot(east, north, linewidth=0.9, label=m, zorder=2, **style[m])
    if ref is not None and len(ref["east_m"]):
        # Frame the reference (with a margin): outliers of the worst methods must not shrink the interesting part.
        e, n = ref["east_m"], ref["north_m"]
        span = max(np.nanmax(e) - np.nanmin(e), np.nanmax(n) - np.nanmin(n), 20.0)
        ax.set_xlim(np.nanmin(e) - 0.15 * span, np.nanmax(e) + 0.15 * span)
        ax.set_ylim(np.nanmin(n) - 0.15 * span, np.nanmax(n) + 0.15 * span)
    ax.set_aspect("equal", adjustable="box")
    ax.set_xlabel("east [m]")
    ax.set_ylabel("north [m]")
    ax.set_title(f"{title}: trajectories")
    ax.grid(alpha=0.3)
    ax.legend(loc="upper left", bbox_to_anchor=(1.01, 1.0), fontsize=8)
    save(fig, directory, "trajectory.png")


def enu_plot(directory, title, order, errors, style):
    methods = [m for m in MAIN if m in errors] or order[:6]
    fig, axes = plt.subplots(3, 1, figsize=(11, 8), sharex=True)
    t0 = min(np.nanmin(errors[m]["gps_tow_s"]) for m in methods)
    for axis, key, label in zip(axes, ["err_east_m", "err_north_m", "err_up_m"], ["east", "north", "up"]):
        values = []
        for m in methods:
            t, y = with_gaps(errors[m]["gps_tow_s"] - t0, errors[m][key])
            axis.plot(t, y, linewidth=0.8, label=m, **style[m])
            values.append(errors[m][key])
        both = np.abs(np.concatenate(values))
        limit = np.nanpercentile(both, 99) * 1.1 if both.size else 1.0
        axis.set_ylim(-limit, limit)
        axis.set_ylabel(f"{label} error [m]")
        axis.grid(alpha=0.3)
    axes[-1].set_xlabel(f"time since GPS TOW {t0:.0f} s [s]")
    axes[0].set_title(f"{title}: ENU errors (y range: 99th percentile of |error|)")
    axes[0].legend(loc="upper left", bbox_to_anchor=(1.01, 1.0), fontsize=8)
    save(fig, directory, "enu_errors.png")


def error_time_plot(directory, title, order, errors, style):
    methods = [m for m in order if m in errors]
    columns = 2
    rows = math.ceil(len(methods) / columns)
    fig, axes = plt.subplots(rows, columns, figsize=(12, 1.6 * rows + 1), sharex=True, sharey=True, squeeze=False)
    t0 = min(np.nanmin(errors[m]["gps_tow_s"]) for m in methods)
    all_errors = np.concatenate([errors[m]["err_2d_m"] for m in methods])
    limit = max(np.nanpercentile(all_errors, 99), 1.0)
    for i, m in enumerate(methods):
        axis = axes[i // columns][i % columns]
        e = errors[m]["err_2d_m"]
        axis.plot(*with_gaps(errors[m]["gps_tow_s"] - t0, e), linewidth=0.8, color=style[m]["color"])
        rms = math.sqrt(np.nanmean(e ** 2)) if e.size else float("nan")
        axis.text(0.01, 0.92, f"{m}: RMSE {rms:.2f} m", transform=axis.transAxes, fontsize=8, va="top",
                  bbox=dict(facecolor="white", alpha=0.7, edgecolor="none"))
        axis.set_ylim(0, limit)
        axis.grid(alpha=0.3)
    for j in range(len(methods), rows * columns):
        axes[j // columns][j % columns].axis("off")
    fig.supxlabel(f"time since GPS TOW {t0:.0f} s [s]")
    fig.supylabel("2D error [m] (clipped at the 99th percentile of all)")
    fig.suptitle(f"{title}: 2D error over time")
    fig.tight_layout()
    save(fig, directory, "error_2d_time.png")


def kde(values, grid):
    values = values[np.isfinite(values)]
    if values.size < 2:
        return np.zeros_like(grid)
    # Silverman's robust rule (min of SD and IQR / 1.34): multi-modal errors (an SPP phase while aligning and
    # a fused phase) are not smoothed into one broad hump.
    spread = min(np.std(values), (np.percentile(values, 75) - np.percentile(values, 25)) / 1.34)
    bandwidth = 0.9 * max(spread, 1e-2) * values.size ** (-0.2)
    density = np.zeros_like(grid)
    for mirror in (values, -values):  # reflected at 0 (errors are non-negative)
        density += np.exp(-0.5 * ((grid[:, None] - mirror[None, :]) / bandwidth) ** 2).sum(axis=1)
    return density / (values.size * bandwidth * math.sqrt(2 * math.pi))


def distribution_plots(directory, title, order, errors, style):
    methods = [m for m in order if m in errors]
    all_errors = np.concatenate([errors[m]["err_2d_m"] for m in methods])
    upper = max(np.nanpercentile(all_errors, 99), 1.0)
    grid = np.linspace(0, upper, 400)
    fig, ax = plt.subplots(figsize=(10, 5.5))
    for m in methods:
        ax.plot(grid, kde(errors[m]["err_2d_m"], grid), linewidth=1.1, label=m, **style[m])
    ax.set_xlim(0, upper)
    ax.set_xlabel("2D error [m] (up to the 99th percentile of all methods)")
    ax.set_ylabel("density [1/m]")
    ax.set_title(f"{title}: PDF of the 2D error (Gaussian KDE, reflected at 0)")
    ax.grid(alpha=0.3)
    ax.legend(loc="upper left", bbox_to_anchor=(1.01, 1.0), fontsize=8)
    save(fig, directory, "error_2d_pdf.png")
    fig, ax = plt.subplots(figsize=(10, 5.5))
    for m in methods:
        e = np.sort(errors[m]["err_2d_m"][np.isfinite(errors[m]["err_2d_m"])])
        if e.size:
            ax.step(e, np.arange(1, e.size + 1) / e.size, where="post", linewidth=1.1, label=m, **style[m])
    # Logarithmic error axis: the good methods crowd the first metres on a linear one.
    lower = max(np.nanpercentile(all_errors, 0.5), 0.05)
    ax.set_xscale("log")
    ax.set_xlim(lower, max(np.nanmax(all_errors), 1.0) * 1.05)
    ax.set_ylim(0, 1.01)
    ax.set_xlabel("2D error [m] (log scale)")
    ax.set_ylabel("fraction of matched epochs")
    ax.set_title(f"{title}: CDF of the 2D error")
    ax.grid(alpha=0.3)
    ax.legend(loc="upper left", bbox_to_anchor=(1.01, 1.0), fontsize=8)
    save(fig, directory, "error_2d_cdf.png")


def satellite_plots(directory, title, satellites):
    methods = [m for m in ["RFGO", "RFGO adaptive"] if m in satellites]
    if methods:
        fig, axes = plt.subplots(len(methods), 1, figsize=(11, 3.2 * len(methods)), sharex=True, squeeze=False)
        t0 = min(np.nanmin(satellites[m]["gps_tow_s"]) for m in methods)
        for axis, m in zip(axes[:, 0], methods):
            s = satellites[m]
            t = s["gps_tow_s"] - t0
            axis.plot(t, s["received"], color="tab:gray", linewidth=1.0, label="received")
            axis.plot(t, s["used"], color="tab:blue", linewidth=1.0, label="used")
            axis.plot(t, s["downweighted"], color="tab:red", linewidth=1.0, label="down-weighted (weight < 0.5)")
            axis.set_ylabel(f"{m}\nsatellites")
            axis.set_ylim(-0.5, max(np.nanmax(s["received"]) + 2, 5))  # a zero count stays visible
            axis.grid(alpha=0.3)
            axis.legend(loc="upper left", bbox_to_anchor=(1.01, 1.0), fontsize=8)
        axes[-1, 0].set_xlabel(f"time since GPS TOW {t0:.0f} s [s]")
        axes[0, 0].set_title(f"{title}: satellites per epoch")
        save(fig, directory, "satellites.png")
    if "RFGO adaptive" in satellites:
        s = satellites["RFGO adaptive"]
        fig, ax = plt.subplots(figsize=(11, 3.5))
        t = s["gps_tow_s"] - s["gps_tow_s"][0]
        ax.plot(t, s["alpha"], color="tab:purple", linewidth=1.0, label="adaptive alpha (Barron epochs)")
        huber = np.array([name == "huber" for name in s.get("loss", [])], dtype=bool)
        if huber.any():  # the adaptive search chose the Huber density (robust.adaptive.huber_candidate)
            top = np.nanmax(np.append(s["alpha"], 1.0)) + 0.3
            ax.plot(t[huber], np.full(int(huber.sum()), top), "|", color="tab:green", markersize=8,
                    label=f"Huber chosen ({100.0 * huber.mean():.0f} % of epochs)")
        ax.axhline(-0.75, color="black", linestyle="--", linewidth=0.8, label="paper's fixed alpha -0.75")
        ax.set_xlabel(f"time since GPS TOW {s['gps_tow_s'][0]:.0f} s [s]")
        ax.set_ylabel("Barron alpha")
        ax.set_title(f"{title}: the loss of the adaptive run")
        ax.grid(alpha=0.3)
        ax.legend(loc="upper left", bbox_to_anchor=(1.01, 1.0), fontsize=8)
        save(fig, directory, "alpha.png")


def report(directory, title):
    order, errors = read_groups(os.path.join(directory, "errors.csv"))
    _, tracks = read_groups(os.path.join(directory, "trajectories.csv"))
    _, satellites = read_groups(os.path.join(directory, "satellites.csv"))
    with open(os.path.join(directory, "metrics.csv"), newline="") as handle:
        all_methods = [row["method"] for row in csv.DictReader(handle)]
    style = styles(all_methods)
    trajectory_plot(directory, title, all_methods, tracks, style)
    if order:
        enu_plot(directory, title, order, errors, style)
        error_time_plot(directory, title, order, errors, style)
        distribution_plots(directory, title, order, errors, style)
    satellite_plots(directory, title, satellites)
    for name in ("RFGO", "RFGO+TDCP"):
        if name in errors and "hpl_m" in errors[name] and np.any(np.isfinite(errors[name]["hpl_m"])):
            stanford_plot(name, errors[name]["err_2d_m"], errors[name]["hpl_m"], title, directory, 100)


def grid_plot(directory, title):
    rows = list(csv.DictReader(open(os.path.join(directory, "grid.csv"), newline="")))
    alphas = sorted({float(r["alpha"]) for r in rows})
    scales = sorted({float(r["scale"]) for r in rows})
    objective = np.full((len(alphas), len(scales)), np.nan)
    rmse = np.full_like(objective, np.nan)
    for r in rows:
        i, j = alphas.index(float(r["alpha"])), scales.index(float(r["scale"]))
        objective[i, j] = float(r["mean_squared_residual_m2"])
        rmse[i, j] = float(r["rmse_2d_m"]) if r["rmse_2d_m"] not in ("", "nan") else np.nan
    best = np.unravel_index(np.nanargmin(objective), objective.shape)
    panels = [(objective, "mean squared pseudorange residual [m²]")]
    if np.isfinite(rmse).any():
        panels.append((rmse, "2D RMSE [m]"))
    fig, axes = plt.subplots(1, len(panels), figsize=(6.5 * len(panels), 5.5), squeeze=False)
    for axis, (values, label) in zip(axes[0], panels):
        finite = values[np.isfinite(values)]
        vmax = np.nanpercentile(finite, 90) if finite.size else 1.0  # outliers of bad points must not flatten the map
        rmse_panel = label.startswith("2D")
        # The RMSE on a log scale: the good region (within a few tens of percent of the best) must not be one colour.
        norm = (matplotlib.colors.LogNorm(vmin=finite.min(), vmax=max(vmax, finite.min() * 1.01))
                if rmse_panel and finite.size and finite.min() > 0 else matplotlib.colors.Normalize(vmax=vmax))
        image = axis.imshow(values, origin="lower", aspect="auto", cmap="viridis", norm=norm,
                            extent=[scales[0] - 0.05, scales[-1] + 0.05, alphas[0] - 0.25, alphas[-1] + 0.25])
        fig.colorbar(image, ax=axis, label=label)
        axis.plot(scales[best[1]], alphas[best[0]], marker="*", color="red", markersize=14, linestyle="none",
                  label=f"chosen: alpha {alphas[best[0]]:.2f}, c {scales[best[1]]:.1f}")
        axis.plot(1.2, -0.75, marker="o", markerfacecolor="none", color="magenta", markeredgewidth=2, markersize=11, linestyle="none",
                  label="paper: alpha -0.75, c 1.2")
        if label.startswith("2D") and np.isfinite(values).any():
            low = np.unravel_index(np.nanargmin(values), values.shape)
            axis.plot(scales[low[1]], alphas[low[0]], marker="x", color="orange", markersize=11, linestyle="none",
                      label=f"least RMSE: alpha {alphas[low[0]]:.2f}, c {scales[low[1]]:.1f}")
        axis.set_xlabel("scale c (whitened units)")
        axis.set_ylabel("shape alpha")
        axis.set_title(label + "\n(white: not evaluated; colour clipped at the 90th percentile" +
                       ("; log scale)" if rmse_panel else ")"), fontsize=10)
        axis.legend(loc="upper center", bbox_to_anchor=(0.5, -0.12), fontsize=8, ncol=1)
    fig.suptitle(f"{title}: grid search of the Barron (alpha, c)", y=1.02)
    save(fig, directory, "grid_search.png")


def main():
    parser = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    parser.add_argument("mode", choices=["report", "grid"])
    parser.add_argument("--input-dir", required=True)
    parser.add_argument("--title", default="rfgo_benchmark")
    arguments = parser.parse_args()
    if arguments.mode == "report":
        report(arguments.input_dir, arguments.title)
    else:
        grid_plot(arguments.input_dir, arguments.title)


if __name__ == "__main__":
    main()
