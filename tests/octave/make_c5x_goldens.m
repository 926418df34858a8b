% Writes tests/golden/c5x/*.csv (4DOF, tests/octave/equation4dof_full.m) and
% tests/golden/c4x/*.csv (2DOF, tests/octave/equation2_table.m): the physics paths the C4 and
% C5 goldens leave out (table tyres on the 2DOF car, brake and drive forces, aligning moments,
% roll steer, camber with roll), integrated by Octave's ode45 at tight tolerances, sampled
% every 0.01 s; a wheel pulse's ends split the integration. Run from the project root:
%   octave --no-gui --quiet tests/octave/make_c5x_goldens.m
% The cases and their settings are listed in tests/thesis_c5x.rs too, which runs them.
1; % a script file (functions below are local to it)
function p = car(preset, moment_on)
  g = 9.81;
  v = jsondecode(fileread(['presets/vehicles/' preset '.json']));
  tt = jsondecode(fileread(['presets/tyres/' v.tyre.table '.json']));
  T.slip = tt.slip_deg(:)';
  scale = 1; if strcmp(tt.load_unit, 'kg') scale = g; end
  T.load = tt.load(:)' * scale;
  T.per_deg = strcmp(tt.quantity, 'cornering_stiffness_n_per_deg');
  fs = 1; if isfield(tt, 'force_sign') fs = tt.force_sign; end
  if T.per_deg fs = 1; end
  T.values = tt.values * fs;
  T.moment = [];
  if moment_on T.moment = tt.aligning_moment_nm * fs; end
  p = car_params(v, g);
  p.tyre = T;
  p.moment_on = moment_on;
  p.wheel_radius = v.wheel_radius_m;
end
function write_csv(path, header, t, y)
  fid = fopen(path, 'w');
  fprintf(fid, '%s\n', header);
  fmt = [repmat('%.17g,', 1, columns(y)) '%.17g\n'];
  for i = 1:numel(t)
    fprintf(fid, fmt, t(i), y(i, :));
  end
  fclose(fid);
end
addpath('tests/octave');
opts = odeset('RelTol', 1e-10, 'AbsTol', 1e-12);
brake_gain = 20;   % N m per MPa at every wheel (vehicle.brake_gain_nm_per_mpa's default), 3.4
% 4DOF: name, preset, km/h, steer deg, sine?, period, duration, aligning moments?,
% roll steer [front rear], camber with roll [front rear], camber coefficients [front rear] N/rad,
% pulses {wheel 1-4, start s, duration s, drive N or brake MPa, is brake}
cases4 = {
  'carsimed_dunlop_moments_pulses_40kmh', 'carsimed-1700', 40, 3, 0, 0, 4, 1, [0 0], [0 0], [0 0], ...
     {3, 0.5, 1.0, 600, 0; 2, 2.0, 1.0, 10, 1};
  'fs_avon_roll_steer_camber_sine_40kmh', 'fs-table-5-1', 40, 1.5, 1, 2, 5, 0, [-0.1 0.05], [-1 -1], [3000 2000], {};
};
for k = 1:rows(cases4)
  c = cases4(k, :);
  p = car(c{2}, c{8});
  p.tita = c{4} * pi/180; p.sine = c{5}; p.period = c{6};
  p.rs = c{9};
  p.camber_fy = [c{11}(1)/2*c{10}(1) c{11}(1)/2*c{10}(1) c{11}(2)/2*c{10}(2) c{11}(2)/2*c{10}(2)];
  pulses = c{12};
  cuts = [0 c{7}];
  for j = 1:rows(pulses)
    cuts = [cuts pulses{j, 2} pulses{j, 2} + pulses{j, 3}];
  end
  cuts = unique(cuts);
  y0 = [c{3}/3.6; 0; 0; 0; 0; 0; 0; 0];
  T = []; Y = [];
  for s = 1:numel(cuts) - 1
    mid = 0.5*(cuts(s) + cuts(s + 1));
    fx = zeros(1, 4);
    for j = 1:rows(pulses)
      if mid >= pulses{j, 2} && mid < pulses{j, 2} + pulses{j, 3}
        if pulses{j, 5}
          fx(pulses{j, 1}) -= brake_gain * pulses{j, 4} / p.wheel_radius;   % 3.4, 3.5
        else
          fx(pulses{j, 1}) += pulses{j, 4};
        end
      end
    end
    p.fx = @(t) fx;
    tspan = round(cuts(s)*100):round(cuts(s + 1)*100);
    [t, y] = ode45(@(t, u) equation4dof_full(t, u, p), tspan / 100, y0, opts);
    if s > 1 t = t(2:end); y = y(2:end, :); end
    T = [T; t]; Y = [Y; y];
    y0 = y(end, :)';
  end
  write_csv(['tests/golden/c5x/' c{1} '.csv'], ...
    't_s,speed_mps,lat_vel_mps,yaw_rate_radps,roll_rate_radps,roll_rad,yaw_rad,x_m,y_m', T, Y);
  printf('%s: %d samples, max roll %.3f deg\n', c{1}, numel(T), max(abs(Y(:, 5))) * 180/pi);
end
% 2DOF: name, preset, km/h, steer deg, sine?, period, duration, aligning moments?
cases2 = {
  'fs_avon_table_sine_40kmh', 'fs-table-5-1', 40, 1.5, 1, 2, 5, 0;
  'carsimed_dunlop_moments_constant_40kmh', 'carsimed-1700', 40, 3, 0, 0, 4, 1;
};
for k = 1:rows(cases2)
  c = cases2(k, :);
  p = car(c{2}, c{8});
  p.U = c{3}/3.6; p.tita = c{4} * pi/180; p.sine = c{5}; p.period = c{6};
  [t, y] = ode45(@(t, u) equation2_table(t, u, p), 0:0.01:c{7}, zeros(6, 1), opts);
  write_csv(['tests/golden/c4x/' c{1} '.csv'], 't_s,lat_vel_mps,yaw_rate_radps,yaw_rad,x_m,y_m', ...
    t, y(:, [1 2 4 5 6]));
  printf('%s: %d samples\n', c{1}, numel(t));
end
