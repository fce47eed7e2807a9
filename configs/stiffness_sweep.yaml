# Beyond the paper: fiber stiffness E/p, which its closing sentence names as future work
# ("will likely affect the regimes"). 10 kPa, mu 1.4, AR 13 and 25 at the same total mass;
# E/p = 200 and 2000 around the paper's 635 (Figure 1's runs are the middle point).
# Without gravity, at a fixed inertial number, E/p is what tells 1 kPa (E/p 6350) from 10 kPa.
# fiberdem sweep configs/stiffness_sweep.yaml --out results/stiffness --jobs 2 --threads 1 --resume
base: paper_fig1_ar25.yaml
name: stiffness
replicas: 1
vary:
  fibers.aspect_ratio: [25, 13]
  material.youngs_modulus: [2.0e6, 2.0e7]
