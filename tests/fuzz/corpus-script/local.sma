# Local and object operators on the GeoTOP sample: reclassification, overlay, removal,
# extraction and geobodies. Run from the repository root:
#   strata calc samples/calc/local.sma --set out=results
m = load("samples/geotop_sample.nc", legend = "samples/geotop_lithoklasse.csv")
print(m)

# Binarize into sand and the rest.
sand = reclass(m, {"zand fijn": "sand", "zand midden": "sand", "zand grof": "sand"}, default = "other")
save(sand, out + "/sand.nc")

# Peat read as water, then water wins over the ground where both are (thesis eq. 4.3).
w = reclass(m, {"organisch materiaal (veen)": "water"}, default = "unknown")
wet = overlay(m, w, if(b == "water", b, a))
save(wet, out + "/wet.nc")

# Made ground removed, the rest settles; fine sand (code 5) cleared.
save(remove(m, "antropogeen", collapse = true), out + "/no_made_ground.nc")
save(remove(m, "5"), out + "/no_fine_sand.nc")

# Connected bodies of coarse sand.
bodies = geobodies(extract(m, "zand grof"), connectivity = 8)
save(bodies, out + "/coarse_sand_bodies.nc")
