#!/usr/bin/python3
"""Plots of an rfgo_eval run (Debian's /usr/bin/python3 with python3-matplotlib and python3-numpy).

Reads errors.csv, trajectories.csv and metrics.csv that `rfgo_eval --output-dir DIR` writes and draws
into the same folder:
  trajectory.png     every trajectory over the reference (east/north, equal scale)
  enu_errors.png     east, north and up errors over time, one line per method
  error_2d_time.png  2D error over time for all methods
  error_2d_pdf.png   histogram and KDE of the 2D errors (Gaussian, reflected at 0, Silverman bandwidth)
  error_2d_cdf.png   empirical CDF of the 2D errors, with the median and 95th percentile marked
  stanford_<method>.png  Stanford plot (horizontal error against the horizontal protection level, 2D histogram
                     of the epochs) of every method with protection levels
Usage: rfgo_eval_plots.py --input-dir DIR [--title TEXT] [--dpi N]
"""
import argparse
import csv
import os
import sys

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
import numpy as np  # noqa: E402


def read_columns(path):
    """CSV -> {method: {column: np.array}} (the 'method' column groups the rows)."""
    groups = {}
    order = []
    with open(path, newline="") as handle:
        for row in csv.DictReader(handle):
            method = row.pop("method")
            if method not in groups:
                groups[method] = {key: [] for key in row}
                order.append(method)
            for key, value in row.items():
                groups[method][key].append(float(value) if value not in ("", None) else np.nan)
    return order, {m: {k: np.asarray(v) for k, v in cols.items()} for m, cols in groups.items()}


def method_colors(methods):
    palette = plt.get_cmap("tab10")
    return {method: palette(i % 10) for i, method in enumerate(methods)}


LINE_STYLES = ("-", "--", "-.", ":")


def method_styles(methods):
    return {method: LINE_STYLES[i % len(LINE_STYLES)] for i, method in enumerate(methods)}


def break_gaps(time, *series):
    """Inserts NaN where consecutive samples are more than 1.5 median steps apart, so lines do not bridge gaps."""
    if time.size < 3:
        return (time,) + series
    steps = np.diff(time)
    positive = steps[steps > 0]
    if positive.size == 0:
        return (time,) + series
    gaps = np.where(steps > 1.5 * np.median(positive))[0] + 1
    return tuple(np.insert(values.astype(float), gaps, np.nan) for values in (time,) + series)


def relative_time(tow, start):
    return tow - start


def robust_bandwidth(values):
    """Silverman's rule of thumb 0.9 min(SD, IQR/1.34) n^(-1/5). (Leave-one-out cross-validation was tried:
    with time-correlated errors it under-smooths badly; a MAD-based spread makes sparse tails wiggle.)"""
    spread = np.std(values, ddof=1)
    q75, q25 = np.percentile(values, [75, 25])
    if q75 > q25:
        spread = min(spread, (q75 - q25) / 1.34)
    return 0.9 * spread * values.size ** (-1.0 / 5.0)


def reflected_kde(samples, grid):
    """Gaussian KDE of non-negative errors, reflected at zero (no mass below 0), with the Silverman
    bandwidth. (A KDE of log(error) was tried: it vanishes at 0 but wiggles at small errors and smears the
    NLOS-biased second mode.)"""
    samples = samples[np.isfinite(samples)]
    if samples.size < 2 or np.std(samples) == 0.0:
        return None
    bandwidth = robust_bandwidth(samples)
    if not bandwidth > 0.0:
        return None
    def kernel_sum(centres):
        z = (grid[:, None] - centres[None, :]) / bandwidth
        return np.exp(-0.5 * z * z).sum(axis=1)
    return (kernel_sum(samples) + kernel_sum(-samples)) / (samples.size * bandwidth * np.sqrt(2.0 * np.pi))


def save(figure, directory, name, dpi):
    path = os.path.join(directory, name)
    figure.savefig(path, dpi=dpi)
    plt.close(figure)
    print("wrote", path)


def stanford_plot(name, error, level, title, directory, dpi):
    """Horizontal error against HPL: the epochs as a 2D histogram, the diagonal, misleading information below it."""
    valid = np.isfinite(error) & np.isfinite(level)
    error, level = error[valid], level[valid]
    if error.size == 0:
        return
    upper = max(float(np.nanpercentile(np.concatenate([error, level]), 99.5)) * 1.1, 1e-3)
    bins = np.linspace(0.0, upper, 81)
    figure, axis = plt.subplots(figsize=(6.8, 6.0))
    counts, x_edges, y_edges = np.histogram2d(error, level, bins=[bins, bins])
    counts[counts == 0] = np.nan
    mesh = axis.pcolormesh(x_edges, y_edges, counts.T, cmap="viridis", norm=matplotlib.colors.LogNorm())
    figure.colorbar(mesh, ax=axis, label="epochs")
    axis.plot([0.0, upper], [0.0, upper], color="black", linewidth=1.0)
    misleading = int(np.sum(error > level))
    axis.text(0.97 * upper, 0.05 * upper, f"misleading information\n(error > HPL): {misleading}", ha="right", va="bottom")
    axis.text(0.03 * upper, 0.95 * upper, f"{error.size} epochs\nmedian HPL {np.median(level):.2f} m", ha="left", va="top")
    axis.set_xlim(0.0, upper)
    axis.set_ylim(0.0, upper)
    axis.set_aspect("equal")
    axis.set_xlabel("horizontal error [m]")
    axis.set_ylabel("horizontal protection level [m]")
    axis.set_title(f"{title}: Stanford plot, {name}")
    figure.tight_layout()
    save(figure, directory, f"stanford_{name.replace(' ', '_').replace('/', '_')}.png", dpi)


def main():
    parser = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    parser.add_argument("--input-dir", required=True)
    parser.add_argument("--title", default="rfgo_eval")
    parser.add_argument("--dpi", type=int, default=100)
    args = parser.parse_args()
    directory = args.input_dir
    methods, errors = read_columns(os.path.join(directory, "errors.csv"))
    trajectory_names, trajectories = read_columns(os.path.join(directory, "trajectories.csv"))
    colors = method_colors([name for name in trajectory_names if name != "reference"])
    styles = method_styles([name for name in trajectory_names if name != "reference"])
    if "reference" not in trajectories:
        sys.exit("trajectories.csv has no reference")
    start = trajectories["reference"]["gps_tow_s"][0]

    # 1. Trajectories over the reference.
    figure, axis = plt.subplots(figsize=(7.5, 7.0))
    reference = trajectories["reference"]
    axis.plot(reference["east_m"], reference["north_m"], color="black", linewidth=2.4, label="reference", zorder=1)
    end = reference["gps_tow_s"][-1]
    for name in trajectory_names:
        if name == "reference":
            continue
        points = trajectories[name]
        inside = (points["gps_tow_s"] >= start - 1.0) & (points["gps_tow_s"] <= end + 1.0)
        _, east, north = break_gaps(points["gps_tow_s"][inside], points["east_m"][inside], points["north_m"][inside])
        axis.plot(east, north, color=colors[name], linestyle=styles[name], linewidth=1.0, marker=".", markersize=2.5,
                  label=name, zorder=2, alpha=0.85)
    axis.plot(reference["east_m"][0], reference["north_m"][0], "o", color="black", markersize=7, zorder=3)
    axis.annotate("start", (reference["east_m"][0], reference["north_m"][0]), textcoords="offset points", xytext=(6, 6))
    axis.set_xlabel("east [m]")
    axis.set_ylabel("north [m]")
    axis.set_aspect("equal", adjustable="datalim")
    axis.grid(True, alpha=0.3)
    axis.legend(loc="best")
    axis.set_title(f"{args.title}: trajectories over the reference")
    figure.tight_layout()
    save(figure, directory, "trajectory.png", args.dpi)

    # 2. ENU errors over time.
    figure, axes = plt.subplots(3, 1, figsize=(9.0, 7.5), sharex=True)
    for axis, column, label in zip(axes, ("err_east_m", "err_north_m", "err_up_m"), ("east", "north", "up")):
        for name in methods:
            data = errors[name]
            time, values = break_gaps(relative_time(data["gps_tow_s"], start), data[column])
            axis.plot(time, values, color=colors.get(name), linestyle=styles.get(name, "-"), linewidth=0.9, label=name)
        axis.axhline(0.0, color="grey", linewidth=0.6)
        axis.set_ylabel(f"{label} error [m]")
        axis.grid(True, alpha=0.3)
    axes[0].legend(loc="upper right", ncol=min(4, len(methods)))
    axes[-1].set_xlabel(f"time since GPS TOW {start:.0f} s [s]")
    axes[0].set_title(f"{args.title}: ENU errors (estimate - reference)")
    figure.tight_layout()
    save(figure, directory, "enu_errors.png", args.dpi)

    # 3. 2D error over time.
    figure, axis = plt.subplots(figsize=(9.0, 4.5))
    for name in methods:
        data = errors[name]
        time, values = break_gaps(relative_time(data["gps_tow_s"], start), data["err_2d_m"])
        axis.plot(time, values, color=colors.get(name), linestyle=styles.get(name, "-"), linewidth=1.0, label=name)
    axis.set_xlabel(f"time since GPS TOW {start:.0f} s [s]")
    axis.set_ylabel("2D error [m]")
    axis.set_ylim(bottom=0.0)
    axis.grid(True, alpha=0.3)
    axis.legend(loc="upper right")
    axis.set_title(f"{args.title}: 2D error over time")
    figure.tight_layout()
    save(figure, directory, "error_2d_time.png", args.dpi)

    # 4. PDF: histogram + KDE.
    all_errors = np.concatenate([errors[name]["err_2d_m"] for name in methods]) if methods else np.zeros(1)
    upper = float(np.nanpercentile(all_errors, 99.5)) * 1.1 if all_errors.size else 1.0
    upper = max(upper, 1e-3)
    grid = np.linspace(0.0, upper, 400)
    bins = np.linspace(0.0, upper, 41)
    figure, axis = plt.subplots(figsize=(8.0, 4.8))
    for name in methods:
        data = errors[name]["err_2d_m"]
        axis.hist(data, bins=bins, density=True, color=colors.get(name), alpha=0.25, edgecolor="none")
        density = reflected_kde(data, grid)
        if density is not None:
            axis.plot(grid, density, color=colors.get(name), linestyle=styles.get(name, "-"), linewidth=1.8,
                      label=f"{name} (n={data.size})")
    axis.set_xlim(0.0, upper)
    axis.set_xlabel("2D error [m]")
    axis.set_ylabel("probability density [1/m]")
    axis.grid(True, alpha=0.3)
    axis.legend(loc="upper right")
    axis.set_title(f"{args.title}: PDF of the 2D error (histogram + KDE)")
    figure.tight_layout()
    save(figure, directory, "error_2d_pdf.png", args.dpi)

    # 5. CDF.
    figure, axis = plt.subplots(figsize=(8.0, 4.8))
    for name in methods:
        data = np.sort(errors[name]["err_2d_m"][np.isfinite(errors[name]["err_2d_m"])])
        if data.size == 0:
            continue
        probability = np.arange(1, data.size + 1) / data.size
        axis.step(data, probability, where="post", color=colors.get(name), linestyle=styles.get(name, "-"), linewidth=1.6,
                  label=f"{name}: median {np.percentile(data, 50):.2f} m, p95 {np.percentile(data, 95):.2f} m")
    for level in (0.5, 0.95):
        axis.axhline(level, color="grey", linewidth=0.7, linestyle="--")
    axis.set_xlim(0.0, upper)
    axis.set_ylim(0.0, 1.01)
    axis.set_xlabel("2D error [m]")
    axis.set_ylabel("fraction of epochs")
    axis.grid(True, alpha=0.3)
    axis.legend(loc="lower right")
    axis.set_title(f"{args.title}: CDF of the 2D error")
    figure.tight_layout()
    save(figure, directory, "error_2d_cdf.png", args.dpi)

    # 6. Stanford plots of the methods with protection levels.
    for name in methods:
        data = errors[name]
        if "hpl_m" in data and np.any(np.isfinite(data["hpl_m"])):
            stanford_plot(name, data["err_2d_m"], data["hpl_m"], args.title, directory, args.dpi)


if __name__ == "__main__":
    main()
