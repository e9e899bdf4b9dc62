-- issue 25 round 3 review: a train over the 100000-table limit is refused as
-- a whole; looking it up says its plugin failed to load, and why
local cars = {}
for i = 1, 34000 do cars[i] = { kind = "loads", length = 20, axles = { {offset = 0, load = 1e5} } } end
return { kind = "train", name = "fuzz", cars = cars }
