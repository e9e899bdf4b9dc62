-- issue 25 round 3 item 12: a long train of ten-DOF cars, one table each
-- (2000 here; 99,990 pass the 100000-table limit and are refused by the
-- solvers' workspace check)
local function car()
  return { kind = "10dof", mp = 48000, Ip = 2.3e6, ms = 3500, Is = 3000, ma = 1800, ka = 2.4e6, ca = 2.0e4,
           ks = 7.0e5, cs = 4.0e4, hs = 8.6875, ha = 1.25, front = 2.45, length = 24.775 }
end
local cars = {}
for i = 1, 2000 do cars[i] = car() end
return { kind = "train", name = "fuzz", cars = cars }
