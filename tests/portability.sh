#!/usr/bin/env bash
# make portability: the unit tests and strict nbval under other processors' BLAS kernels and
# other thread counts, each in a plain environment (env -i: no variable of the caller's or of the
# Makefile's reaches pytest but PATH, HOME, LANG and the two OpenBLAS settings).
#
# OpenBLAS (the one numpy and scipy bundle) picks its kernels for the CPU it finds;
# OPENBLAS_CORETYPE forces another processor's, OPENBLAS_NUM_THREADS the thread count (capped at
# the number of cores). numpy's own loops (sin, exp, sums) dispatch on the CPU's features too:
# NPY_DISABLE_CPU_FEATURES=X86_V3 holds them to the SSE4.2 baseline, as on the processors named
# here, none of which has AVX2 or FMA. Before each run threadpoolctl must report, for every BLAS
# loaded, exactly the kernel and thread count asked for, and numpy no dispatch above its
# baseline, or the run would prove nothing.
#
# Usage: tests/portability.sh PYTHON CORETYPE:THREADS ...
set -euo pipefail
cd "$(dirname "$0")/.."
python=$1
shift
cores=$(nproc)
for config in "$@"; do
  coretype=${config%%:*}
  threads=${config##*:}
  expected=$(( threads < cores ? threads : cores ))
  run=(env -i PATH="$PATH" HOME="$HOME" LANG=C.UTF-8
       OPENBLAS_CORETYPE="$coretype" OPENBLAS_NUM_THREADS="$threads"
       NPY_DISABLE_CPU_FEATURES=X86_V3 "$python")
  "${run[@]}" - "$coretype" "$expected" <<'EOF'
import sys

import numpy
import scipy.linalg  # noqa: F401  (loads scipy's OpenBLAS)
from numpy._core._multiarray_umath import __cpu_dispatch__, __cpu_features__
from threadpoolctl import threadpool_info

coretype, threads = sys.argv[1], int(sys.argv[2])
found = [(i["filepath"].rsplit("/", 1)[-1], i["architecture"], i["num_threads"])
         for i in threadpool_info() if i["internal_api"] == "openblas"]
dispatched = [f for f in __cpu_dispatch__ if __cpu_features__.get(f)]
print(f"== BLAS {coretype}, {threads} thread(s): " + "; ".join(f"{f} {a} x{n}" for f, a, n in found)
      + f"; numpy {numpy.__version__} dispatches to {dispatched or 'its baseline only'}")
if len(found) < 2 or any((a, n) != (coretype, threads) for _, a, n in found):
    sys.exit(f"portability: asked for {coretype} x{threads}, threadpoolctl reports {found}")
if dispatched:
    sys.exit(f"portability: numpy still dispatches to {dispatched}")
EOF
  start=$SECONDS
  "${run[@]}" -m pytest -p no:cacheprovider -q tests book --nbval -m "not browser and not slow"
  echo "== BLAS $coretype, $threads thread(s): passed in $(( SECONDS - start )) s"
done
