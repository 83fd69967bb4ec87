# Tests of the ompl_bridge layer (one executable per file).
