# A cantilever: one straight fiber of 10 elements (d = 2.4 mm, 60 mm tip to tip along x),
# element 0 held in place and orientation, a small constant downward force on the tip
# element. Global damping (decay rate g/2 = 10 1/s; the first bending mode is near 10 Hz)
# lets it settle well within the 1 s run to the static deflection F L^3 / (3 E I), about
# 0.4 mm with L ~ 49 mm from the fixed element's outer joint to the loaded element's centre.
# About 1e5 steps of 10 elements: a few seconds of run time.
experiment: scene
duration: 1.0                  # s
gravity: [0, 0, 0]             # the load is the tip force alone
global_damping: 20.0           # 1/s

material:
  density: 1261.0
  youngs_modulus: 6.35e6
  poisson_ratio: 0.45
  bond_damping: 0.1

scene:
  fibers:
    - start: [0, 0, 0]
      end: [0.06, 0, 0]
      diameter: 2.4e-3
      elements: 10
      fixed: [0]
      forces:
        - {element: 9, force: [0, 0, -1.0e-4]}

output:
  directory: results
  sample_time: 0.01            # s
