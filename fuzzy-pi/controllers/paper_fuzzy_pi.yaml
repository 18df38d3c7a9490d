# A fuzzy PI controller (fuzzy-pi's FuzzyPiConfig) over the paper's rule base, with the paper's
# Table 3 scaling factors taken literally.
engine: builtin:paper_table1              # or a rule base file relative to this one (or `engine_spec:` inline)
k_e: 0.1                                  # E  = sat(k_e e)
k_ec: 0.17                                # EC = sat(k_ec ec)
form:
  incremental: { k_du: 0.75 }             # u(k) = u(k-1) + k_du F(E, EC)
  # positional: { k_fp: 0.65, k_fi: 5.7 } # u = K_FP F + K_FI integral(F dt)
ts: 0.001                                 # sample time, s
error_sign: measurement_minus_setpoint    # e = y - r: Table 1 gives PB for NB
rate: difference                          # ec = e(k) - e(k-1); `per_second` divides by ts
ec_filter: null                           # time constant of a first-order filter on ec, s
limits: { min: -.inf, max: .inf }
initial_output: 0.0                       # u(-1), for a bumpless start
