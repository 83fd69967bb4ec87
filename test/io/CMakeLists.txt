# Tests of the io layer (one executable per file).
