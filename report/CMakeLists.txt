# (filled as the part is built)
