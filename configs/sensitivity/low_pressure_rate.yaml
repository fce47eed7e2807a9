# Claim C5 (docs/reproduction.md, "Figure 2"): Figure 1's strain rate 1 /s at 1 kPa, the same
# platen speed at both pressures (inertial number 2.7e-3 instead of 8e-4), in case the
# paper kept the speed and not the inertial number. Figure 2's AR-25, mu-1.4 case, seed 1.
# fiberdem sweep configs/sensitivity/low_pressure_rate.yaml --out results/sensitivity/low_pressure_rate --jobs 2 --threads 1 --resume
base: ../paper_fig2.yaml
name: sensitivity-low_pressure_rate
replicas: 1
vary:
  triaxial.compression_strain_rate: [1.0]
