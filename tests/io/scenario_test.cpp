// scenario tests (being written)
