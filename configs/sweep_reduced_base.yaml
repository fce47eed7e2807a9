# The base experiment of sweep_reduced.yaml: the paper's material and fiber diameter, a bed
# of 0.0203 kg (60 fibers at AR 25, ~890 at AR 2; about 600-900 elements whatever the AR,
# as the paper keeps the mass fixed) started at solid fraction 0.08 and compressed at
# 1 1/s to strain 0.25. The box (~0.06 m) is about one AR-25 fiber long: wall effects are
# strong for the long fibers, the price of a sweep two cores finish in an hour.
# An experiment file despite its name (no base/vary).
name: reduced-base
experiment: triaxial
seed: 1
threads: 0

material:
  density: 1261.0
  youngs_modulus: 6.35e6
  poisson_ratio: 0.45
  restitution: 0.5
  bond_damping: 0.1

contact:
  friction: 1.4
  wall_friction: 0.0

fibers:
  diameter: 2.4e-3
  aspect_ratio: 25
  elements_per_fiber: auto
  total_mass: 0.0203

triaxial:
  confining_pressure: 1.0e4
  initial_solid_fraction: 0.08
  compression_strain_rate: 1.0
  final_strain: 0.25
  preparation_damping: 20.0
  # 2 s (the default) was too short at 1 kPa for AR 10, mu 0.05: the unbalanced-force
  # ratio hovered around 0.05 (0.04-0.07) and both replicas failed preparation.
  preparation_max_time: 4.0

output:
  directory: results
  sample_strain: 0.005
  snapshot_strain: 0
  bond_force_strains: [0.125, 0.25]
  thermo_interval: 20000
