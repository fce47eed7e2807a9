# A reduced phase-diagram sweep that a 2-core machine finishes in about an hour:
# both pressures of Fig 3 x AR {2, 4, 10, 25} x mu {0.05, 1.4} x 2 replicas = 32 cases of
# ~600-900 elements (sweep_reduced_base.yaml). It probes the paper's statements: AR 2-4
# yield and AR >= 10 harden at 10 kPa with mu = 1.4; mu = 0.05 at AR 25, 1 kPa is
# transitional; boundaries move to smaller AR at higher pressure; beta_b falls with AR and
# mu; the solid fraction falls when yielding and rises when hardening.
#   fiberdem sweep configs/sweep_reduced.yaml --jobs 2 --threads 1
#   tools/plot_fig3.py results/reduced ; tools/plot_fig1.py results/reduced ; ...
# Cost: `fiberdem check` estimates 1-32 s of compression per case before contacts; measured
# with preparation and contacts, two 1-kPa cases run side by side on a busy 2-core machine
# took 87 s (AR 25) and 113 s (AR 2): 32 cases / 2 jobs x ~100 s ~ 30 min.
base: sweep_reduced_base.yaml
name: reduced
replicas: 2
vary:
  triaxial.confining_pressure: [1.0e3, 1.0e4]
  fibers.aspect_ratio: [2, 4, 10, 25]
  contact.friction: [0.05, 1.4]
