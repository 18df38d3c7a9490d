# y' = (-y + u) / tau with tau = 0.05 s: the plant of fuzzy-pi/testdata.
a: [[-20.0]]
b: [20.0]
c: [1.0]
