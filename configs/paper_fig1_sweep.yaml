# Figure 1d/1e in one go: p = 10 kPa, mu = 1.4, every aspect ratio at the same total mass,
# three replicas. (The per-AR files paper_fig1_arNN.yaml are the same cases one by one;
# they also set each AR's initial fraction, here 0.08 for all: below every jamming fraction.)
base: paper_fig1_ar25.yaml
name: paper-fig1
replicas: 3
vary:
  fibers.aspect_ratio: [2, 4, 7, 10, 13, 25]
