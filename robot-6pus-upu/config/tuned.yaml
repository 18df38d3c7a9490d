# Force laws tuned at their own optimum by `robot-6pus-upu tune --train-seeds 3 --iterations 40 --out robot-6pus-upu/config/tuned.yaml`; judge with
# `robot-6pus-upu compare --tuned THIS_FILE` (seeds 1..N, never the training seeds).
force_pi: { kp: 4.287471527978215, ki: 113.87660776516964 }
fuzzy: { k_e: 0.033093138571905885, k_ec: 0.005276050081919943, gain_factor: 39.91150822728849, reference_ki: 5.7 }
fuzzy_positional: { k_e: 0.177824960834849, k_ec: 0.0006172756610567665, k_fp: 20.76362216357234, k_fi: 2260.7202824648402 }
tuning:
  method: nelder-mead (argmin, through fuzzy-tune) on log-magnitudes, each gain within a factor 20 of its start
  train_seeds: [1001, 1002, 1003]
  iterations: 40
  pi_cost: [10.903475083652717, 5.158720472084422]
  fuzzy_cost: [12.006263099536088, 6.156987327560569]
  evaluations: [77, 75]
  positional: [[8.241180230366007, 5.369089938286673], 76]
  command: 'robot-6pus-upu tune --train-seeds 3 --iterations 40 --out robot-6pus-upu/config/tuned.yaml'
