-- fig12.lua - paper Fig. 12 (Sect. 5.4.2): the paper-application model on an
-- irregular track (German high-disturbance PSD, seed 1), kx = base and
-- 10 x base, Approach 1 against Approach 2.
--   ballast run share/ballast/studies/fig12.lua [--approach 1|2 (only that one)] [--speeds 50:70:1] [--out DIR]
-- Writes OUT/fig12_<case>.csv, OUT/fig12_peaks.csv, OUT/fig12a.png, fig12b.png, fig12c.png.
require("figlib").irregular_pair("fig12", "ballast.kx", "kx", "N/m^2", "Fig. 12")
