# Figure 4a: p = 1 kPa, mu = 1.4, the aspect ratios of Figure 1 at the same total mass.
# AR 25 is Figure 2's mu-1.4 case (paper_fig2_sweep.yaml), the same runs: plot them together,
#   tools/plot_fig4.py results/fig2 results/fig4a results/fig4b
# (initial_solid_fraction 0.08 of the base is below the jamming fraction of every AR.)
base: paper_fig4.yaml
name: paper-fig4a
replicas: 3
vary:
  fibers.aspect_ratio: [2, 4, 7, 10, 13]
