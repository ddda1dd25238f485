# core/: the value types and formulas every layer shares (pose, scan, grid, angles,
# segment distance, Wilson interval, input bounds and error types). Eigen only.
sidestep_module(sidestep_core core Eigen3::Eigen)
