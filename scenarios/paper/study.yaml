# The paper's autonomy inference study (§5.4) with simulated subjects: `telos study`.
# Every key and the reason for every value that is not a default are in docs/study.md.
# Subjects follow the calibrated correlated operator model (docs/operator.md, docs/realism.md).
name: paper-study
description: "Autonomy inference study: 12 + 12 novice and 3 + 3 end-user subjects, between-subjects interface"
seed: 1
interfaces: [joystick, sip-n-puff]
training:
  scenario: "training-{interface}.yaml"
  repetitions: 2
  beta_range: [0, 20]
tasks:
  - {name: task1, scenario: "task1-{interface}.yaml"}
  - {name: task2, scenario: "task2-{interface}.yaml"}
  - {name: task3, scenario: "task3-{interface}.yaml"}
  - {name: task4, scenario: "task4-{interface}.yaml"}
assistance: [rbii-1, rbii-2]
groups:
  - name: novice
    profile: novice
    model: correlated
    subjects: {joystick: 12, sip-n-puff: 12}
    params:
      beta_true: {lognormal: [4.0, 0.35], range: [1.0, 12.0]}
      tremor_sd: {lognormal: [0.02, 0.3], range: [0.005, 0.08]}
      reaction_delay_s: {normal: [0.2, 0.04], range: [0.1, 0.4]}
      switch_time_joystick_s: {normal: [0.3, 0.05], range: [0.15, 0.6]}
      switch_time_sip_n_puff_s: {normal: [0.6, 0.1], range: [0.3, 1.2]}
      # The calibrated correlated model (docs/realism.md), spread between subjects; no rim
      # pushes (docs/study.md says why):
      correlation_time_s: {lognormal: [0.808, 0.3], range: [0.2, 4.0]}
      direction_error_sd_rad: {lognormal: [0.767, 0.3], range: [0.15, 1.5]}
      magnitude_noise_sd: 0.138
      gain_per_s: 2.33
      idle_rate_per_s: {lognormal: [0.0346, 0.5], range: [0.003, 0.4]}
      idle_median_s: {lognormal: [4.0, 0.4], range: [0.8, 16.0]}
      idle_log_sd: 0.8
      release_angle_rad: {normal: [0.171, 0.05], range: [0.0, 0.5]}
      rim_push: 0
      square_gate: 1
  - name: end-user
    profile: end-user
    model: correlated
    subjects: {joystick: 3, sip-n-puff: 3}
    params:
      beta_true: {lognormal: [1.5, 0.4], range: [0.3, 6.0]}
      tremor_sd: {lognormal: [0.06, 0.35], range: [0.01, 0.2]}
      reaction_delay_s: {normal: [0.3, 0.06], range: [0.15, 0.6]}
      switch_time_joystick_s: {normal: [0.45, 0.08], range: [0.2, 0.9]}
      switch_time_sip_n_puff_s: {normal: [0.9, 0.15], range: [0.45, 1.8]}
      # The calibrated correlated model (docs/realism.md), spread between subjects, on the
      # end-user profile's own gain and magnitude noise; no rim pushes (docs/study.md says why):
      correlation_time_s: {lognormal: [0.808, 0.3], range: [0.2, 4.0]}
      direction_error_sd_rad: {lognormal: [0.767, 0.3], range: [0.15, 1.5]}
      idle_rate_per_s: {lognormal: [0.0346, 0.5], range: [0.003, 0.4]}
      idle_median_s: {lognormal: [4.0, 0.4], range: [0.8, 16.0]}
      idle_log_sd: 0.8
      release_angle_rad: {normal: [0.171, 0.05], range: [0.0, 0.5]}
      rim_push: 0
      square_gate: 1
# Every claim's verdict is also judged at these settings (docs/study.md, "Robustness"): other
# study seeds, a grid of the memory-based estimator's cost scale λ (1/m) and RBII's proximity
# scale κ (1/m) around the defaults, and each operator model: the population's own (correlated),
# the boltzmann population of earlier studies (the same subjects, without hesitation, letting go
# or the square gate), and the submovement model with the profile calibrated on recorded gamepad
# users (docs/realism.md) for the novices; end users keep their profile.
robustness:
  seeds: [1, 9173, 4421]
  memory_cost_scale: [30, 100, 300]
  kappa: [1, 2, 4]
  operators:
    - correlated
    - name: boltzmann
      set: {operator.model: boltzmann, operator.params.idle_rate_per_s: 0,
            operator.params.release_angle_rad: 0, operator.params.square_gate: 0,
            operator.params.rim_push: 0}
    - {name: calibrated-submovement, model: submovement, profile: {novice: calibrated-gamepad}}
