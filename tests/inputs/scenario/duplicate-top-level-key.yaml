# A valid scenario (calibrate-skin, small): the corpus's scenario cases are this with one fault each.
name: corpus-calibrate
section: "§2.3"
summary: a small poking run
experiment: calibrate-skin
plant: rig
robot: humanoid23.urdf
options: {seed: 1, force_noise: 0.3}
runs:
  - {name: quick, pokes_per_minute: 5, rest_samples: 5}
metrics:
  - {key: quick.datasets, min: 7, max: 7}
plant: mujoco
