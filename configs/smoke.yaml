# A small triaxial test that finishes in well under a minute on 2 cores: the README's main
# job and the suite's end-to-end test. 50 fibers of aspect ratio 10 (4 elements each).
name: smoke
experiment: triaxial
seed: 1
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
  aspect_ratio: 10
  elements_per_fiber: auto
  count: 50
triaxial:
  confining_pressure: 1.0e4
  initial_solid_fraction: 0.1
  compression_strain_rate: 2.0
  final_strain: 0.15
  preparation_damping: 20.0
output:
  directory: results
  sample_strain: 0.002
  snapshot_strain: 0.05
  bond_force_strains: [0.05, 0.1, 0.15]
  thermo_interval: 2000
