# Tests of the deform layer (one executable per file).
