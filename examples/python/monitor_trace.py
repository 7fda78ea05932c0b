#!/usr/bin/env python3
"""Monitoring a recorded trace with pandas: run the reference scenario once into a directory
(trace.csv, as `cbfstl run` writes it), read trace.csv back with pandas, compute robustness
signals of two specifications over it with cbfstl's offline monitor, and plot them with
matplotlib into a PNG.

    PYTHONPATH=build/release/python python3 examples/python/monitor_trace.py [--out DIR]
        [--duration S] [--trace trace.csv]
"""

import argparse
import pathlib
import tempfile

import matplotlib

matplotlib.use("Agg")  # no display needed
import matplotlib.pyplot as plt  # noqa: E402
import pandas as pd  # noqa: E402

import cbfstl  # noqa: E402

REPOSITORY = pathlib.Path(__file__).resolve().parents[2]

SPECS = {
    # The user stays within 2.5 m of the robot over every 2 s window.
    "always[0,2](user.distance < 2.5)": "user within 2.5 m for the next 2 s",
    # The planar speed stays under the 1 m/s cap over every 3 s window.
    "always[0,3](robot.speed <= 1.0)": "speed under the cap for the next 3 s",
}


def main():
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--out", type=pathlib.Path, default=pathlib.Path("."),
                        help="directory for robustness.png (default .)")
    parser.add_argument("--duration", type=float, default=60.0, help="simulated time [s]")
    parser.add_argument("--trace", type=pathlib.Path, help="an existing trace.csv to monitor")
    args = parser.parse_args()

    if args.trace is None:
        run_dir = pathlib.Path(tempfile.mkdtemp(prefix="cbfstl-run-"))
        scenario = cbfstl.Scenario.load(REPOSITORY / "scenarios" / "reference.yaml")
        scenario.run(duration=args.duration, out_dir=run_dir)
        args.trace = run_dir / "trace.csv"
    frame = pd.read_csv(args.trace)
    print(f"{args.trace}: {len(frame)} samples, {len(frame.columns)} columns")

    fig, axes = plt.subplots(len(SPECS), 1, sharex=True, figsize=(8, 5))
    for ax, (text, title) in zip(axes, SPECS.items()):
        rho = cbfstl.monitor(text, frame)  # a DataFrame works as a dict of columns
        frame[f"rho: {title}"] = rho
        ax.plot(frame["time"], rho, lw=1)
        ax.axhline(0.0, color="k", lw=0.5)
        ax.fill_between(frame["time"], rho, 0, where=rho < 0, color="tab:red", alpha=0.3)
        ax.set_title(f"{title}:  {text}", fontsize=9)
        ax.set_ylabel("robustness")
        print(f"{text}: rho(t0) = {rho[0]:+.3f}, violated at {(rho < 0).sum()} samples")
    axes[-1].set_xlabel("time [s]")
    fig.tight_layout()
    args.out.mkdir(parents=True, exist_ok=True)
    png = args.out / "robustness.png"
    fig.savefig(png, dpi=100)
    print(f"wrote {png}")


if __name__ == "__main__":
    main()
