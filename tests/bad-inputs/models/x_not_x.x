hello, not an x file at all
