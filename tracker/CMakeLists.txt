# tracker/: the paper's Section III. Pure library: Eigen and value types only.
sidestep_module(sidestep_tracker tracker Eigen3::Eigen)
