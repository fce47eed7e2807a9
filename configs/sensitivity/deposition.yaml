# Sensitivity of c (docs/reproduction.md, "Sensitivity"): gravity deposition in the fixed box, then the servo confinement (gravity off after the deposition).
# The paper's AR-25 case and the AR-4 control, 10 kPa, mu 1.4, to strain 0.5, two seeds.
# fiberdem sweep configs/sensitivity/deposition.yaml --out results/sensitivity/deposition --jobs 2 --threads 1 --resume
base: ../paper_fig1_ar25.yaml
name: sensitivity-deposition
replicas: 2
vary:
  fibers.aspect_ratio: [25, 4]
  triaxial.preparation: [deposition]
