-- fig10.lua - paper Fig. 10 (Sect. 5.4.1): response spectra of the
-- paper-application model (ICE 3, rigid supports, zeta = 0.8125 %) on a
-- smooth track for kx = {0.5, 1, 2, 5, 10} x 10.4e6 N/m^2, Approach 1.
--   ballast run share/ballast/studies/fig10.lua [--approach 2] [--speeds 50:70:1] [--out DIR]
-- Writes OUT/fig10_kx_x<f>.csv, OUT/fig10_peaks.csv, OUT/fig10a.png
-- (displacement), fig10b.png (raw acceleration), fig10c.png (filtered).
require("figlib").smooth_sweep("fig10", "ballast.kx", "kx", "N/m^2", "Fig. 10: kx variation")
