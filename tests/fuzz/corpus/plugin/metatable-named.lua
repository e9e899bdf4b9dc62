-- a train table with a metatable: refused unread; the name is read raw
return setmetatable({ kind = "train", name = "fuzz", cars = {} }, {__index = function() while true do end end})
