-- fig11.lua - paper Fig. 11 (Sect. 5.4.1): response spectra of the
-- paper-application model (ICE 3, rigid supports, zeta = 0.8125 %) on a
-- smooth track for cx = {0.5, 1, 2, 5, 10} x 50e3 N s/m^2, Approach 1.
--   ballast run share/ballast/studies/fig11.lua [--approach 2] [--speeds 50:70:1] [--out DIR]
-- Writes OUT/fig11_cx_x<f>.csv, OUT/fig11_peaks.csv, OUT/fig11a.png
-- (displacement), fig11b.png (raw acceleration), fig11c.png (filtered).
require("figlib").smooth_sweep("fig11", "ballast.cx", "cx", "N s/m^2", "Fig. 11: cx variation")
