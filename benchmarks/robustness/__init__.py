"""Families of bad inputs and faults for benchmarks/robustness_bench.py.

Each family module has ``FAMILY`` (its name) and ``trials(workdir: Path) ->
Iterator[Trial]``: it makes its own inputs under ``workdir`` and runs the real
`semplan` command (or the library) on each, judging what a person would see.
"""
