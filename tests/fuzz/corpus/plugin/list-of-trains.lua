-- a list of plugin tables, one of them broken
return {
  { kind = "train", name = "fuzz", cars = { { kind = "loads", axles = { {offset = 0, load = 1e5}, {offset = 2.5, load = 1e5} } } } },
  { kind = "train", name = "fuzz2", cars = { { kind = "2dof", ms = 1e4, ma = 1e3, ka = 1e6, ca = 1e4, length = 10 } } },
  { kind = "train", name = "bad\nname", cars = {} },
}
