# The paper's Figure 3b: phase diagram at 10 kPa over AR x mu, 3 replicas (seeds 1, 2, 3):
# 8 x 5 x 3 = 120 cases of a bed of 0.1857 kg (550 fibers at AR 25, ~8100 at AR 2). A
# cluster job: `fiberdem check` estimates ~12 min of compression alone per AR-25 case on
# one core before contacts; split it with --shard I/N (array jobs) and --resume.
#   fiberdem sweep configs/sweep_fig3b.yaml --shard $I/$N --jobs 1
#   tools/plot_fig3.py results/phase-p10k results/phase-p1k
base: sweep_fig3_base.yaml
name: phase-p10k
replicas: 3
vary:
  fibers.aspect_ratio: [2, 4, 7, 10, 13, 16, 20, 25]
  contact.friction: [0.05, 0.2, 0.4, 0.8, 1.4]
