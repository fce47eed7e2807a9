# Figure 4b: p = 1 kPa, AR 13, friction 0.05-1.4.
base: paper_fig4.yaml
name: paper-fig4b
replicas: 3
vary:
  contact.friction: [0.05, 0.2, 0.4, 0.8, 1.4]
