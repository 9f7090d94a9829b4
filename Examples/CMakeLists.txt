# Example programs and benchmarks, built against the module.
