# Tests of the core layer (one executable per file).
