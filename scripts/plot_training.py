#!/usr/bin/env python3
"""Learning curve of a `dfslam train` run: train / validation losses and the real clip's scores.

    scripts/plot_training.py MODEL_DIR/training_log.txt OUT.png

Reads the log's lines "it N mean_loss L recon_l1 R pred_l1 P kl K ...", "validation it N loss L
recon_l1 R pred_l1 P kl K" and "real it N ... pred_absrel A ... median_absrel M ...". Needs
matplotlib (Debian: python3-matplotlib); writes to a temporary name and renames.
"""
import os
import re
import sys

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402


def fields(line):
    toks = line.split()
    out = {}
    for i in range(len(toks) - 1):
        try:
            out[toks[i]] = float(toks[i + 1])
        except ValueError:
            pass
    return out


def main():
    log, png = sys.argv[1], sys.argv[2]
    train, val, real = {}, {}, {}
    with open(log) as f:
        for line in f:
            if line.startswith("it "):
                d = fields(line)
                train[int(d["it"])] = d
            elif line.startswith("validation it "):
                d = fields(line)
                val[int(d["it"])] = d
            elif line.startswith("real it "):
                d = fields(line)
                real[int(d["it"])] = d
    fig, ax = plt.subplots(1, 3, figsize=(16, 4.5))
    for key, a in (("recon_l1", ax[0]), ("pred_l1", ax[1])):
        for name, series, style in (("train", train, "-"), ("validation (held-out scenes)", val, "o-")):
            its = sorted(series)
            a.plot(its, [series[i].get(key, float("nan")) for i in its], style, label=name, ms=3)
        a.set_title(key + " (summed over levels, proximity)")
        a.set_xlabel("iteration")
        a.set_yscale("log")
        a.grid(True, alpha=0.3)
        a.legend()
    its = sorted(real)
    for key, label in (("pred_absrel", "prediction absrel (metric)"), ("median_absrel", "prediction absrel (median-scaled)"),
                       ("code_absrel", "best code absrel")):
        ax[2].plot(its, [real[i].get(key, float("nan")) for i in its], "o-", label=label, ms=3)
    for y, label in ((0.459, "shipped metric 0.459"), (0.20, "target metric 0.20"), (0.12, "target median 0.12")):
        ax[2].axhline(y, ls=":", lw=1, color="grey")
        ax[2].text(0.01, y, label, fontsize=7, va="bottom", transform=ax[2].get_yaxis_transform())
    ax[2].set_title("real clip (tum_fr1_xyz_head, 32 frames)")
    ax[2].set_xlabel("iteration")
    ax[2].grid(True, alpha=0.3)
    ax[2].legend()
    fig.tight_layout()
    tmp = png + ".tmp.png"
    fig.savefig(tmp, dpi=90)
    os.replace(tmp, png)


if __name__ == "__main__":
    main()
