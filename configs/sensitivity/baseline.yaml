# The baseline of the sensitivity study (docs/reproduction.md, "Sensitivity"): today's
# defaults, the paper's AR-25 case and the AR-4 control, 10 kPa, mu 1.4, to strain 0.5, two
# seeds. Figure 1's AR 25 and AR 4, seeds 1 and 2, are these cases; run this file when the
# variants are run with another build than Figure 1 was, so that every row of the table
# compares runs of one build.
# fiberdem sweep configs/sensitivity/baseline.yaml --out results/sensitivity/baseline --jobs 2 --threads 1 --resume
base: ../paper_fig1_ar25.yaml
name: sensitivity-baseline
replicas: 2
vary:
  fibers.aspect_ratio: [25, 4]
