# Figure 4a: p = 1 kPa, mu = 1.4, the aspect ratios of Figure 1 at the same total mass.
# (initial_solid_fraction 0.08 of the base is below the jamming fraction of every AR.)
base: paper_fig4.yaml
name: paper-fig4a
replicas: 3
vary:
  fibers.aspect_ratio: [2, 4, 7, 10, 13, 25]
