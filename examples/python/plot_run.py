#!/usr/bin/python3
"""A run plotted with matplotlib (Agg backend, writes a PNG): the paper-fig12 commands with a
gait, the speed against the command, the support pattern and the normalized foot positions."""

import argparse
from pathlib import Path

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
import numpy as np  # noqa: E402

import pedgait  # noqa: E402

ROOT = Path(__file__).resolve().parents[2]


def main():
    ap = argparse.ArgumentParser(description=__doc__)
    ap.add_argument("--gait", default="free")
    ap.add_argument("--scenario", default=str(ROOT / "scenarios" / "paper-fig12.yaml"))
    ap.add_argument("--out", default="run.png")
    args = ap.parse_args()

    run = pedgait.run(gait=args.gait, scenario=args.scenario)
    log = run.log
    t = log["t"]
    legs = [c[: -len("_phase")] for c in log if c.endswith("_phase")]
    fig, ax = plt.subplots(3, 1, figsize=(11, 8), sharex=True)
    ax[0].plot(t, log["cmd_v"], "--", label="command v [m/s]")
    ax[0].plot(t, log["v"], label="limited v [m/s]")
    ax[0].plot(t, log["cmd_w"], "--", label="command ω [rad/s]")
    ax[0].plot(t, log["w"], label="limited ω [rad/s]")
    ax[0].legend(loc="upper right", fontsize=8)
    for i, leg in enumerate(legs):
        support = log[f"{leg}_phase"] == "support"
        ax[1].fill_between(t, len(legs) - i - 0.4, len(legs) - i + 0.4, where=support, step="pre",
                           color="#2a6fba")
        ax[2].plot(t, np.nan_to_num(log[f"{leg}_lnorm"], nan=0.0) + 1.25 * (len(legs) - 1 - i),
                   label=leg)
    ax[1].set_yticks(range(len(legs), 0, -1), legs)
    ax[1].set_title("support pattern (bar: leg in support)")
    ax[2].set_title("l/l_max (offset per leg; 0 in the air)")
    ax[2].set_xlabel("t [s]")
    m = run.summary["metrics"]
    fig.suptitle(f"{run.gait} on {run.scenario}: {m['distance']:.2f} m, "
                 f"{m['stop_count']} stops, {m['spike_count']} spikes")
    fig.tight_layout()
    fig.savefig(args.out, dpi=100)
    print(f"wrote {args.out}")


if __name__ == "__main__":
    main()
