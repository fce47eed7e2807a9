# Sensitivity of c (docs/reproduction.md, "Sensitivity"): fiber-wall friction equal to the fiber-fiber friction on the platens only (top and bottom walls), the lateral walls frictionless.
# The paper's AR-25 case and the AR-4 control, 10 kPa, mu 1.4, to strain 0.5, two seeds.
# fiberdem sweep configs/sensitivity/wall_friction_platens.yaml --out results/sensitivity/wall_friction_platens --jobs 2 --threads 1 --resume
base: ../paper_fig1_ar25.yaml
name: sensitivity-wall_friction_platens
replicas: 2
vary:
  fibers.aspect_ratio: [25, 4]
  contact.wall_friction: [1.4]
  contact.wall_friction_walls: [platens]
