% The thesis's 2DOF right-hand side (C4, as equation2.m re-types it, fixes F1-F2 there) on
% interpolated tyre data: each axle's force is twice one tyre's table force at half the static
% axle load (the 2DOF car's loads never move), through table_lookup (interp2, F5 of
% equation4dof.m), and the yaw equation takes the four tyres' aligning moments (C4's algnmof,
% which F3 of equation2.m sets 0) when p.moment_on is 1. State [V r y psi X Y].
function udot = equation2_table(t, u, p)
  if p.sine
    tita1 = p.tita * sin(2*pi/p.period*t);
  else
    tita1 = p.tita;
  end
  alpha1 = -(((u(1) + p.a*u(2)) / p.U) - tita1);
  alpha2 = -(((u(1) - p.b*u(2)) / p.U));
  [f, mz] = table_lookup(p.tyre, [alpha1 alpha2], [p.wf/2 p.wr/2]);
  Fyf = 2*f(1);
  Fyr = 2*f(2);
  algnmof = p.moment_on * 2*(mz(1) + mz(2));
  v1 = ((Fyf*cos(tita1)) + Fyr)/p.m - (u(2)*p.U);
  r1 = ((p.a*Fyf)*cos(tita1) - (p.b*Fyr) + algnmof) / p.Iz;
  X = p.U*cos(u(4)) - u(1)*sin(u(4));
  Y = p.U*sin(u(4)) + u(1)*cos(u(4));
  udot = [v1; r1; u(1); u(2); X; Y];
end
