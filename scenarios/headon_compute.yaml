# Compute time as latency (issue 11 sections 1 and 7): the head-on scene of
# scenarios/headon.yaml with each cycle's command delayed by compute_scale x the stack's
# measured compute time (a slower robot computer). Its trials depend on this machine's
# timing, so their records say deterministic: false. 3 speeds x 3 scales x 2 methods x 50
# trials = 900 trials. Run by `sidestep reproduce --extended`.
experiment:
  name: headon_compute
  scenario: headon.yaml
  trials: 50
  methods: [proposed, baseline]
  seed: 1
  sweep:
    - {key: obstacles.0.speed, label: speed, unit: m/s, values: [0.4, 0.8, 1.2]}
    - {key: delays.compute_scale, values: [0, 10, 30]}
