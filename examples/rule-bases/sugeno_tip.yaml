# A Takagi-Sugeno rule base: Octave's linear tip calculator (fuzzylite's example
# takagi-sugeno/octave/linear_tip_calculator), written in fuzzy-core's YAML schema (documented in
# paper_table1.yaml). Try: cargo run -p fuzzy-cli -- surface examples/rule-bases/sugeno_tip.yaml --out out/tip.svg
name: linear_tip_calculator
description: Tip (percent) from food quality and service, Takagi-Sugeno with linear consequents.
inputs:
  - name: FoodQuality
    range: [1, 10]
    terms:
      - { name: Bad, type: trapezoid, a: 0, b: 1, c: 3, d: 7 }
      - { name: Good, type: trapezoid, a: 3, b: 7, c: 10, d: 11 }
  - name: Service
    range: [1, 10]
    terms:
      - { name: Bad, type: trapezoid, a: 0, b: 1, c: 3, d: 7 }
      - { name: Good, type: trapezoid, a: 3, b: 7, c: 10, d: 11 }
outputs:
  - name: Tip
    range: [10, 20]
    defuzzifier: weighted_average
    aggregation: sum
    default: .nan
    terms:
      # coefficients: one per input (FoodQuality, Service), then the constant
      - { name: TenPercent, type: linear, coefficients: [0, 0, 10] }
      - { name: FifteenPercent, type: linear, coefficients: [0, 0, 15] }
      - { name: TwentyPercent, type: linear, coefficients: [0, 0, 20] }
rules:
  text:
    - if FoodQuality is Bad and Service is Bad then Tip is TenPercent
    - if FoodQuality is Bad and Service is Good then Tip is FifteenPercent
    - if FoodQuality is Good and Service is Bad then Tip is FifteenPercent
    - if FoodQuality is Good and Service is Good then Tip is TwentyPercent
