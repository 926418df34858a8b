% Writes tests/golden/c5/*.csv: the C5 4DOF model (tests/octave/equation4dof.m, fixes listed
% there) on the vehicle and tyre presets, integrated by Octave's ode45 at tight tolerances and
% sampled every 0.01 s (the car's parameters from car_params.m). Run from the project root:
%   octave --no-gui --quiet tests/octave/make_c5_goldens.m
addpath('tests/octave');
cases = {
  % name, vehicle preset, speed km/h, steer deg, sine?, period s, duration s
  'fs_avon_sine_40kmh',          'fs-table-5-1',   40, 1.5, 1, 2, 5;
  'fs_avon_constant_40kmh',      'fs-table-5-1',   40, 1.5, 0, 0, 4;
  'carsimed_dunlop_constant_40kmh', 'carsimed-1700', 40, 3, 0, 0, 4;
};
g = 9.81;
opts = odeset('RelTol', 1e-9, 'AbsTol', 1e-11);
for k = 1:rows(cases)
  c = cases(k, :);
  v = jsondecode(fileread(['presets/vehicles/' c{2} '.json']));
  tt = jsondecode(fileread(['presets/tyres/' v.tyre.table '.json']));
  T.slip = tt.slip_deg(:)';
  scale = 1; if strcmp(tt.load_unit, 'kg') scale = g; end
  T.load = tt.load(:)' * scale;
  T.per_deg = strcmp(tt.quantity, 'cornering_stiffness_n_per_deg');
  fs = 1; if isfield(tt, 'force_sign') && ~T.per_deg fs = tt.force_sign; end
  T.values = tt.values * fs;               % rows: loads, columns: slip angles
  p = car_params(v, g);
  p.tyre = T;
  p.tita = c{4} * pi/180; p.sine = c{5}; p.period = c{6};
  U0 = c{3} / 3.6;
  [t, y] = ode45(@(t, u) equation4dof(t, u, p), 0:0.01:c{7}, [U0; 0; 0; 0; 0; 0; 0; 0], opts);
  fid = fopen(['tests/golden/c5/' c{1} '.csv'], 'w');
  fprintf(fid, 't_s,speed_mps,lat_vel_mps,yaw_rate_radps,roll_rate_radps,roll_rad,yaw_rad,x_m,y_m\n');
  for i = 1:numel(t)
    fprintf(fid, '%.17g,%.17g,%.17g,%.17g,%.17g,%.17g,%.17g,%.17g,%.17g\n', t(i), y(i, :));
  end
  fclose(fid);
  printf('%s: %d samples, max roll %.3f deg\n', c{1}, numel(t), max(abs(y(:, 5))) * 180/pi);
end
