// reference tests (being written)
