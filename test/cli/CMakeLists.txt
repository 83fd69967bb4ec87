# Tests of the cli layer (one executable per file).
