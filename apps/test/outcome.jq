# A summary.json without what depends on timing or on the machine: two runs of the same drives
# (any --jobs, interrupted and resumed or not, sharded and merged or not) must agree on the rest.
del(.machine)
| .scenarios[] |= (
    del(.build_ms, .solve_ms, .cycle_ms, .histograms.build, .histograms.solve, .histograms.cycle)
    | .by_state_dim |= map({nx, cycles, work_mean, work_max})
    | .by_state_dim_sums |= map([.[0], .[1], .[6], .[7]]))
