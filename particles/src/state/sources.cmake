# state sources
