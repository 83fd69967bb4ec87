# Tests of the grid layer (one executable per file).
