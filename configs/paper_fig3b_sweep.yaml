# Figure 3b at paper scale, p = 10 kPa: the part of the partial grid AR {2, 4, 7, 13, 25} x
# mu {0.05, 0.4, 1.4} that no other study runs, one replica. mu 1.4 is Figure 1
# (paper_fig1_sweep.yaml); tools/plot_fig3.py pools them (docs/reproduction.md, "Figure 3").
# fiberdem sweep configs/paper_fig3b_sweep.yaml --out results/fig3b --jobs 2 --threads 1 --resume
base: paper_fig1_ar25.yaml
name: paper-fig3b
replicas: 1
vary:
  fibers.aspect_ratio: [2, 4, 7, 13, 25]
  contact.friction: [0.05, 0.4]
