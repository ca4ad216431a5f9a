# bench/: benchmarks with reproducible commands (see README "Benchmarks").
