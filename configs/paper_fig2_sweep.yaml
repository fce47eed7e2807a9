# Figure 2: AR 25, p = 1 kPa, friction 0.05-1.4, three replicas (seeds 1, 2, 3) as in the paper.
base: paper_fig2.yaml
name: paper-fig2
replicas: 3
vary:
  contact.friction: [0.05, 0.2, 0.4, 0.8, 1.4]
