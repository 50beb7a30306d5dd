# thermal sources
