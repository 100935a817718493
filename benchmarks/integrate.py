"""Time `integrate` on the paper's four cases over their whole run and print a table of the
deflection at t_end and the wall time per tolerance (DOP853, n = 3)."""

import argparse
import time

import appendage as ap


def main():
    parser = argparse.ArgumentParser(description=__doc__)
    parser.add_argument("--rtol", type=float, nargs="+", default=[1e-8, 1e-10, 1e-12])
    parser.add_argument("--cases", nargs="+", default=list(ap.CASE_NAMES),
                        choices=ap.CASE_NAMES)
    args = parser.parse_args()
    print(f"{'case':<12} {'rtol':>7} {'t_end (s)':>9} {'deflection at t_end (m)':>24} "
          f"{'wall time (s)':>13}")
    for name in args.cases:
        case = ap.paper_case(name)
        for rtol in args.rtol:
            start = time.perf_counter()
            solution = ap.integrate(case, [0.0, case.t_end], rtol=rtol)
            elapsed = time.perf_counter() - start
            print(f"{name:<12} {rtol:>7.0e} {case.t_end:>9.0f} {solution.deflection[-1]:>24.10f} "
                  f"{elapsed:>13.2f}", flush=True)


if __name__ == "__main__":
    main()
