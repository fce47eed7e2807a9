# Claim C5 (docs/reproduction.md, "Figure 2"): does the 1 kPa packing harden later in strain?
# Figure 2's AR-25, mu-1.4 case taken to strain 0.7 instead of 0.5 (bond forces to 0.5 as there); seed 1 is Figure 2's seed 1.
# fiberdem sweep configs/sensitivity/low_pressure_strain.yaml --out results/sensitivity/low_pressure_strain --jobs 2 --threads 1 --resume
base: ../paper_fig2.yaml
name: sensitivity-low_pressure_strain
replicas: 1
vary:
  triaxial.final_strain: [0.7]
