% The colour facts that pickup/1 of the seed's Figure 12 asks for.
color(cube1, red).
color(cube2, blue).
