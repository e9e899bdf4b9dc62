-- fig13.lua - paper Fig. 13 (Sect. 5.4.2): the paper-application model on an
-- irregular track (German high-disturbance PSD, seed 1), cx = base and
-- 10 x base, Approach 1 against Approach 2.
--   ballast run share/ballast/studies/fig13.lua [--approach 1|2 (only that one)] [--speeds 50:70:1] [--out DIR]
-- Writes OUT/fig13_<case>.csv, OUT/fig13_peaks.csv, OUT/fig13a.png, fig13b.png, fig13c.png.
require("figlib").irregular_pair("fig13", "ballast.cx", "cx", "N s/m^2", "Fig. 13")
