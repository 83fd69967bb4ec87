# pliant command-line tool
