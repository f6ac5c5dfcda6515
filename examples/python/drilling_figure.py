"""The drilling job from Python (docs/python.md): the MET survival curve of each joint, for the paper's study
(one body, the 50th-percentile man) and for the same job done by a mixed workforce, and the mixed
workforce's share of workers who cannot hold the 180 s task against their stature; saved as one figure.

    PYTHONPATH=build/release/python python3 examples/python/drilling_figure.py --output drilling.png
"""

import argparse

import matplotlib

matplotlib.use("Agg")  # no display needed: the figure goes to a file
import matplotlib.pyplot as plt  # noqa: E402
import numpy  # noqa: E402

import ergopop  # noqa: E402


def survival_curve(axes, endurance_s, label, style):
    met = numpy.sort(endurance_s)
    holding = 1.0 - numpy.arange(1, met.size + 1) / met.size
    axes.step(met, 100.0 * holding, where="post", label=label, linestyle=style)


def main():
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--workers", type=int, default=100_000)
    parser.add_argument("--output", default="drilling.png")
    args = parser.parse_args()

    figure, (survival, risk) = plt.subplots(1, 2, figsize=(11, 4.2))
    for study, style in (("drilling", "-"), ("drilling_mixed_workforce", "--")):
        result = ergopop.run(study, workers=args.workers, per_worker=True)
        w = result.workers
        duration_s = result["grid"]["duration_s"]
        for j, joint in enumerate(w["joints"]):
            survival_curve(survival, w["endurance_s"][j], f"{joint} ({study})", style)
            share = result["population"][joint]["fraction_not_sustaining"]
            print(f"{study} {joint}: {100.0 * share:.1f} % of {args.workers} workers cannot sustain {duration_s:g} s")
    # The mixed workforce (the last run): ten stature bins of equal headcount.
    stature = w["stature_m"]
    edges = numpy.quantile(stature, numpy.linspace(0.0, 1.0, 11))
    bin_of = numpy.clip(numpy.digitize(stature, edges[1:-1]), 0, 9)
    centres = [stature[bin_of == b].mean() for b in range(10)]
    for j, joint in enumerate(w["joints"]):
        exhausted = w["exhausted"][j] == 1
        risk.plot(centres, [100.0 * exhausted[bin_of == b].mean() for b in range(10)], marker="o", label=joint)
    survival.axvline(duration_s, color="grey", linestyle=":", linewidth=1)
    survival.set(xlabel="time held, s", ylabel="workers still holding, %", title="MET survival curve",
                 xlim=(0, 3 * duration_s))
    risk.set(xlabel="stature, m", ylabel=f"cannot sustain {duration_s:g} s, %",
             title="Risk against stature (mixed workforce)")
    for axes in (survival, risk):
        axes.grid(alpha=0.3)
        axes.legend(fontsize="small")
    figure.tight_layout()
    figure.savefig(args.output, dpi=120)
    print(f"wrote {args.output}")


if __name__ == "__main__":
    main()
