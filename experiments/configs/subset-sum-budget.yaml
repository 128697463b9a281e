# SUBSET-SUM reachability (Thm 2.2.1) with a budget of Z3 resource units: the number of items
# at which the smt engine starts to answer "unknown" (the runs' `unknown` column), never
# "unreachable" for lack of time. The same budget gives the same answers on every run.
# Run: footlab sweep experiments/configs/subset-sum-budget.yaml --out runs/subset-sum-budget
experiment: subset-sum.reach
description: SUBSET-SUM with 256-bit numbers under a budget of 5 million rlimit units
seeds: 3
grid:
  items: [4, 8, 12, 16, 20, 24]
params:
  bits: 256
  target: random
  budget: 5000000
