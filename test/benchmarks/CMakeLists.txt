# Google Benchmark targets (never run by ctest).
