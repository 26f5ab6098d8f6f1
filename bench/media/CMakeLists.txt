# Media benchmarks: MP4 encode throughput, thumbnails; and the regression layer's hashing and
# comparison at 1080p, timed beside the encoder they are weighed against.
toptrace_add_bench(media_bench SOURCES media_bench.cpp LIBS toptrace_regression toptrace_media)
