# sim/: the Box2D world, robot, lidar, people and scenario files. Owns Box2D.
sidestep_module(sidestep_sim sim box2d::box2d yaml-cpp sidestep_tracker)
