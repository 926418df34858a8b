% The thesis's 4DOF equations with brake and drive forces (3.25, 3.26, 3.28), HANDSIM's roll
% steer and camber with roll (its Data Entry inputs) and the tyres' aligning moments (C5's
% algnmof), re-typed for Octave beside equation4dof.m (C5 as printed, fixes F1-F8 there, which
% hold here too). State u = [U V r p phi psi X Y]. What this adds, each written down:
%  G1 each wheel's longitudinal force Fx - Fb (p.fx(t), N, FL FR RL RR) as 3.25, 3.26 and 3.28
%     print them; 3.28 is the sum over the wheels of x_i Fy_body,i - y_i Fx_body,i with the wheels
%     at (a, +-tf/2) and (-b, +-tr/2) (y left), written out for a rear steer of 0: the sum is
%     used, so that G2's rear roll steer turns the rear forces too;
%  G2 roll steer: the front wheels steer delta + rs(1) phi, the rear wheels rs(2) phi; each
%     axle's slip angle gains its wheels' steer and its forces turn by it;
%  G3 camber with roll: each wheel's lateral force gains half its axle's camber coefficient
%     times its camber cwr(axle) phi (p.camber_fy, N per rad of roll per wheel);
%  G4 aligning moments: table_lookup's moment at each wheel's slip and load, added to the yaw
%     moment (C5 passes algnmof; F6 there sets it 0);
%  G5 the loads as F2 of equation4dof.m, the lateral acceleration with the Fx sin(delta) terms
%     of 3.26; the loop solved to 1e-14.
function udot = equation4dof_full(t, u, p)
  U = u(1); V = u(2); r = u(3); pr = u(4); phi = u(5); psi = u(6);
  if p.sine
    delta = p.tita * sin(2*pi/p.period*t);
  else
    delta = p.tita;
  end
  df = delta + p.rs(1)*phi;                 % G2
  dr = p.rs(2)*phi;
  alpha_f = -(((V + p.a*r) / U) - df);
  alpha_r = -(((V - p.b*r) / U) - dr);
  fx = p.fx(t);                             % G1
  g = 9.81;
  loads = @(ay) [ ...
    p.wf/2 - (p.arm_f*ay + p.Kf*phi + p.Cf*pr)/p.tf, ...
    p.wf/2 + (p.arm_f*ay + p.Kf*phi + p.Cf*pr)/p.tf, ...
    p.wr/2 - (p.arm_r*ay + p.Kr*phi + p.Cr*pr)/p.tr, ...
    p.wr/2 + (p.arm_r*ay + p.Kr*phi + p.Cr*pr)/p.tr];
  steer = [df df dr dr];
  forces = @(ay) table_lookup(p.tyre, [alpha_f alpha_f alpha_r alpha_r], loads(ay)) ...
                 + p.camber_fy * phi;       % G3
  lat = @(ay) sum(forces(ay) .* cos(steer) + fx .* sin(steer)) / p.m;   % G5
  ay = r*U;
  for it = 1:200
    ay_new = lat(ay);
    if abs(ay_new - ay) <= 1e-14 * max(1, abs(ay))
      ay = ay_new;
      break;
    end
    ay = ay_new;
  end
  fz = loads(ay);
  [fy, mz] = table_lookup(p.tyre, [alpha_f alpha_f alpha_r alpha_r], fz);
  fy = fy + p.camber_fy * phi;
  bx = fx .* cos(steer) - fy .* sin(steer);
  by = fx .* sin(steer) + fy .* cos(steer);
  xw = [p.a p.a -p.b -p.b];
  yw = [p.tf/2 -p.tf/2 p.tr/2 -p.tr/2];
  u2 = sum(bx) / p.m + r*V;                                  % 3.25
  v2 = ay - r*U;                                             % 3.26
  r2 = (sum(xw .* by - yw .* bx) + p.moment_on * sum(mz)) / p.Iz;   % 3.28 (G1), G4
  p2 = (p.ms*ay*p.d + p.ms*g*p.d*phi - (p.Cf + p.Cr)*pr - (p.Kf + p.Kr)*phi) / p.Ix;
  X = U*cos(psi) - V*sin(psi);
  Y = U*sin(psi) + V*cos(psi);
  udot = [u2; v2; r2; p2; pr; r; X; Y];
end
