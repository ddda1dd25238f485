# Stress study with latency compensation (issue 12): headon_stress.yaml's grid where it has a
# delay, every stack told its delay (`delays.compensation: predict`, ours, both stacks). The
# delay-0 cells are left out: there compensation predicts nothing and they equal headon_stress's.
# 3 speeds x 3 delays x 3 ranges = 27 conditions x 2 methods. Why a study of its own and not an
# axis of headon_stress: docs/robustness.md ("Latency compensation in the stress grid").
experiment:
  name: headon_stress_predict
  scenario: headon.yaml
  trials: 50
  methods: [proposed, baseline]
  seed: 1
  sweep:
    - {key: obstacles.0.speed, label: speed, unit: m/s, values: [0.4, 0.8, 1.2]}
    - {key: delays.actuation_s, unit: s, values: [0.1, 0.2, 0.3]}
    - {key: lidar.range_max, unit: m, values: [3, 5, 20]}
    - {key: delays.compensation, values: [predict]}
