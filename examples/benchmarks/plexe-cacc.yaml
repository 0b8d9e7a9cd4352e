# SUMO/Plexe's CACC (Ploeg et al. 2011/2014 as SUMO's MSCFModel_CC implements it) with Plexe's
# defaults: h = 0.5 s, k_p = 0.2, k_d = 0.7 and a first-order engine lag tau = 0.5 s
# (docs/benchmarks-external.md). The `cacc` family's law is Plexe's
#   h u' = -u + k_p (d - (d_r + h v)) + k_d (v_pred - v - h a) + u_pred;
# everything else is `cacc-string`'s: 8 vehicles, d_r = 10 m, theta = 20 ms, periodic every 10 ms,
# the leader's sinusoid. Only tau differs from cacc-string (0.1 s there).
base: cacc-string
name: plexe-cacc
plant:
  tau: 0.5
