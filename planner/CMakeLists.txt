# planner/: global planner, compact TEB, costmap converter baseline. Pure library: core and Eigen only.
sidestep_module(sidestep_planner planner sidestep_core)
