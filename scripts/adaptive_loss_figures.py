#!/usr/bin/env python3
"""Why the truncated-likelihood Barron alpha (Chebrolu et al.) adapts badly to GNSS residuals: figures.

Inputs are rfgo_replay outputs (--residuals) of one dataset and rfgo_eval's errors.csv:
  FIXED      prefix of a fixed-Barron run (FIXED_residuals.csv: the residual distributions)
  TRUNCATED  prefix of a run with robust.adaptive.method truncated_likelihood (TRUNCATED_status.csv: alpha)
  ERRORS     errors.csv of rfgo_eval --output-dir with the methods named in --methods
Writes into OUT:
  alpha_time.png       alpha over time, the residuals' robust spread, the 2D errors of the methods
  residuals_cn0.png    whitened-residual densities of the high- and low-C/N0 signals (log scale) with Gaussian fits
  alpha_truncation.png the alpha estimate of the same windows for truncation bounds tau 3 ... 50, standardized or not
  alpha_groups.png     the alpha each signal class would get alone (C/N0 >= 35 and < 35 dB-Hz) against the pooled one
and prints the figures' numbers. The estimate is recomputed here from the newest-epoch residuals of the last
20 epochs (the estimator uses the window's residuals at the current solve; the two agree closely).

usage: adaptive_loss_figures.py FIXED TRUNCATED ERRORS OUT [--methods fixed,truncated,...] [--window 20]
Needs numpy and matplotlib (Debian's /usr/bin/python3).
"""
import argparse
import csv
import os

import numpy as np
import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402

ALPHAS = np.round(np.arange(-4.0, 2.0001, 0.05), 4)
LINE_OF_SIGHT_CN0_DBHZ = 35.0  # signals at or above count as line-of-sight-like (no NLOS labels exist)


def barron_zeta(z, alpha):
    """The normalized Barron loss zeta(z = (r/c)^2, alpha) (barron_loss.h)."""
    z = np.asarray(z, float)
    if alpha == 2.0:
        return 0.5 * z
    if alpha == 0.0:
        return np.log1p(0.5 * z)
    b = abs(alpha - 2.0)
    return b / alpha * np.expm1(0.5 * alpha * np.log1p(z / b))


_LOG_PARTITION = {}


def log_partition(alpha, tau):
    """log of the truncated partition function 2 * integral_0^tau exp(-zeta(x^2, alpha)) dx."""
    key = (alpha, tau)
    if key not in _LOG_PARTITION:
        x = np.linspace(0.0, tau, 4001)
        _LOG_PARTITION[key] = np.log(2.0 * np.trapz(np.exp(-barron_zeta(x * x, alpha)), x))
    return _LOG_PARTITION[key]


def alpha_estimate(residuals, scale=1.2, tau=5.0, standardize=True):
    """alpha minimizing the truncated negative log-likelihood (alpha_estimator.h) on a grid of 0.05."""
    r = np.asarray(residuals, float)
    if standardize:
        r = r / max(1.4826 * np.median(np.abs(r)), 1e-6)
    z = np.minimum((r / scale) ** 2, tau * tau)
    nll = [barron_zeta(z, a).sum() + len(z) * log_partition(a, tau) for a in ALPHAS]
    return float(ALPHAS[int(np.argmin(nll))])


def read_csv(path):
    with open(path) as stream:
        return list(csv.DictReader(row for row in stream if not row.startswith("#")))


def epochs_of_residuals(prefix):
    """{time of week: [(whitened, cn0, elevation)]} of the used signals (usage 0)."""
    epochs = {}
    for row in read_csv(prefix + "_residuals.csv"):
        if row["usage"] != "0":
            continue
        epochs.setdefault(float(row["gps_tow_s"]), []).append(
            (float(row["whitened"]), float(row["cn0_dbhz"]), float(row["elevation_deg"])))
    return epochs


def windows(epochs, size, stride):
    times = sorted(epochs)
    for i in range(size - 1, len(times), stride):
        yield times[i], np.array([v for t in times[i - size + 1:i + 1] for v in epochs[t]])


def figure_alpha_time(truncated, errors, methods, epochs, size, out):
    status = [r for r in read_csv(truncated + "_status.csv") if r["state"] == "running"]
    t = np.array([float(r["gps_tow_s"]) for r in status])
    alpha = np.array([float(r["alpha"]) for r in status])
    spread_t, spread = [], []
    for time, values in windows(epochs, size, 1):
        spread_t.append(time)
        spread.append(1.4826 * np.median(np.abs(values[:, 0])))
    fig, axes = plt.subplots(3, 1, figsize=(10, 8), sharex=True)
    axes[0].plot(t - t[0], alpha, lw=0.8)
    axes[0].set_ylabel("alpha (truncated likelihood)")
    axes[1].plot(np.array(spread_t) - t[0], spread, lw=0.8, color="C2")
    axes[1].set_ylabel("1.4826 median |r| of the window")
    for method in methods:
        rows = [r for r in errors if r["method"] == method]
        axes[2].plot([float(r["gps_tow_s"]) - t[0] for r in rows], [float(r["err_2d_m"]) for r in rows],
                     lw=0.8, label=method)
    axes[2].set_ylabel("2D error [m]")
    axes[2].set_xlabel("time [s]")
    axes[2].legend()
    fig.tight_layout()
    fig.savefig(os.path.join(out, "alpha_time.png"), dpi=110)
    print("alpha: median %.2f, share at 2 (Gaussian) %.0f %%, share <= 0 %.0f %%" %
          (np.median(alpha), 100 * np.mean(alpha >= 1.999), 100 * np.mean(alpha <= 0)))
    print("window spread: median %.2f, 5-95 %% %.2f-%.2f" % (np.median(spread), *np.percentile(spread, [5, 95])))


def figure_residuals(epochs, out):
    values = np.array([v for rows in epochs.values() for v in rows])
    r, cn0 = values[:, 0], values[:, 1]
    groups = [("C/N0 >= %g dB-Hz" % LINE_OF_SIGHT_CN0_DBHZ, cn0 >= LINE_OF_SIGHT_CN0_DBHZ),
              ("C/N0 < %g dB-Hz" % LINE_OF_SIGHT_CN0_DBHZ, cn0 < LINE_OF_SIGHT_CN0_DBHZ)]
    bins = np.linspace(-15, 30, 181)
    fig, ax = plt.subplots(figsize=(9, 5))
    for k, (label, mask) in enumerate(groups):
        sigma = 1.4826 * np.median(np.abs(r[mask]))
        ax.hist(r[mask], bins=bins, density=True, histtype="step", color="C%d" % k,
                label="%s: %d, robust sigma %.2f, mean %.2f, |r| > 3: %.0f %%" %
                (label, mask.sum(), sigma, r[mask].mean(), 100 * np.mean(np.abs(r[mask]) > 3)))
        x = np.linspace(-15, 30, 400)
        ax.plot(x, np.exp(-0.5 * (x / sigma) ** 2) / (sigma * np.sqrt(2 * np.pi)), "--", color="C%d" % k, lw=0.8)
        print("%s: %d residuals, robust sigma %.2f, mean %.2f, |r|>3 %.1f %%, |r|>5 %.1f %%" %
              (label, mask.sum(), sigma, r[mask].mean(), 100 * np.mean(np.abs(r[mask]) > 3),
               100 * np.mean(np.abs(r[mask]) > 5)))
    ax.set_yscale("log")
    ax.set_ylim(1e-4, 2)
    ax.set_xlabel("whitened pseudorange residual (fixed Barron run)")
    ax.set_ylabel("density")
    ax.legend(fontsize=8)
    fig.tight_layout()
    fig.savefig(os.path.join(out, "residuals_cn0.png"), dpi=110)


def figure_truncation(epochs, size, out):
    taus = [3.0, 5.0, 10.0, 20.0, 50.0]
    rows = [(t, [alpha_estimate(v[:, 0], tau=tau) for tau in taus], alpha_estimate(v[:, 0], standardize=False))
            for t, v in windows(epochs, size, 5)]
    fig, ax = plt.subplots(figsize=(8, 4.5))
    data = [[row[1][k] for row in rows] for k in range(len(taus))] + [[row[2] for row in rows]]
    ax.boxplot(data, labels=["tau %g" % tau for tau in taus] + ["tau 5, not\nstandardized"])
    ax.set_ylabel("alpha estimate of the window")
    fig.tight_layout()
    fig.savefig(os.path.join(out, "alpha_truncation.png"), dpi=110)
    for label, column in zip(["tau %g" % tau for tau in taus] + ["tau 5 unstandardized"], data):
        print("%s: alpha median %.2f, 25-75 %% %.2f..%.2f" % (label, np.median(column), *np.percentile(column, [25, 75])))


def figure_groups(epochs, size, out):
    times, pooled, high, low = [], [], [], []
    for t, v in windows(epochs, size, 5):
        mask = v[:, 1] >= LINE_OF_SIGHT_CN0_DBHZ
        if mask.sum() < 8 or (~mask).sum() < 8:
            continue
        times.append(t)
        pooled.append(alpha_estimate(v[:, 0]))
        high.append(alpha_estimate(v[mask, 0]))
        low.append(alpha_estimate(v[~mask, 0]))
    t0 = times[0]
    fig, ax = plt.subplots(figsize=(10, 4))
    ax.plot(np.array(times) - t0, pooled, label="all signals (what the estimator uses)")
    ax.plot(np.array(times) - t0, high, label="C/N0 >= %g alone" % LINE_OF_SIGHT_CN0_DBHZ)
    ax.plot(np.array(times) - t0, low, label="C/N0 < %g alone" % LINE_OF_SIGHT_CN0_DBHZ)
    ax.set_xlabel("time [s]")
    ax.set_ylabel("alpha estimate (tau 5)")
    ax.legend(fontsize=8)
    fig.tight_layout()
    fig.savefig(os.path.join(out, "alpha_groups.png"), dpi=110)
    print("alpha medians: pooled %.2f, high C/N0 %.2f, low C/N0 %.2f" %
          (np.median(pooled), np.median(high), np.median(low)))


def main():
    parser = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    parser.add_argument("fixed")
    parser.add_argument("truncated")
    parser.add_argument("errors")
    parser.add_argument("out")
    parser.add_argument("--methods", default="fixed,truncated")
    parser.add_argument("--window", type=int, default=20)
    args = parser.parse_args()
    os.makedirs(args.out, exist_ok=True)
    epochs = epochs_of_residuals(args.fixed)
    figure_alpha_time(args.truncated, read_csv(args.errors), args.methods.split(","),
                      epochs_of_residuals(args.truncated), args.window, args.out)
    figure_residuals(epochs, args.out)
    figure_truncation(epochs, args.window, args.out)
    figure_groups(epochs, args.window, args.out)


if __name__ == "__main__":
    main()
