x = -(-(1 + 2) * 3 / 4) - .5e-3
s = "a\n\t\\\"" + out + n
b = not x in [1, 2] and x not in [3] or true != false
d = {"k": [1, (1, 2, 3)], "j": {"x": if(b, 1, 2)}}
