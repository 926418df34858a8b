% One table look-up per wheel, as tests/octave/equation4dof.m's wheel_forces (F5 there): the
% lateral force of a cornering-stiffness table by its even part (Fy = C alpha, N per deg) or of
% a force table by its odd part, and the aligning moment by the odd part of its table (with the
% force's sign, C5's algnmof). interp2 (linear) at +alpha and -alpha; alpha in rad, loads in N.
function [f, mz] = table_lookup(T, alpha_rad, fz)
  a = alpha_rad * 180/pi;
  n = numel(a);
  if any(abs(a) > T.slip(end)) || any(fz < T.load(1)) || any(fz > T.load(end))
    error('table_lookup: a wheel is outside the table (slip %s deg, load %s N)', mat2str(a, 4), mat2str(fz, 5));
  end
  v = interp2(T.slip, T.load, T.values, [a, -a], [fz, fz]);
  if T.per_deg
    f = 0.5*(v(1:n) + v(n+1:end)) .* a;
  else
    f = 0.5*(v(1:n) - v(n+1:end));
  end
  mz = zeros(1, n);
  if isfield(T, 'moment') && ~isempty(T.moment)
    w = interp2(T.slip, T.load, T.moment, [a, -a], [fz, fz]);
    mz = 0.5*(w(1:n) - w(n+1:end));
  end
end
