# Media benchmarks: MP4 encode throughput, hashing and comparison at 1080p.
toptrace_add_bench(media_bench SOURCES media_bench.cpp LIBS toptrace_media)
