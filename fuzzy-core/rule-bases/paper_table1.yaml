# The fuzzy PI rule base of Wen et al., "Unactuated Force Control of 5-DOF Parallel Robot Based
# on Fuzzy PI" (Table 1), as a fuzzy-core YAML rule base. This file also documents the schema.
#
# Top level
#   name:         the engine's name
#   description:  free text (optional)
#   inputs:       list of input variables, in the order `evaluate` takes them
#   outputs:      list of output variables, in the order `evaluate` writes them
#   rules:        the rule base: operators, text rules and/or rule tables
#
# A variable
#   name:         letters, digits, `_` or `.`; not a rule keyword
#   range:        [lo, hi], the universe of discourse, lo < hi
#   terms:        list of `{ name: NAME, type: SHAPE, ...parameters }`, shapes and parameters:
#                   gaussian     mean, sigma (> 0)
#                   gaussian2    mean1, sigma1, mean2, sigma2   (MATLAB gauss2mf)
#                   triangle     a <= b <= c
#                   trapezoid    a <= b <= c <= d
#                   bell         width (> 0), slope (> 0), center (MATLAB gbellmf a b c)
#                   sigmoid      slope, center
#                   diff_sigmoid, prod_sigmoid   slope1, center1, slope2, center2
#                   s_shape, z_shape   start < end
#                   pi_shape     a < b <= c < d
#                   rectangle    start <= end
#                   constant     value (also a Takagi-Sugeno consequent)
#                   ramp         start != end (fuzzylite Ramp; falls when end < start)
#                   concave      inflection != end (fuzzylite Concave)
#                   cosine, spike   center, width (> 0) (fuzzylite Cosine, Spike)
#                   discrete     points: [[x, y], ...], x not decreasing (fuzzylite Discrete)
#                   scaled       height (>= 0), function: { type: SHAPE, ... } (a term's height)
#                 and, in Takagi-Sugeno outputs only:
#                   linear       coefficients: [c_1 .. c_n] or [c_1 .. c_n, c_0] over the inputs
#                   function     expression: a formula of the variables (`sin(x1) / x1`; `x` is
#                                the rule's activation), as fuzzylite's Function
#   out_of_range: (inputs only) `as_given` (default: memberships evaluated where the value lies,
#                 as fuzzylite, MATLAB and Octave do) or `clamp` (clamp to the range first)
#   aggregation:  (outputs only) s-norm combining the activated terms; default `maximum`
#                 (also probabilistic_sum, bounded_sum, drastic_sum, einstein_sum, hamacher_sum,
#                 nilpotent_maximum, and MATLAB's unbounded `sum`)
#   defuzzifier:  (outputs only) METHOD[-INTEGRATION[:N]]; default `centroid` (exact, no grid).
#                 METHOD: centroid, bisector, som, mom, lom
#                 INTEGRATION: exact | midpoint:N (fuzzylite, N cells; activations below 1e-6 do
#                 not fire) | trapezoid:N (Octave, N points) | samples:N (MATLAB, N points)
#                 or, for a Takagi-Sugeno output, weighted_average | weighted_sum (the activations
#                 of one term are combined by the aggregation: `sum` as fuzzylite and MATLAB do)
#   default:      (outputs only) value when no rule fires (may be .nan); without it that is an error
#   lock_previous: (outputs only) when no rule fires keep the last finite value (default false)
#   lock_range:   (outputs only) clamp the value to the range (default false)
#   enabled:      false disables the variable as fuzzylite does: propositions about it are 0, and
#                 a disabled output is NaN and receives nothing (default true)
#
# rules
#   conjunction:  t-norm of `and`: minimum (default), product, bounded_difference,
#                 drastic_product, einstein_product, hamacher_product, nilpotent_minimum
#   disjunction:  s-norm of `or` (default maximum)
#   implication:  t-norm that shapes a consequent by its rule's activation (default minimum)
#   activation:   which rules fire (fuzzylite's methods): general (default), proportional,
#                 `threshold >= 0.5`, `first N MIN`, `last N MIN`, `highest N`, `lowest N`
#   firing_threshold: a rule whose activation is below it does not fire (default 0; 1e-6 is
#                 fuzzylite's)
#   text:         list of rules: `if E is NB and (EC is Z or EC is not PS) then U is PB with 0.5`
#                 (hedges: very, somewhat, extremely, seldom, any, not; `X is any` is always
#                 true; a condition may name an output: its activation so far, as fuzzylite;
#                 a consequent may carry hedges: `then U is very PB` hedges the activation)
#   tables:       list of two-input tables; cell (r, c) is the output term of
#                 `if COLUMNS is column_terms[c] and ROWS is row_terms[r] then OUTPUT is cell`;
#                 row_terms/column_terms default to all terms of the variable in order; `-` = no rule
#
# The paper gives no membership widths: sigma = 1/sqrt(2 ln 2) makes neighbouring terms cross at
# 0.5 (robot-model.md section 7.2). Note the table's sign: it gives PB for E = NB, so a loop must
# use e = y - r (or negate U).
name: paper_table1
description: Fuzzy PI rule base of Wen et al., Table 1 (rows EC, columns E), Gaussian terms.
inputs:
  - name: E
    range: [-6, 6]
    terms:
      - { name: NB, type: gaussian, mean: -6, sigma: 0.8493218002880191 }
      - { name: NM, type: gaussian, mean: -4, sigma: 0.8493218002880191 }
      - { name: NS, type: gaussian, mean: -2, sigma: 0.8493218002880191 }
      - { name: Z,  type: gaussian, mean: 0,  sigma: 0.8493218002880191 }
      - { name: PS, type: gaussian, mean: 2,  sigma: 0.8493218002880191 }
      - { name: PM, type: gaussian, mean: 4,  sigma: 0.8493218002880191 }
      - { name: PB, type: gaussian, mean: 6,  sigma: 0.8493218002880191 }
  - name: EC
    range: [-6, 6]
    terms:
      - { name: NB, type: gaussian, mean: -6, sigma: 0.8493218002880191 }
      - { name: NM, type: gaussian, mean: -4, sigma: 0.8493218002880191 }
      - { name: NS, type: gaussian, mean: -2, sigma: 0.8493218002880191 }
      - { name: Z,  type: gaussian, mean: 0,  sigma: 0.8493218002880191 }
      - { name: PS, type: gaussian, mean: 2,  sigma: 0.8493218002880191 }
      - { name: PM, type: gaussian, mean: 4,  sigma: 0.8493218002880191 }
      - { name: PB, type: gaussian, mean: 6,  sigma: 0.8493218002880191 }
outputs:
  - name: U
    range: [-6, 6]
    aggregation: maximum
    defuzzifier: centroid
    terms:
      - { name: NB, type: gaussian, mean: -6, sigma: 0.8493218002880191 }
      - { name: NM, type: gaussian, mean: -4, sigma: 0.8493218002880191 }
      - { name: NS, type: gaussian, mean: -2, sigma: 0.8493218002880191 }
      - { name: Z,  type: gaussian, mean: 0,  sigma: 0.8493218002880191 }
      - { name: PS, type: gaussian, mean: 2,  sigma: 0.8493218002880191 }
      - { name: PM, type: gaussian, mean: 4,  sigma: 0.8493218002880191 }
      - { name: PB, type: gaussian, mean: 6,  sigma: 0.8493218002880191 }
rules:
  conjunction: minimum
  disjunction: maximum
  implication: minimum
  tables:
    - rows: EC
      columns: E
      output: U
      cells:
        #  E:  NB  NM  NS  Z   PS  PM  PB
        - [PB, PB, PB, PB, PM, PS, Z ]   # EC = NB
        - [PB, PB, PM, PM, PS, Z,  Z ]   # EC = NM
        - [PB, PM, PM, PS, Z,  Z,  NS]   # EC = NS
        - [PM, PS, PS, Z,  NS, NS, NM]   # EC = Z
        - [PS, Z,  Z,  NS, NM, NM, NB]   # EC = PS
        - [Z,  Z,  Z,  NM, NM, NB, NB]   # EC = PM
        - [Z,  NS, NS, NB, NB, NB, NB]   # EC = PB
