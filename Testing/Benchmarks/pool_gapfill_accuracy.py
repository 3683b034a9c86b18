#!/usr/bin/python3
"""Pool the tables of several BenchGapFillAccuracy runs (one per seed) into the issue's targets.

  for s in 2026 7 99; do Testing/benchmarks/BenchGapFillAccuracy --gaps 200 --seed $s ... \
      > acc-$s.txt; done
  /usr/bin/python3 pool_gapfill_accuracy.py acc-2026.txt acc-7.txt acc-99.txt

Every seed hides the same number of gaps of each length in each take, so every run has the same
number of hidden samples per row and the pooled RMSE is sqrt(mean of the runs' RMSE^2); the
oracle and the Bezier floor are pooled the same way from their ratios times the spline's RMSE.
Prints, per take and gap length: Bezier alpha=auto / spline, the floor of the paper's form,
Auto / spline for each run and pooled, and Auto / the best single method (pooled)."""
import math
import sys


def parse(path):
    rmse, ratios = {}, {}
    with open(path) as f:
        for line in f:
            c = [x.strip() for x in line.strip().strip("|").split("|")]
            if len(c) == 8 and "gaps)" in c[1]:
                length, gaps = int(c[1].split()[0]), c[1].split("(")[1]
                rmse[(c[0], length, c[2])] = float(c[3])
                rmse[(c[0], length, "gaps")] = gaps
            elif len(c) == 9 and c[1].isdigit():
                key = (c[0], int(c[1]))
                ratios[key] = {"floor": float(c[3]), "oracle": float(c[6])}
    return rmse, ratios


def pooled(values):
    return math.sqrt(sum(v * v for v in values) / len(values))


def main(paths):
    runs = [parse(p) for p in paths]
    keys = [k for k in runs[0][1] if all(k in r[1] for r in runs)]
    methods = sorted({m for (_, _, m) in runs[0][0]} - {"auto", "gaps"})
    print("| take | gap | a=auto / spline | bezier floor / spline | auto / spline (%s) | "
          "auto / spline pooled | auto / best single (best) | oracle / spline |"
          % ", ".join("run %d" % (i + 1) for i in range(len(runs))))
    print("|---|---|---|---|---|---|---|---|")
    for take, length in keys:
        if len({r[0][(take, length, "gaps")] for r in runs}) != 1:
            sys.exit("%s %d: the runs hid different numbers of gaps" % (take, length))

        def rm(method):
            return [r[0][(take, length, method)] for r in runs]
        spline = pooled(rm("spline"))
        auto = pooled(rm("auto"))
        bez = pooled(rm("bezier a=auto"))
        floor = pooled([r[1][(take, length)]["floor"] * r[0][(take, length, "spline")]
                        for r in runs])
        oracle = pooled([r[1][(take, length)]["oracle"] * r[0][(take, length, "spline")]
                         for r in runs])
        best = min(methods, key=lambda m: pooled(rm(m)))
        each = ", ".join("%.3g" % (a / s) for a, s in zip(rm("auto"), rm("spline")))
        print("| %s | %d | %.3g | %.3g | %s | %.3g | %.3g (%s) | %.3g |" % (
            take, length, bez / spline, floor / spline, each, auto / spline,
            auto / pooled(rm(best)), best, oracle / spline))


if __name__ == "__main__":
    if len(sys.argv) < 2:
        sys.exit(__doc__)
    main(sys.argv[1:])
