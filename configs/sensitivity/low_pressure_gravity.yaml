# Claim C5 (docs/reproduction.md, "Figure 2"): gravity along the compression axis at 1 kPa.
# The paper does not mention gravity; the weight of the prepared AR-25 sample (rho g H phi
# ~ 0.25 kPa) is a quarter of the confining pressure, so at 1 kPa it can matter.
# Figure 2's AR-25, mu-1.4 case, seed 1.
# fiberdem sweep configs/sensitivity/low_pressure_gravity.yaml --out results/sensitivity/low_pressure_gravity --jobs 2 --threads 1 --resume
base: ../paper_fig2.yaml
name: sensitivity-low_pressure_gravity
replicas: 1
vary:
  gravity: [[0, 0, -9.81]]
