-- write_csv, table and plot
local C = require "check"
local path = os.tmpname()
ballast.write_csv(path, {"name", "v", "n"}, {{"a,b", 1.5, 3}, {name = "q\"x", v = 2.25e-7, n = 4}})
local lines = C.lines(path)
C.eq(#lines, 3, "CSV lines")
C.eq(lines[1], "name,v,n", "header")
C.eq(lines[2], '"a,b",1.5,3', "list row, quoted comma")
C.eq(lines[3], '"q""x",2.25e-07,4', "keyed row, quoted quote")
os.remove(path)
C.raises({"rows[1][1]: number or string expected"}, ballast.write_csv, path, {"a"}, {{{}}})
C.eq(io.open(path, "r"), nil, "nothing written after a bad row")
ballast.table({"case", "value"}, {{"one", 1.23456789}, {"two", 22}})

if ballast.have_gnuplot() then
  local txt = ballast.plot{series = {{label = "line", x = {1, 2, 3}, y = {1, 4, 9}},
                                     {label = "other", x = {1, 3}, y = {2, 2}}},
                           title = "API-TITLE", xlabel = "x", ylabel = "y", dumb = true, quiet = true,
                           vmarks = {2, {x = 2.5, label = "m"}}, hline = {y = 5, label = "limit"}}
  C.truthy(txt:find("API-TITLE", 1, true), "dumb plot shows the title")
  local png = os.tmpname() .. ".png"
  ballast.plot{series = {{label = "line", x = {1, 2, 3}, y = {1, 4, 9}}}, png = png, title = "t"}
  C.eq(C.read(png):sub(1, 4), "\137PNG", "PNG signature")
  ballast.plot{series = {{label = "line", x = {1, 2, 3}, y = {27.3, 27.4, 27.8}}}, png = png, yrange = {27, 28}}
  C.eq(C.read(png):sub(1, 4), "\137PNG", "PNG with a fixed y range")
  C.raises({"field 'yrange': expected {lo, hi}"}, ballast.plot, {series = {{x = {1}, y = {1}}}, dumb = true, yrange = {1}})
  C.raises({"field 'yrange': expected finite lo < hi"}, ballast.plot, {series = {{x = {1}, y = {1}}}, dumb = true,
                                                                      yrange = {2, 1}})
  os.remove(png)
else
  C.raises({"gnuplot"}, ballast.plot, {series = {{x = {1}, y = {1}}}, dumb = true})
end
print("io.lua ok")
