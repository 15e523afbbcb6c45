# Generalization and geometrical transformations.
#   strata calc samples/calc/lod.sma --set out=results
m = load("samples/geotop_sample.nc", legend = "samples/geotop_lithoklasse.csv")

g = generalize(m, factor = 2, rule = "majority")
print(g)
save(g, out + "/lod2.nc")
save(generalize(m, factor = 4), out + "/lod4.gml")

save(translate(m, dx = 1000, dy = -500, dz = 2.5), out + "/shifted.nc")
save(rotate(m, degrees = 90), out + "/rotated.nc")
save(mirror(m, axis = "y"), out + "/mirrored.nc")
