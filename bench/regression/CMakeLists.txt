# Regression benchmarks: `toptrace hash --check` on 100 PNGs at 1080p, and what one picture costs.
toptrace_add_bench(hash_folder_bench SOURCES hash_folder_bench.cpp LIBS toptrace_regression)
