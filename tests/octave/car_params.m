% The body, roll and suspension parameters of the C4/C5 Octave models from a vehicle preset's
% JSON `v` (g in m/s^2): masses, inertias, geometry, static axle loads, roll-moment arms and the
% roll stiffness and damping of 6.5 with the springs and dampers at the wheels. The tyre is set
% by the caller. Shared by make_c5_goldens.m and make_c5x_goldens.m.
function p = car_params(v, g)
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
end
function x = ifelse_field(s, f, d)
  if isfield(s, f) x = s.(f); else x = d; end
end
