# Claim C5 (docs/reproduction.md, "Figure 2"): the low frictions of Figure 2 taken to strain
# 0.7, beside low_pressure_strain.yaml's mu 1.4: is mu 0.05 transitional (c ~ 1) and mu 0.2
# hardening over the longer range? Figure 2's AR-25 case at 1 kPa, seed 1.
# fiberdem sweep configs/sensitivity/low_pressure_strain_friction.yaml --out results/sensitivity/low_pressure_strain_friction --jobs 2 --threads 1 --resume
base: ../paper_fig2.yaml
name: sensitivity-low_pressure_strain_friction
replicas: 1
vary:
  contact.friction: [0.05, 0.2]
  triaxial.final_strain: [0.7]
