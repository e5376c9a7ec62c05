#!/usr/bin/env python3
"""What the CPUs' gaps alone allow a team of two (docs/performance.md, "Where the two-thread
step waits"). Each thread does --work-us of work a step; gaps strike each CPU at random
(--gaps-per-s a second, exponential lengths of --mean-gap-us on average: bench_lines' gap rows).
A thread may start step n once it has finished step n - 1 and the other thread has finished step
n - 1 - slack: slack 0 is a team that meets every step (today's engine), a larger slack a sweep
that lets a thread run ahead on its interior. Prints the step's mean time and the speed-up over
one thread doing both threads' work with its own gaps. No latency between the CPUs is modelled.

Usage: bench/gap_model.py [--work-us 133] [--gaps-per-s 1700] [--mean-gap-us 15] [--steps 40000]
"""
import argparse
import random


def gaps_in(span_us, rate_per_us, mean_us, rng):
    total, at = 0.0, rng.expovariate(rate_per_us)
    while at < span_us:
        total += rng.expovariate(1.0 / mean_us)
        at += rng.expovariate(rate_per_us)
    return total


def main():
    p = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    p.add_argument("--work-us", type=float, default=133.0)
    p.add_argument("--gaps-per-s", type=float, default=1700.0)
    p.add_argument("--mean-gap-us", type=float, default=15.0)
    p.add_argument("--steps", type=int, default=40000)
    p.add_argument("--seed", type=int, default=1)
    a = p.parse_args()
    if a.work_us <= 0 or a.gaps_per_s <= 0 or a.mean_gap_us <= 0 or a.steps < 10:
        p.error("--work-us, --gaps-per-s and --mean-gap-us must be > 0, --steps at least 10")
    rng = random.Random(a.seed)
    rate = a.gaps_per_s * 1e-6
    g = [[gaps_in(a.work_us, rate, a.mean_gap_us, rng) for _ in range(a.steps)] for _ in range(2)]
    one = sum(2 * a.work_us + gaps_in(2 * a.work_us, rate, a.mean_gap_us, rng) for _ in range(a.steps)) / a.steps
    print(f"| slack, steps | mean step, us | speed-up over one thread |\n|---|---|---|")
    for slack in (0, 1, 2, 4):
        done = [[0.0] * a.steps for _ in range(2)]
        for n in range(a.steps):
            for me in (0, 1):
                own = done[me][n - 1] if n else 0.0
                other = done[1 - me][n - 1 - slack] if n - 1 - slack >= 0 else 0.0
                done[me][n] = max(own, other) + a.work_us + g[me][n]
        step = max(done[0][-1], done[1][-1]) / a.steps
        print(f"| {slack} | {step:.1f} | {one / step:.3f} |")
    print(f"# one thread loses {100 * (one - 2 * a.work_us) / (2 * a.work_us):.2f} % of its time to gaps")


if __name__ == "__main__":
    main()
