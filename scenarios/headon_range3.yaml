# Generalization suite (issue 12): head-on with the lidar limited to 3 m (the baseline's
# costmap marks only 2.5 m anyway), so the mover is detected late. The scene of headon.yaml.
experiment:
  name: headon_range3
  scenario: headon.yaml
  trials: 50
  methods: [proposed, baseline]
  seed: 1
  sweep:
    - {key: obstacles.0.speed, label: speed, unit: m/s, values: [0.4, 0.8, 1.2]}
    - {key: lidar.range_max, unit: m, values: [3]}
