# planner/: global planner, compact TEB, costmap converter baseline. Pure library: Eigen only.
sidestep_module(sidestep_planner planner Eigen3::Eigen)
