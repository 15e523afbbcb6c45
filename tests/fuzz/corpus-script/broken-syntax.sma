x = (1, 2
y = "open
z = 1 < 2 < 3
f(a = 1, 2)
