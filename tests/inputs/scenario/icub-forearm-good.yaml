# A calibrate-skin scenario on another patch: iCub's real forearm taxels, no cover mesh.
name: corpus-icub-forearm
section: "§2.3"
summary: iCub's forearm geometry poked on the humanoid's forearm
experiment: calibrate-skin
plant: rig
robot: humanoid23.urdf
skin: {taxels: ../../../host/model/robots/icub/skin/positions/right_forearm_mesh.txt, frame: r_forearm}
runs:
  - {name: quick, pokes_per_minute: 5, rest_samples: 5}
metrics:
  - {key: quick.datasets, min: 7, max: 7}
