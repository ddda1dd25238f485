# Generalization suite (issue 12): head-on with 0.2 s between a command and the wheels, told
# to the stack (delays.compensation: predict, ours) or not (none: the experiments preset's
# stacks estimate it online, planner.delay_estimate). The scene of headon.yaml.
experiment:
  name: headon_delay
  scenario: headon.yaml
  trials: 50
  methods: [proposed, baseline]
  seed: 1
  sweep:
    - {key: obstacles.0.speed, label: speed, unit: m/s, values: [0.4, 0.8, 1.2]}
    - {key: delays.actuation_s, unit: s, values: [0.2]}
    - {key: delays.compensation, values: [none, predict]}   # issue 12: the stack predicts across the delay
