# Table 4.1 (§4.3.5) under readings of the printed lambda_max = pi/3 (= lambda_min, a typo):
# lambda_max on a grid (radians: pi/3, pi/2, 2pi/3, 3pi/4, 5pi/6, 0.9pi, 0.93pi, 0.95pi, 0.97pi,
# 0.99pi), bo, every row of the table.
# Run: footlab sweep experiments/configs/bounds-table-readings.yaml --out runs/bounds-table
experiment: bounds.covering
description: Table 4.1 margins for readings of lmmdb_aaax, covering conventions and variants
seeds: 1
grid:
  lambda_max: [1.0471975511965976, 1.5707963267948966, 2.0943951023931957, 2.356194490192345, 2.6179938779914944, 2.827433388230814, 2.9216811678385075, 2.9845130209103035, 3.0473448739820994, 3.110176727053895]
  convention: [hall� 4.1 (§4.3.5) under oof, printed]
  points: [1000, 10000, 100000, 1000000, 10000000, 100000000]
