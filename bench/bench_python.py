#!/usr/bin/env python3
"""The Python bindings' cost against the C++ they call (tripod15 inverse dynamics).

    PYTHONPATH=build/python /usr/bin/python3 bench/bench_python.py [--check]

1. batched: m.inverse_dynamics on an (N, 15) batch of N = 10 000 random states,
   against the plain C++ loop over the same states (inverse_dynamics on one
   Data<M>, timed inside the same module: m._cpp_inverse_dynamics_seconds).
   Goal: within 1.5 times the C++ loop.
2. one call: m.inverse_dynamics(q, qd, qdd) on (15,) arrays, against the C++
   call on the same state (the loop over N copies of it, divided by N).
   Goal: the difference, the bindings' overhead, at most 1 microsecond.

Each time is the fastest of several repetitions (docs/performance.md's
method: the minimum is the least disturbed by the machine's load).
--check exits 1 if a goal is missed.
"""

import argparse
import sys
import timeit

import numpy as np

import tripodyn


def batched(m, n, repeats):
    rng = np.random.default_rng(1)
    q, qd, qdd = (rng.uniform(-1, 1, (n, m.nq)) for _ in range(3))
    cpp = m._cpp_inverse_dynamics_seconds(q, qd, qdd, repeats)
    py = min(timeit.repeat(lambda: m.inverse_dynamics(q, qd, qdd), number=1, repeat=repeats))
    return cpp / n, py / n


def one_call(m, calls, repeats):
    rng = np.random.default_rng(2)
    q, qd, qdd = (rng.uniform(-1, 1, m.nq) for _ in range(3))
    n = 10000
    cpp = m._cpp_inverse_dynamics_seconds(*(np.tile(x, (n, 1)) for x in (q, qd, qdd)), repeats) / n
    py = min(timeit.repeat(lambda: m.inverse_dynamics(q, qd, qdd), number=calls, repeat=repeats)) / calls
    return cpp, py


def main():
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--check", action="store_true", help="exit 1 if a goal is missed")
    parser.add_argument("--repeats", type=int, default=30)
    args = parser.parse_args()
    m = tripodyn.models.tripod15()
    cpp_b, py_b = batched(m, 10000, args.repeats)
    cpp_1, py_1 = one_call(m, 20000, max(5, args.repeats // 3))
    ratio, overhead = py_b / cpp_b, py_1 - cpp_1
    print(f"tripod15 inverse_dynamics, batch of 10 000: C++ loop {cpp_b * 1e9:.1f} ns/state, "
          f"Python batched {py_b * 1e9:.1f} ns/state: {ratio:.3f} x (goal <= 1.5)")
    print(f"tripod15 inverse_dynamics, one call: C++ {cpp_1 * 1e9:.1f} ns, Python {py_1 * 1e9:.1f} ns: "
          f"overhead {overhead * 1e9:.0f} ns (goal <= 1000)")
    if args.check and (ratio > 1.5 or overhead > 1e-6):
        sys.exit(1)


if __name__ == "__main__":
    main()
