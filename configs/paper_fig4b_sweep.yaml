# Figure 4b: p = 1 kPa, AR 13, friction 0.05-1.4.
# mu 1.4 is Figure 4a's AR-13 case (paper_fig4a_sweep.yaml), the same runs.
base: paper_fig4.yaml
name: paper-fig4b
replicas: 3
vary:
  contact.friction: [0.05, 0.2, 0.4, 0.8]
