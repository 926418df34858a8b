% The thesis's 4DOF right-hand side (appendix C5, seed lines 3166-3383), re-typed for Octave.
% State u = [U V r p phi psi X Y] (C5: [U V r p phi y psi X Y]; its lateral displacement y = int V
% is dropped). Fixes to the printed code, each one written down:
%  F1 parameters come in a struct: C5's mail() indices are duplicated (Fxf, Fxr, lx assigned
%     twice) and leave Fxif, Fxof, Fxir, Fbof undefined (3181-3185); with no throttle or brakes
%     in these cases every Fx and Fb is 0;
%  F2 load transfer per wheel as the GUIDE says (6.1-6.4 with the roll-centre heights of the ch.
%     4.3 code): dFz = (ms_axle h_rc ay + mu_axle h_u ay + K_axle phi + C_axle p) / track, with
%     ay the lateral acceleration of the tyre forces. C5 prints (msf d + muf 0.145) (V + r U) and
%     the front damping in the rear lines; the GUIDE says it is not a witness there. The loop
%     (ay depends on the loads, the loads on ay) is solved to convergence (1e-14) at every call;
%  F3 `)^d` in the roll equation (3375) is a product: ms (V' + r U) d;
%  F4 `lz`/`Iz` are one yaw inertia (Iz);
%  F5 the table is looked up per wheel with interp2 (linear) and used as in our tyre module: a
%     cornering-stiffness table (Avon, N/deg against slip in deg) by its even part, Fy = C alpha;
%     a lateral-force table (Dunlop, load in kg, SAE sign) by its odd part, mirrored to ISO. C5
%     takes N/rad; the GUIDE reads A3 as N/deg. The cases stay inside the tables (checked);
%  F6 aligning moments are 0 (no aligning-moment data, as C4's F3);
%  F7 sine steer is a continuous sine (GUIDE; C5 alternates a period of sine and zero);
%  F8 g = 9.81 (C5 mixes 9.807 and g), and the front anti-roll bar is added to the front roll
%     stiffness (6.5): K = Ks track^2 / 2 + K_arb, C = Cs track^2 / 2 (C5's Kfif, Cfif).
function udot = equation4dof(t, u, p)
  U = u(1); V = u(2); r = u(3); pr = u(4); phi = u(5); psi = u(6);
  if p.sine
    delta = p.tita * sin(2*pi/p.period*t);   % F7
  else
    delta = p.tita;
  end
  alpha1 = -(((V + p.a*r) / U) - delta);    % front axle slip angle (rad), as C5
  alpha2 = -(((V - p.b*r) / U));            % rear
  g = 9.81;
  % F2: the loads for a given lateral acceleration
  loads = @(ay) [ ...
    p.wf/2 - (p.arm_f*ay + p.Kf*phi + p.Cf*pr)/p.tf, ...   % front left (inner in a left turn)
    p.wf/2 + (p.arm_f*ay + p.Kf*phi + p.Cf*pr)/p.tf, ...   % front right
    p.wr/2 - (p.arm_r*ay + p.Kr*phi + p.Cr*pr)/p.tr, ...   % rear left
    p.wr/2 + (p.arm_r*ay + p.Kr*phi + p.Cr*pr)/p.tr];      % rear right
  forces = @(ay) wheel_forces(p, [alpha1 alpha1 alpha2 alpha2], loads(ay));
  lat = @(ay) sum(forces(ay) .* [cos(delta) cos(delta) 1 1]) / p.m;
  % iterated to convergence (the map is a contraction: the loads move the forces little);
  % fzero gives the same root but is too slow in Octave at this many calls
  ay = r*U;
  for it = 1:100
    ay_new = lat(ay);
    if abs(ay_new - ay) <= 1e-14 * max(1, abs(ay))
      ay = ay_new;
      break;
    end
    ay = ay_new;
  end
  Fy = forces(ay);
  Fyf = Fy(1) + Fy(2);
  Fyr = Fy(3) + Fy(4);
  u2 = (-Fyf*sin(delta)) / p.m + r*V;
  v2 = ay - r*U;
  r2 = (p.a*Fyf*cos(delta) + (p.tf/2)*(Fy(1) - Fy(2))*sin(delta) - p.b*Fyr) / p.Iz;   % F4, F6
  p2 = (p.ms*ay*p.d + p.ms*g*p.d*phi - (p.Cf + p.Cr)*pr - (p.Kf + p.Kr)*phi) / p.Ix;   % F3
  X = U*cos(psi) - V*sin(psi);
  Y = U*sin(psi) + V*cos(psi);
  udot = [u2; v2; r2; p2; pr; r; X; Y];
end

function f = wheel_forces(p, alpha_rad, fz)
  % the four wheels at +alpha and -alpha in one interp2 call (it is slow per call in Octave)
  a = alpha_rad * 180/pi;
  T = p.tyre;
  if any(abs(a) > T.slip(end)) || any(fz < T.load(1)) || any(fz > T.load(end))
    error('equation4dof: a wheel is outside the table (slip %s deg, load %s N)', mat2str(a, 4), mat2str(fz, 5));
  end
  v = interp2(T.slip, T.load, T.values, [a, -a], [fz, fz]);
  hi = v(1:4);
  lo = v(5:8);
  if T.per_deg
    f = 0.5*(hi + lo) .* a;     % F5: even part of the cornering stiffness, N per deg
  else
    f = 0.5*(hi - lo);          % F5: odd part of the force
  end
end
