"""Where a run's nrmse comes from: the checker's nrmse of Test 1's filtered force split by time
window (its squared differences on the 5 ms grid of 0.3-2.0 s, arrivals lined up), so a run
whose error sits in the impact can be told from one that is off everywhere.

    python3 scripts/nrmse_by_window.py CHECKER RUN_DIR [RUN_DIR ...]

CHECKER is shared/checks/test1_force.py (the independent checker; its functions are used as
they are). For each run: the nrmse over all of 0.3-2.0 s, then the part of it each window
carries (sqrt of the window's share of the squared error, over the measured peak, so the parts'
squares add up to the whole's), and the nrmse the run would have without the impact window.
"""
import importlib.util
import math
import os
import sys

WINDOWS = [(0.3, 0.45, "impact 0.30-0.45 s"), (0.45, 1.2, "0.45-1.2 s"), (1.2, 2.0, "1.2-2.0 s")]


def main():
    spec = importlib.util.spec_from_file_location("checker", sys.argv[1])
    checker = importlib.util.module_from_spec(spec)
    spec.loader.exec_module(checker)
    exp = checker.experiment()
    exp_f = checker.triangular(exp)
    e = checker.summary(exp_f, exp)
    print("| run | nrmse | " + " | ".join(w[2] for w in WINDOWS) + " | without the impact |")
    print("|---|---:|" + "---:|" * len(WINDOWS) + "---:|")
    for run in sys.argv[2:]:
        sim = checker.read_sim(os.path.join(run, "probes", "column_force.csv"))
        sim_f = checker.triangular(sim)
        shift = checker.arrival(exp_f) - checker.arrival(sim_f)
        sim_f = [(t + shift, f) for t, f in sim_f]
        grid = [0.3 + 0.005 * k for k in range(int((2.0 - 0.3) / 0.005) + 1)]
        grid = [t for t in grid if sim_f[0][0] <= t <= sim_f[-1][0]]
        sq = {t: (checker.interp(sim_f, t) - checker.interp(exp_f, t)) ** 2 for t in grid}
        n = len(grid)
        whole = math.sqrt(sum(sq.values()) / n) / e["peak_N"]
        parts = [math.sqrt(sum(v for t, v in sq.items() if a <= t < b) / n) / e["peak_N"] for a, b, _ in WINDOWS]
        rest = [t for t in grid if t >= WINDOWS[0][1]]
        without = math.sqrt(sum(sq[t] for t in rest) / len(rest)) / e["peak_N"]
        name = os.path.basename(os.path.normpath(run))
        print(f"| {name} | {whole:.3f} | " + " | ".join(f"{p:.3f}" for p in parts) + f" | {without:.3f} |")


if __name__ == "__main__":
    main()
