# Subset operators: a cross section, a slice, a clipped block and horizon maps.
#   strata calc samples/calc/subset.sma --set out=results
m = load("samples/geotop_sample.nc", legend = "samples/geotop_lithoklasse.csv")

x = section(m, from = (98050, 486050), to = (105950, 491950))
save(x, out + "/section.png", exaggeration = 40)
save(x, out + "/section.csv")

save(slice(m, -5), out + "/slice_minus5.png")
save(clip(m, min = (100000, 487000, -30), max = (103000, 490000, 5)), out + "/block.nc")

save(surface(m, "klei", "top"), out + "/klei_top.tif")
save(surface(m, ["zand fijn", "zand midden", "zand grof"], "thickness"), out + "/sand_thickness.tif")
save(surface(m, "klei", kind = "base"), out + "/klei_base.csv")
