% Octave's evalfis on 300 random inputs per example engine of the fuzzy-logic-toolkit 0.4.6
% (the package's own .fis files, copied here): NAME.inputs.csv (the rows, uniform in each
% input's range, seed 20261217) and NAME.octave.csv (evalfis's outputs, %.17g).
% Run from this folder: octave --no-gui -q generate.m
pkg load fuzzy-logic-toolkit
names = {'cubic_approximator', 'heart_disease_risk', 'investment_portfolio', ...
         'linear_tip_calculator', 'mamdani_tip_calculator', 'sugeno_tip_calculator'};
rand('seed', 20261217);
for k = 1:numel(names)
  fis = readfis([names{k} '.fis']);
  n = numel(fis.input);
  x = zeros(300, n);
  for i = 1:n
    r = fis.input(i).range;
    x(:, i) = r(1) + (r(2) - r(1)) * rand(300, 1);
  end
  y = evalfis(x, fis);
  dlmwrite([names{k} '.inputs.csv'], x, 'delimiter', ',', 'precision', '%.17g');
  dlmwrite([names{k} '.octave.csv'], y, 'delimiter', ',', 'precision', '%.17g');
end
