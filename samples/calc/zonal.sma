# Zonal and global operators: the share of fine sand per unit, and distances.
#   strata calc samples/calc/zonal.sma --set out=results
m = load("samples/geotop_sample.nc", legend = "samples/geotop_lithoklasse.csv")

# Zones: the sand and the fine-grained units of the same model.
units = reclass(m, {"zand fijn": "sand", "zand midden": "sand", "zand grof": "sand", "grind": "sand"}, default = "fine-grained")
z = zonal_percent(m, units, "zand fijn")
print(z)
save(z, out + "/fine_sand_per_unit.csv")
save(z, out + "/fine_sand_per_unit.nc")

# Distance from every interval to the nearest clay, and to a well screen.
d = distance(m, "klei")
save(d, out + "/distance_to_klei.csv")
save(distance(m, (102000, 489000, -20)), out + "/distance_to_well.nc")
near = add_column(m, d)
print(near)
