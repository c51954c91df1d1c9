"""Performance measurements (run by hand or `make bench`), not tests.

Step loops run with one BLAS thread (a multi-threaded OpenBLAS on these small products is
many times slower on shared cores); parallelism comes from shards. Importing this package
sets that for the process; `bench_policy_fit` still measures the alternative explicitly.
"""

from threadpoolctl import threadpool_limits

threadpool_limits(1)
