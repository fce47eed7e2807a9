# Figure 3a at paper scale, p = 1 kPa: the part of the partial grid AR {2, 4, 7, 13, 25} x
# mu {0.05, 0.4, 1.4} that no other study runs, one replica. The rest is shared: mu 1.4 is
# Figure 4a (paper_fig4a_sweep.yaml), AR 13 is Figure 4b (paper_fig4b_sweep.yaml) and AR 25
# is Figure 2 (paper_fig2_sweep.yaml); tools/plot_fig3.py pools them (docs/reproduction.md,
# "Figure 3").
# fiberdem sweep configs/paper_fig3a_sweep.yaml --out results/fig3a --jobs 2 --threads 1 --resume
base: paper_fig4.yaml
name: paper-fig3a
replicas: 1
vary:
  fibers.aspect_ratio: [2, 4, 7]
  contact.friction: [0.05, 0.4]
