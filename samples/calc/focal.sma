# Focal operators: isosurface normals and a flooding simulation.
#   strata calc samples/calc/focal.sma --set out=results
m = load("samples/geotop_sample.nc", legend = "samples/geotop_lithoklasse.csv")

# Normals of the clay surface, pointing into the clay.
n = normals(m, "klei", kernel = 3)
print(n)
save(n, out + "/klei_normals.csv")

# Half a metre of rain on the ground surface, drained until balance (about 5000 iterations
# on this sample; fewer would stop the water short of it).
f = flood(m, rain = 0.5, tolerance = 0.001, max_iterations = 10000)
save(f, out + "/flooded.nc")
save(surface(f, "water", "thickness"), out + "/water_depth.tif")
