% Writes tests/golden/c4/*.csv: the C4 2DOF model integrated by Octave's ode45 (tight
% tolerances), sampled every 0.01 s. Run from the project root:
%   octave --no-gui --quiet tests/octave/make_c4_goldens.m
addpath('tests/octave');
cases = {
  % name, m, Iz, a, b, Cf, Cr, U (m/s), steer (deg), sine?, period, duration
  'b1_linear_constant_60kmh', 1200, 1728, 1.1, 1.2, 74000, 69000, 60/3.6, 2, 0, 0, 5;
  'b1_linear_sine_40kmh',     1200, 1728, 1.1, 1.2, 74000, 69000, 40/3.6, 3, 1, 3, 6;
  'fs_linear_sine_45kmh',      300,  200, 0.821, 0.821, 40000, 42000, 45/3.6, 2, 1, 2, 6;
  'oversteer_constant_50kmh', 1500, 2500, 1.4, 1.1, 70000, 50000, 50/3.6, 1.5, 0, 0, 4;
};
opts = odeset('RelTol', 1e-11, 'AbsTol', 1e-13);
for k = 1:rows(cases)
  c = cases(k, :);
  p = struct('m', c{2}, 'Iz', c{3}, 'a', c{4}, 'b', c{5}, 'Cf', c{6}, 'Cr', c{7}, 'U', c{8}, ...
             'tita', c{9}*pi/180, 'sine', c{10}, 'period', c{11});
  tspan = 0:0.01:c{12};
  [t, y] = ode45(@(t, u) equation2(t, u, p), tspan, zeros(6, 1), opts);
  fid = fopen(['tests/golden/c4/' c{1} '.csv'], 'w');
  fprintf(fid, 't_s,lat_vel_mps,yaw_rate_radps,yaw_rad,x_m,y_m\n');
  for i = 1:numel(t)
    fprintf(fid, '%.17g,%.17g,%.17g,%.17g,%.17g,%.17g\n', t(i), y(i,1), y(i,2), y(i,4), y(i,5), y(i,6));
  end
  fclose(fid);
  printf('%s: %d samples\n', c{1}, numel(t));
end
