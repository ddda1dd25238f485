# sim/: the Box2D world, robot, lidar, people and scenario files. Owns Box2D.
sidestep_module(sidestep_sim sim sidestep_core box2d::box2d yaml-cpp)
