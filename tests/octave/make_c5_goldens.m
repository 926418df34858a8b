% Writes tests/golden/c5/*.csv: the C5 4DOF model (tests/octave/equation4dof.m, fixes listed
% there) on the vehicle and tyre presets, integrated by Octave's ode45 at tight tolerances and
% sampled every 0.01 s. Run from the project root:
%   octave --no-gui --quiet tests/octave/make_c5_goldens.m
1; % a script file (functions below are local to it)
function x = ifelse_field(s, f, d)
  if isfield(s, f) x = s.(f); else x = d; end
end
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
  muf = ifelse_field(v, 'unsprung_mass_front_kg', 0); mur = ifelse_field(v, 'unsprung_mass_rear_kg', 0);
  hu = ifelse_field(v, 'unsprung_cg_height_m', 0);
  L = v.a_m + v.b_m;
  s = v.suspension;
  p.m = v.mass_kg; p.Iz = v.izz_kgm2; p.Ix = v.ixx_kgm2; p.a = v.a_m; p.b = v.b_m;
  p.tf = v.track_front_m; p.tr = v.track_rear_m;
  p.ms = v.mass_kg - muf - mur;
  msf = p.ms * v.b_m / L; msr = p.ms * v.a_m / L;
  p.wf = v.mass_kg * g * v.b_m / L; p.wr = v.mass_kg * g * v.a_m / L;
  p.arm_f = msf * v.roll_centre_front_m + muf * hu;
  p.arm_r = msr * v.roll_centre_rear_m + mur * hu;
  p.d = v.cg_height_m - (v.roll_centre_front_m * v.b_m + v.roll_centre_rear_m * v.a_m) / L;
  p.Kf = s.spring_rate_front_n_per_m * p.tf^2/2 + ifelse_field(s, 'anti_roll_bar_front_nm_per_rad', 0);
  p.Kr = s.spring_rate_rear_n_per_m * p.tr^2/2 + ifelse_field(s, 'anti_roll_bar_rear_nm_per_rad', 0);
  p.Cf = s.damper_rate_front_ns_per_m * p.tf^2/2;
  p.Cr = s.damper_rate_rear_ns_per_m * p.tr^2/2;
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
