# A small study for the replay tests: one novice on the joystick, training, task 1 unassisted and
# with RBII-2 at the subject's β* (few trials, so cheap under ASan too). Its scenario files are
# the paper's: a test copies this file beside a copy of scenarios/paper.
name: one-novice
seed: 7
interfaces: [joystick]
training:
  scenario: "training-{interface}.yaml"
  repetitions: 1
tasks:
  - {name: task1, scenario: "task1-{interface}.yaml"}
assistance: [rbii-2]
groups:
  - name: novice
    profile: novice
    model: boltzmann
    subjects: {joystick: 1}
    params:
      beta_true: {lognormal: [4.0, 0.35], range: [1.0, 12.0]}
      magnitude_noise_sd: {normal: [0.14, 0.03], range: [0.05, 0.3]}
