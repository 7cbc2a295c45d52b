# Benchmark programs: never run by the test suite.
