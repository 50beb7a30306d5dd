# drying sources
