# The fuzzy PI rule base of Wen et al., "Unactuated Force Control of 5-DOF Parallel Robot Based
# on Fuzzy PI" (Table 1), as a fuzzy-core YAML rule base.
#
# The schema, key by key, with every shape and its parameters, is fuzzy-core's reference page:
# the documentation of `fuzzy_core::io::yaml` (the file fuzzy-core/src/io/yaml.md). In short: a
# name, inputs and outputs (each a name, a range and terms `{ name, type, ...parameters }`,
# outputs also a defuzzifier), and rules: operators, text rules (`if E is NB and EC is Z then
# U is PB`) and/or rule tables like the one below (cell (r, c): `if COLUMNS is column_terms[c]
# and ROWS is row_terms[r] then OUTPUT is cell`).
#
# The paper gives no membership widths: sigma = 1/sqrt(2 ln 2) makes neighbouring terms cross at
# 0.5 (robot-6pus-upu/MODEL.md section 7.2). Note the table's sign: it gives PB for E = NB, so a loop must
# use e = y - r (or negate U).
# The symmetric variant: U(-E, -EC) = -U(E, EC) needs (EC = PM, E = NS) = NS and
# (EC = PB, E = NS) = NM, the mirrors of (NM, PS) = PS and (NB, PS) = PM; Table 1 prints Z and NS
# there (probably typos: robot-6pus-upu/MODEL.md section 9, item 7).
name: paper_table1_symmetric
description: Fuzzy PI rule base of Wen et al., Table 1 (rows EC, columns E), Gaussian terms, made odd-symmetric at its two asymmetric cells.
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
        - [Z,  Z,  NS, NM, NM, NB, NB]   # EC = PM (printed: Z at E = NS)
        - [Z,  NS, NM, NB, NB, NB, NB]   # EC = PB (printed: NS at E = NS)
