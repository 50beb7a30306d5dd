# heat sources
