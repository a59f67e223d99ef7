"""ColdSprayBench's Python analysis: the figures and tables made from csbench's
run, sweep and threshold directories.

Each tool is a module with its own command line, run from the repository
root, e.g.

  /usr/bin/python3 -m benchmarks.analysis.agreement_table --help

What the modules import of each other (no cycles):

  csbench_runs          nothing: what the tools read of csbench's output (runs,
                        records and their validity, series, frames, sweeps,
                        threshold directories)
  derived               csbench_runs: the numbers the tables share (Richardson
                        extrapolation, a ladder's convergence, the bisections,
                        the end of loading) and the atomic write of a table
  fem_interpenetration  csbench_runs: FEM element frames, nodes through the surface
  fem_interface_sheets  and fem_interpenetration: how thin the interface elements get
  threshold_report      csbench_runs, derived: the report of `sweep_figures threshold`
  the other tools       those above, never one another

Debian's python3-numpy, python3-matplotlib and python3-h5py only.
"""
