# tracker/: the paper's Section III. Pure library: core and Eigen only.
sidestep_module(sidestep_tracker tracker sidestep_core)
