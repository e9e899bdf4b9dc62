return { kind = "train", name = "fuzz", description = "a\27]0;title\7b\r\n", cars = { { kind = "loads", axles = { {offset = 0, load = 1e5} } } } }
