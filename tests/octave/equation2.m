% The thesis's 2DOF right-hand side (appendix C4, seed lines 3100-3160), re-typed for Octave.
% Fixes to the printed code, each one written down:
%  F1 the slip angle uses the sine-steer angle tita1, not the constant tita (as printed, sine
%     steer had no effect: seed 3143; GUIDE "appendix code not runnable as printed");
%  F2 sine steer is a continuous sine for the whole run (C4 computed one period and then 0;
%     GUIDE: "Sine steer means a continuous sine for the whole run");
%  F3 the aligning moment algnmof is 0 (HANDSIM passed 0 without tyre data).
% Everything else as printed: alpha1 = -((V + a r)/U - delta), alpha2 = -((V - b r)/U),
% Fyf = Cf alpha1, Fyr = Cr alpha2, V' = (Fyf cos(delta) + Fyr)/m - r U,
% r' = (a Fyf cos(delta) - b Fyr)/Iz, X' = U cos(psi) - V sin(psi), Y' = U sin(psi) + V cos(psi).
function udot = equation2(t, u, p)
  if p.sine
    tita1 = p.tita * sin(2*pi/p.period*t);   % F1, F2
  else
    tita1 = p.tita;
  end
  alpha1 = -(((u(1) + p.a*u(2)) / p.U) - tita1);
  alpha2 = -(((u(1) - p.b*u(2)) / p.U));
  Fyf = p.Cf * alpha1;
  Fyr = p.Cr * alpha2;
  v1 = ((Fyf*cos(tita1)) + Fyr)/p.m - (u(2)*p.U);
  r1 = ((p.a*Fyf)*cos(tita1) - (p.b*Fyr) - 0) / p.Iz;   % F3
  v2 = u(1);
  r2 = u(2);
  X = p.U*cos(u(4)) - u(1)*sin(u(4));
  Y = p.U*sin(u(4)) + u(1)*cos(u(4));
  udot = [v1; r1; v2; r2; X; Y];
end
